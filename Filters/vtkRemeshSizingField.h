// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshSizingField
 * @brief the desired element size h(x) that the front and the lines ask for.
 *
 * The front never computes a size itself; it asks this object, so that
 * sources, background meshes, curvature-based sizes and stretching can come
 * without touching the front. This version is uniform: h(x) = TargetSize,
 * clamped to [MinimumSize, MaximumSize].
 */
#ifndef vtkRemeshSizingField_h
#define vtkRemeshSizingField_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkSetGet.h"                               // for vtkNotUsed

#include <algorithm> // for std::min, std::max

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshSizingField
{
public:
  double TargetSize = 1.0;
  double MinimumSize = 0.0;
  double MaximumSize = 1e300;

  /// Desired edge length at x (a host point or a point near it).
  double Size(const double* vtkNotUsed(x)) const
  {
    return std::min(this->MaximumSize, std::max(this->MinimumSize, this->TargetSize));
  }
  /// The largest size anywhere (for search radii).
  double LargestSize() const { return this->Size(nullptr); }
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshSizingField.h
