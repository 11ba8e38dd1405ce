// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshMoveGuard
 * @brief undoes the point moves that made two triangles intersect.
 *
 * A stage that moves points of a finished mesh (sliding line points along
 * their lines, smoothing) checks the shape of the triangles round each move,
 * not whether they now cut a triangle further away (two sheets of a thin
 * part, a fold). Given the points before and after the moves, the guard
 * finds the pairs of triangles that intersect after and not before
 * (vtkRemeshSelfIntersection), among the triangles of the moved points and
 * those whose boxes reach theirs, and restores the moved points of both
 * triangles of every such pair (position, host face and barycentric
 * coordinates), until no new pair is left. Each round restores at least one
 * point, so it ends; with every point restored the mesh is the one before.
 *
 * Cost: linear in the number of triangles (one pass that picks those near
 * the moved ones), plus the intersection tests of that neighbourhood.
 */
#ifndef vtkRemeshMoveGuard_h
#define vtkRemeshMoveGuard_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshMeshPoints

#include <vector> // for std::vector

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshMoveGuard
{
public:
  struct Counts
  {
    vtkIdType Pairs = 0;    ///< new intersecting pairs found (over all rounds)
    vtkIdType Restored = 0; ///< moved points put back
  };

  /// `before` holds the points before the moves (same count and order as
  /// `points`); `moved` flags the moved points and is cleared for the ones
  /// put back.
  Counts Execute(const vtkRemeshMeshPoints& before,
    const std::vector<vtkIdType>& triangles,
    std::vector<char>& moved,
    vtkRemeshMeshPoints& points) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshMoveGuard.h
