// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshBackgroundSize
 * @brief desired sizes on the host surface from a background mesh or point sources.
 *
 * Both ask at sample points of the host (SamplePoints): its vertices and, on
 * faces longer than a spacing (h/2 in the remesher), the inner points of a
 * barycentric grid about that far apart, so that a coarse input's large
 * faces see the sizes inside them too.
 *
 * A background mesh (any vtkDataSet: a volume mesh of a previous solution,
 * an image of a distance field) carries a one-component point array of
 * desired edge lengths. It is probed (vtkProbeFilter, interpolated inside
 * the background's cells) at the samples. Points outside the background
 * mesh, and values that are not positive numbers, ask for nothing.
 *
 * A point source (x, y, z, radius, size) asks for its size at the samples
 * within its radius (at least a minimum reach).
 *
 * The input's own point array of desired edge lengths (SizeArrayName) is
 * read at the host's vertices (FromPointArray), with the same checks as a
 * background array.
 */
#ifndef vtkRemeshBackgroundSize_h
#define vtkRemeshBackgroundSize_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshStatus

#include <array>   // for std::array
#include <cstddef> // for std::size_t
#include <vector>  // for std::vector

class vtkDataArray;
class vtkDataSet;
class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshBackgroundSize
{
public:
  using Samples = std::vector<std::array<double, 3>>;
  using Sizes = std::vector<std::array<double, 4>>; ///< x, y, z, size

  struct Result
  {
    vtkRemeshStatus Status;
    Sizes Points; ///< the samples inside the background, with their size
    vtkIdType Outside = 0;                      ///< samples outside the background mesh
    vtkIdType Unusable = 0;                     ///< samples whose value is not positive
  };

  /// The background's array at the samples.
  static Result Execute(const Samples& samples, vtkDataSet* background, const char* arrayName);

  /// The input's point array `values` (named `name`; null where the input
  /// has no such array) at the host's vertices that have faces, vertex v
  /// reading the value of its input point `toInput[v]`. Unusable counts the
  /// vertices whose value is not a positive number.
  static Result FromPointArray(const vtkRemeshHostSurface& host,
    const std::vector<vtkIdType>& toInput,
    vtkDataArray* values,
    const char* name);

  /// The host's vertices and, on faces longer than `spacing`, the inner
  /// points of a barycentric grid about that far apart.
  static Samples SamplePoints(const vtkRemeshHostSurface& host, double spacing);

  /// Appends to `sizes` the samples within reach of each source (5 numbers
  /// per source: x, y, z, radius, size; the reach is the radius, at least
  /// `minimumReach`); returns the indices of the sources that reach none.
  static std::vector<std::size_t> Sources(const Samples& samples,
    const std::vector<double>& sources,
    double minimumReach,
    Sizes& sizes);
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshBackgroundSize.h
