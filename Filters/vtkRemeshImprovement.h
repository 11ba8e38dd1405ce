// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshImprovement
 * @brief improves the closed front's triangles by edge swaps and smoothing on the host.
 *
 * After every patch is meshed (paper §3-5), two local operations raise the
 * shape of the triangles without leaving the input surface:
 * - edge swaps: an edge shared by two triangles of one patch, not on a line,
 *   is swapped when that raises the smaller of the two triangles' smallest
 *   angles (max-min angle, the Delaunay criterion on a flat patch), and only
 *   between nearly coplanar triangles (dihedral below MaximumDihedral, so the
 *   swap does not cut through the surface) whose new normals agree; where
 *   one of the two is a sliver, whose own normal is noise at its scale,
 *   against the host normals under the four points instead (Host);
 * - valence swaps, before each round of smoothing: an edge is swapped when
 *   that brings the four points' triangle counts in the patch closer to
 *   the ideal (a sixth of the angle that they fill: 6 inside a flat patch,
 *   3 on a straight line), as in isotropic remeshing, if the pair keeps
 *   three quarters of its smallest sine; the smoothing then opens them;
 * - smoothing: each interior point moves towards the centre of its
 *   neighbours, is projected back onto its own patch of the host (so it stays
 *   on the input surface and keeps a host face and barycentric coordinates
 *   for data transfer), and the move is kept if the worst triangle around
 *   it gets better, or if the triangles around get better on the whole
 *   while the worst loses at most WorstSlack (and stays above SlackFloor),
 *   and none turns against the host normal.
 * Line and corner points never move, line edges are never swapped.
 */
#ifndef vtkRemeshImprovement_h
#define vtkRemeshImprovement_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshEdgeSet.h"                        // for vtkRemeshEdgeSet
#include "vtkRemeshTypes.h"                          // for the structs

#include <cstdint> // for std::uint64_t
#include <vector>  // for std::vector

class vtkRemeshHostLocator;
class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshImprovement
{
public:
  /// Counts of one run.
  struct Counts
  {
    vtkIdType Swaps = 0;         ///< edges swapped
    vtkIdType Moves = 0;         ///< point moves kept (summed over iterations)
    vtkIdType RejectedMoves = 0; ///< point moves undone
    vtkIdType Collapses = 0;     ///< needles removed by an edge collapse
  };

  /// Rounds of smoothing, each followed by swaps (0: swaps only).
  int Iterations = 3;
  /// A smoothing move that raises the sum of the qualities of the triangles
  /// around the point is also kept when their worst one loses up to
  /// WorstSlack of quality, if it stays at least SlackFloor (WorstSlack 0:
  /// only moves that raise the worst one).
  double WorstSlack = 0.02;
  double SlackFloor = 0.6;
  /// When set (one flag per point), only these points move.
  const std::vector<char>* Active = nullptr;
  /// Swaps only between triangles whose normals differ by less (degrees).
  double MaximumDihedral = 20.0;
  /// With a host: a pair of triangles of which one has an angle below
  /// SliverAngle (degrees) is swapped when the two new triangles agree with
  /// each other and lie within 30 degrees of the host normals under the four
  /// points, whatever the sliver's own normal (noise at its scale).
  const vtkRemeshHostSurface* Host = nullptr;
  double SliverAngle = 15.0;

  /// `locators[p]` projects onto patch p; `trianglePatch` has one patch per
  /// triangle (swaps stay inside a patch). Moves points, swaps triangles in
  /// place and removes those of collapsed needles (with their patch entry;
  /// the collapsed points stay, unused).
  Counts Execute(const std::vector<vtkRemeshHostLocator*>& locators,
    const vtkRemeshLinePoints& lines,
    std::vector<vtkIdType>& trianglePatch,
    vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles) const;

  /// Opposite half-edges (3t+k runs from corner k to k+1 of triangle t; -1
  /// on a boundary, -2 on a line or an edge of three or more triangles) and
  /// the set of edges; kept up to date by Swap.
  struct Adjacency
  {
    std::vector<vtkIdType> Opposite;
    vtkRemeshEdgeSet Edges;
  };
  static Adjacency BuildAdjacency(const vtkRemeshLinePoints& lines,
    const std::vector<vtkIdType>& triangles);

  /// Removes triangles with an angle below `angle` degrees and no corner
  /// point by collapsing one of their edges (an inner point into its other
  /// end) where the link condition holds, no triangle turns from the host,
  /// no edge gets longer than the longest around, and the smallest angle
  /// around gets larger; returns the count.
  vtkIdType CollapseNeedles(const std::vector<vtkRemeshHostLocator*>& locators,
    std::vector<vtkIdType>& trianglePatch,
    const vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    double angle = 25.0) const;

  /// Swaps edges that bring the valences closer to the ideal (a sixth of
  /// the angle that a point's triangles in the patch fill: 6 inside a flat
  /// patch, 3 on a straight line), keeping at least three quarters of the
  /// pair's smallest sine (at most `passes` sweeps); returns the count.
  vtkIdType SwapForValence(Adjacency& adjacency,
    const std::vector<vtkIdType>& trianglePatch,
    const vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    int passes = 5) const;

  /// Swaps edges until none improves (at most `passes` sweeps); returns the count.
  vtkIdType Swap(Adjacency& adjacency,
    const std::vector<vtkIdType>& trianglePatch,
    const vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    int passes = 20) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshImprovement.h
