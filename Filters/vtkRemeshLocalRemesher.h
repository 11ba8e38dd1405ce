// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshLocalRemesher
 * @brief meshes one patch from its host triangles by local operations, for
 * a patch the advancing front could not close.
 *
 * The front fails on a few patches of real data: parts thinner than the mesh
 * size, pinched patches, patches much smaller than a triangle. This stage
 * starts from what is known to be a valid mesh of the patch, its host faces,
 * and changes it only by operations that keep it valid:
 *   1. the line points are inserted on the host edges of the patch's lines
 *      (edge splits), and every other host vertex on those lines is collapsed
 *      into a neighbouring line point along its line, so that the boundary is
 *      exactly the discretised loops that the neighbouring patches share
 *      (where no collapse keeps the link condition and the orientation, the
 *      edges that block it are swapped away first, in the last passes);
 *   2. rounds of isotropic remeshing (after Botsch and Kobbelt, "A remeshing
 *      approach to multiresolution modeling", 2004): interior edges longer
 *      than 4/3 h are split, shorter than 4/5 h collapsed, swapped to the
 *      larger smallest angle, and interior points moved tangentially to the
 *      centre of their neighbours and projected back onto the patch.
 * An operation is refused when a new triangle would be degenerate, turn by
 * more than 90 degrees, face the patch's smooth normal worse than the worst
 * triangle it replaces (or than the wanted 0.3 cosine), or, once the
 * boundary conforms, face against the host face under its centroid (the
 * smooth normal cannot tell the two sides of a thin part apart); a collapse
 * must keep the link condition, and no operation joins two pinch corners
 * (non-manifold host vertices) where the host does not. So topology and
 * orientation are those of the host patch. Line points and corners never
 * move.
 *
 * Cost: each round is linear in the number of the patch's triangles.
 */
#ifndef vtkRemeshLocalRemesher_h
#define vtkRemeshLocalRemesher_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs
#include "vtkType.h"                                 // for VTK_LONG_MAX

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkRemeshHostLocator;
class vtkRemeshHostSurface;
class vtkRemeshSizingField;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshLocalRemesher
{
public:
  /// Counts of one run, added to.
  struct Counts
  {
    vtkIdType Patches = 0; ///< patches meshed here
    vtkIdType Splits = 0;
    vtkIdType Collapses = 0;
    vtkIdType Swaps = 0;
    vtkIdType Moves = 0; ///< accepted smoothing moves

    Counts& operator+=(const Counts& other)
    {
      this->Patches += other.Patches;
      this->Splits += other.Splits;
      this->Collapses += other.Collapses;
      this->Swaps += other.Swaps;
      this->Moves += other.Moves;
      return *this;
    }
  };

  /// Rounds of split, collapse, swap and smoothing.
  int Rounds = 6;
  /// Patch id stored as the owner of new points.
  vtkIdType Patch = 0;
  /// V - E + F of the patch on the input (checked when not VTK_LONG_MAX).
  long ExpectedEulerCharacteristic = VTK_LONG_MAX;

  /// Meshes `Patch`: appends its triangles (global point ids) to `triangles`
  /// and its new points to `points`. `front` is the patch's discretised
  /// boundary as directed sides, as given to the front.
  vtkRemeshStatus Execute(vtkRemeshHostLocator& locator,
    const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    const vtkRemeshLinePoints& linePoints,
    const vtkRemeshSizingField& size,
    const std::vector<std::array<vtkIdType, 2>>& front,
    vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    Counts& counts) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshLocalRemesher.h
