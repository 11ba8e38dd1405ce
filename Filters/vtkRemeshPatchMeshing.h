// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshPatchMeshing
 * @brief step 3 of the remesher: every patch meshed from its discretised
 * boundary loops, the patches side by side.
 *
 * Per patch (paper §3-5, then the fallbacks): the advancing front
 * (vtkRemeshAdvancingFront), again with another interior size and first-try
 * angle when it cannot close (4 attempts); then without the inner lines it
 * got stuck at (up to 3 rounds); then local operations on the patch's host
 * faces (vtkRemeshLocalRemesher); last, a closed front with triangles turned
 * over. A patch with a corner on none of its lines goes to the local
 * operations first.
 *
 * Patches are meshed side by side (vtkSMPTools), a few per thread at a time,
 * each into its own copy of the line points and seeing no other patch, then
 * merged in patch order. A patch that took a chord between line points that
 * a patch merged before it took too (two patches that share all of a small
 * boundary; vtkRemeshAdvancingFront::TakenEdges), or that failed on its own,
 * is meshed again at its turn to merge, seeing all the patches before it:
 * what meshing them one after another gives, and the same mesh for any
 * number of threads.
 */
#ifndef vtkRemeshPatchMeshing_h
#define vtkRemeshPatchMeshing_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshAdvancingFront.h"                 // for its Counts
#include "vtkRemeshLocalRemesher.h"                  // for its Counts
#include "vtkRemeshTypes.h"                          // for vtkRemeshStatus

#include <functional> // for std::function
#include <string>     // for std::string
#include <vector>     // for std::vector

class vtkRemeshHostLocator;
class vtkRemeshHostSurface;
class vtkRemeshSizingField;
class vtkRemeshVisibility;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshPatchMeshing
{
public:
  /// Smallest angle (degrees) of a new triangle on a side's first try.
  double MinimumAngle = 30.0;
  /// The fronts' angle of visibility from the curvature, or null for a
  /// fixed one (vtkRemeshAdvancingFront::Visibility).
  const vtkRemeshVisibility* Visibility = nullptr;

  struct Result
  {
    /// Not Ok: "patch P (N host faces): why" of the first patch in order
    /// that could not be meshed (the points and triangles are then partial).
    vtkRemeshStatus Status;
    vtkIdType FailedPatch = -1; ///< that patch, when not Ok
    bool Aborted = false;       ///< `progress` asked to stop
    vtkRemeshAdvancingFront::Counts Front;
    vtkRemeshLocalRemesher::Counts Local;
    vtkIdType Retries = 0; ///< attempts of the front beyond the first
  };

  /// `points` holds the discretised lines (vtkRemeshLineDiscretization);
  /// every patch's new points and triangles are appended, with the patch of
  /// each triangle in `trianglePatch`. `locators` has one locator per patch.
  /// `progress` gets the fraction done, from the calling thread only, and
  /// returns true to stop; `warn` gets each patch's warning, in patch order,
  /// and whether the mesh kept is flawed (its triangles cross, overlap a
  /// patch meshed before or are turned over).
  Result Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    const vtkRemeshLinePoints& linePoints,
    const vtkRemeshSizingField& size,
    const std::vector<vtkRemeshHostLocator*>& locators,
    vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    std::vector<vtkIdType>& trianglePatch,
    const std::function<bool(double)>& progress,
    const std::function<void(vtkIdType, const std::string&, bool)>& warn) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshPatchMeshing.h
