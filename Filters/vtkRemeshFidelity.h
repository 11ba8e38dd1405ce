// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshFidelity
 * @brief sampled two-sided distance between the new mesh and the host surface.
 *
 * Samples both triangulations — every used vertex once, and per triangle its
 * centroid and the three points at barycentric coordinates (2/3, 1/6, 1/6)
 * and permutations — and measures each sample's exact distance to the other
 * triangulation (vtkRemeshTriangleGrid::FindClosest). Reports the
 * largest and mean distance new mesh → host ("out to in") and host → new mesh
 * ("in to out"), the number of samples of each side, and the same distances
 * divided by the target edge length h.
 *
 * A sampled distance is a lower bound of the Hausdorff distance; with four
 * samples per triangle it is close for meshes whose triangles are small
 * compared with the curvature radius.
 *
 * Cost: one grid per side, linear, built in turn (one at a time in memory),
 * and one closest-point query per sample (about 5 per triangle of each side,
 * a few triangles tested each; the samples are not stored), in parallel
 * (vtkSMPTools) on the shared grid; the figures are the same for any thread
 * count.
 */
#ifndef vtkRemeshFidelity_h
#define vtkRemeshFidelity_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshMeshPoints

#include <vector> // for std::vector

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshFidelity
{
public:
  /// Distances in the input's units, and relative to h.
  struct Distances
  {
    double MaxOutToIn = 0.0;  ///< largest distance of a new-mesh sample to the host
    double MeanOutToIn = 0.0; ///< mean of those distances
    double MaxInToOut = 0.0;  ///< largest distance of a host sample to the new mesh
    double MeanInToOut = 0.0; ///< mean of those distances
    vtkIdType SamplesOutToIn = 0;
    vtkIdType SamplesInToOut = 0;
    double TargetSize = 0.0; ///< h the relative figures divide by
    double Relative(double distance) const
    {
      return this->TargetSize > 0.0 ? distance / this->TargetSize : 0.0;
    }
  };

  /// `triangles` has 3 ids per triangle into `points`; `h` > 0 is the target
  /// edge length (0: no relative figures). Empty meshes give zeros.
  Distances Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshMeshPoints& points,
    const std::vector<vtkIdType>& triangles,
    double h) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshFidelity.h
