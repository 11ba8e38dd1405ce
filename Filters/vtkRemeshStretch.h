// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshStretch
 * @brief stretched elements as isotropic ones of a squeezed surface.
 *
 * Elements StretchFactor s times longer along a direction d than across it
 * are the isotropic elements of the surface squeezed by 1 / s along d,
 * stretched back: x' = S x with S = I + (1 / s - 1) d d^T (symmetric), and
 * x = S^-1 x' after the meshing. A map that is linear keeps every point on
 * the input's facets (its host face and barycentric coordinates are those
 * of the squeezed surface), so the data transfer, the lines and the
 * patches carry over; the feature angles are measured back in the input's
 * space (vtkRemeshFeatureDetection::Stretch). Sizes are lengths across the
 * stretch; positions given by the user (size sources, background meshes)
 * are in the input's space and mapped here.
 */
#ifndef vtkRemeshStretch_h
#define vtkRemeshStretch_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkSmartPointer.h"                         // for vtkSmartPointer

#include <vector> // for std::vector

class vtkPoints;
class vtkPolyData;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshStretch
{
public:
  /// No stretch where factor is 1 (or the direction is zero: Valid false).
  vtkRemeshStretch(double factor, const double direction[3]);

  bool Active() const { return this->Squeeze.size() == 9; }
  bool Valid = true; ///< false if asked for with a zero direction

  std::vector<double> Squeeze;   ///< S, row-major (empty: none)
  std::vector<double> Unsqueeze; ///< S^-1, row-major (empty: none)

  /// x <- M x for one of the two maps.
  static void Apply(const std::vector<double>& map, double x[3]);

  /// A shallow copy of `surface` (its cells and data) on its points mapped
  /// by `map` (double precision); `surface` itself if `map` is empty.
  vtkSmartPointer<vtkPolyData> Mapped(vtkPolyData* surface, const std::vector<double>& map) const;

  /// Maps every point of `points` in place.
  void MapInPlace(vtkPoints* points, const std::vector<double>& map) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshStretch.h
