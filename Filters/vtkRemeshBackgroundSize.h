// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshBackgroundSize
 * @brief desired sizes on the host surface from a background mesh's point array.
 *
 * A background mesh (any vtkDataSet: a volume mesh of a previous solution,
 * an image of a distance field) carries a one-component point array of
 * desired edge lengths. It is probed (vtkProbeFilter, interpolated inside
 * the background's cells) at the host's vertices and, on faces longer than
 * Spacing, at points of a barycentric grid about Spacing apart, so that a
 * coarse input's large faces see the field inside them too. Points outside
 * the background mesh, and values that are not positive numbers, ask for
 * nothing.
 */
#ifndef vtkRemeshBackgroundSize_h
#define vtkRemeshBackgroundSize_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshStatus

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDataSet;
class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshBackgroundSize
{
public:
  double Spacing = 1.0; ///< largest distance between samples on a face

  struct Result
  {
    vtkRemeshStatus Status;
    std::vector<std::array<double, 4>> Samples; ///< x, y, z, size
    vtkIdType Outside = 0;                      ///< samples outside the background mesh
    vtkIdType Unusable = 0;                     ///< samples whose value is not positive
  };

  Result Execute(const vtkRemeshHostSurface& host,
    vtkDataSet* background,
    const char* arrayName) const;

  /// The host's vertices and, on faces longer than `spacing`, the inner
  /// points of a barycentric grid about that far apart.
  static std::vector<std::array<double, 3>> SamplePoints(const vtkRemeshHostSurface& host,
    double spacing);
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshBackgroundSize.h
