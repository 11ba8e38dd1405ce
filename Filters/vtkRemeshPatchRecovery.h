// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshPatchRecovery
 * @brief groups host faces into patches bounded by feature lines.
 *
 * Consumes a host and its features; produces vtkRemeshPatches: a patch id per
 * face found by flood fill across smooth edges (patches numbered in the order
 * of their smallest face), the faces of each patch, and each patch's boundary
 * as closed loops of oriented line uses (the patch on the left). It also fills
 * in vtkRemeshLine::Patches and Internal on the given features: a line whose
 * faces all belong to one patch lies inside it (a dangling ridge, a slit).
 *
 * Loops are followed by turning around each loop vertex inside the patch
 * across smooth edges, so pinched patches (two loops through one vertex) and
 * internal lines (walked once on each side) come out right.
 *
 * Cost: linear in the number of faces.
 */
#ifndef vtkRemeshPatchRecovery_h
#define vtkRemeshPatchRecovery_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshPatches

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshPatchRecovery
{
public:
  vtkRemeshPatches Execute(const vtkRemeshHostSurface& host, vtkRemeshFeatures& features) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshPatchRecovery.h
