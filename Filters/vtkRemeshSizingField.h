// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshSizingField
 * @brief the desired element size h(x) that the front and the lines ask for.
 *
 * The front never computes a size itself; it asks this object, so that
 * sources, background meshes, curvature-based sizes and stretching can come
 * without touching the front. h(x) = TargetSize times a ratio in (0, 1]
 * from an optional background grid (vtkRemeshSizeGrid, built by
 * vtkRemeshSizeFromGeometry), clamped to [MinimumSize, MaximumSize]. Without
 * a grid the size is uniform.
 */
#ifndef vtkRemeshSizingField_h
#define vtkRemeshSizingField_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkType.h"                                 // for vtkIdType

#include <algorithm>     // for std::min, std::max
#include <cstdint>       // for std::uint64_t
#include <memory>        // for std::shared_ptr
#include <unordered_map> // for std::unordered_map

/**
 * A sparse grid of size ratios (fraction of the target size) at the nodes
 * of the cells that the surface passes through, trilinear inside a cell;
 * nodes not stored count as 1 (the target size).
 */
class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshSizeGrid
{
public:
  double Origin[3] = { 0, 0, 0 };
  double Cell = 1.0;
  double SmallestRatio = 1.0;
  std::unordered_map<std::uint64_t, float> Nodes;

  static std::uint64_t Key(long i, long j, long k)
  {
    const std::uint64_t mask = 0x1FFFFF; // 21 bits per axis
    return (static_cast<std::uint64_t>(i) & mask) | ((static_cast<std::uint64_t>(j) & mask) << 21) |
      ((static_cast<std::uint64_t>(k) & mask) << 42);
  }
  /// The ratio at x: trilinear over the stored nodes of x's cell.
  double Ratio(const double* x) const;
};

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshSizingField
{
public:
  double TargetSize = 1.0;
  double MinimumSize = 0.0;
  double MaximumSize = 1e300;
  /// Optional: where the geometry asks for less than the target (shared by
  /// the copies that the retries scale).
  std::shared_ptr<const vtkRemeshSizeGrid> Grid;

  /// Desired edge length at x (a host point or a point near it); x may be
  /// null for the target size itself.
  double Size(const double* x) const
  {
    const double ratio = (x && this->Grid) ? this->Grid->Ratio(x) : 1.0;
    return this->Clamp(this->TargetSize * ratio);
  }
  /// The largest size anywhere (for search radii).
  double LargestSize() const { return this->Clamp(this->TargetSize); }
  /// The smallest size anywhere (for limits on counts).
  double SmallestSize() const
  {
    return this->Clamp(this->TargetSize * (this->Grid ? this->Grid->SmallestRatio : 1.0));
  }

private:
  double Clamp(double size) const
  {
    return std::min(this->MaximumSize, std::max(this->MinimumSize, size));
  }
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshSizingField.h
