// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshSelfIntersection
 * @brief pairs of triangles of a surface that intersect other than along
 * what they share.
 *
 * Used by the surface recovery (a move that makes two triangles intersect is
 * undone) and by the measurement tool dsr-check-intersections. Exact
 * predicates under a relative tolerance (see the .cxx); a uniform grid and
 * vtkSMPTools make it about 0.2 M triangles per second per core, the same
 * count for any number of threads. Points are taken as given: points with
 * equal coordinates but different ids are different vertices.
 */
#ifndef vtkRemeshSelfIntersection_h
#define vtkRemeshSelfIntersection_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkType.h"                                 // for vtkIdType

#include <cstddef> // for std::size_t
#include <utility> // for std::pair
#include <vector>  // for std::vector

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshSelfIntersection
{
public:
  /// Distances below Tolerance times the longest edge (of the larger
  /// triangle of a pair) count as zero: touching triangles intersect.
  static constexpr double Tolerance = 1e-9;

  struct Result
  {
    vtkIdType Pairs = 0;      ///< intersecting pairs
    vtkIdType Degenerate = 0; ///< triangles with a repeated vertex or no area (not tested)
    vtkIdType Triangles = 0;
    vtkIdType GridCells = 0;
    vtkIdType CellEntries = 0;
    /// The smallest pairs (t1 < t2), at most MaximumExamples, or all of
    /// them with KeepAllPairs; ascending.
    std::vector<std::pair<vtkIdType, vtkIdType>> Examples;
  };

  std::size_t MaximumExamples = 10;
  bool KeepAllPairs = false;
  /// On: the whole check runs in the calling thread (called from inside a
  /// parallel loop, where a nested vtkSMPTools loop would only contend).
  bool Serial = false;

  /// `points` 3 coordinates per point, `triangles` 3 point ids per triangle.
  Result Execute(const std::vector<double>& points, const std::vector<vtkIdType>& triangles) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshSelfIntersection.h
