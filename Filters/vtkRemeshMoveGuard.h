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
 * triangles of every such pair (their coordinates, and through a callback
 * what the caller keeps with them: host face and barycentric coordinates),
 * until no new pair is left. Each round restores at least one point, so it
 * ends; with every point restored the mesh is the one before. Used after the
 * line points' slides (vtkDiscreteSurfaceRemesher) and after the surface
 * recovery's moves (vtkRemeshSurfaceRecovery).
 *
 * Cost: linear in the number of triangles (one pass that picks those near
 * the moved ones), plus the intersection tests of that neighbourhood.
 */
#ifndef vtkRemeshMoveGuard_h
#define vtkRemeshMoveGuard_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkType.h"                                 // for vtkIdType

#include <functional> // for std::function
#include <vector>     // for std::vector

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshMoveGuard
{
public:
  struct Counts
  {
    vtkIdType Pairs = 0;    ///< new intersecting pairs found (over all rounds)
    vtkIdType Restored = 0; ///< moved points put back
    int Rounds = 0;         ///< checks of the moved points' neighbourhood
  };

  /// `before` and `x` hold 3 coordinates per point, before and after the
  /// moves; `moved` flags the moved points and is cleared for the ones put
  /// back; `restored(p)` (may be empty) is called for each point put back,
  /// after its coordinates.
  Counts Execute(const std::vector<double>& before,
    const std::vector<vtkIdType>& triangles,
    std::vector<char>& moved,
    std::vector<double>& x,
    const std::function<void(vtkIdType)>& restored = {}) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshMoveGuard.h
