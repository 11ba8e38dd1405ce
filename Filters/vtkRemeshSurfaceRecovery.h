// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshSurfaceRecovery
 * @brief moves the new points off the input's facets onto a recovered surface (paper §6).
 *
 * After the front closes every new point lies on a host triangle, so a coarse
 * input stays faceted. This unit repositions the points of a finished
 * triangulation by one of four modes:
 * - None: nothing moves;
 * - ClosestPoint: a point moves onto the closest host vertex of its own kind
 *   (an interior point onto a smooth vertex of its patch, a line point onto an
 *   inner vertex of its line) when that vertex is closer than
 *   ClosestPointFraction times the local new edge length; each host vertex
 *   takes one point at most (for an input much finer than the new mesh);
 * - Quadratic: per host face the 6-node quadratic triangle whose mid-side
 *   points are Hermite points of the host edges (from the end positions and
 *   the end tangents), evaluated at the point's host face and barycentric
 *   coordinates;
 * - Cubic: per host face the cubic PN triangle (Vlachos et al. 2001) from the
 *   same edge tangents, evaluated the same way.
 *
 * Edge tangents: on a feature-line edge, the projection of the edge onto the
 * line's tangent at its end (so line points follow a 1D Hermite curve of the
 * line, shared by both sides, and ridges stay sharp; between two sides the
 * line tangent is where their tangent planes meet); on any other edge the
 * projection of the edge onto the tangent plane of the end's normal on this
 * face's side (ridge-aware vertex normals: at a vertex on lines, one normal
 * per side of them, also on the two sides of an internal ridge). An end whose tangent turns away
 * from the edge by more than twice the other end's is held to twice: a long straight edge next to a
 * finely tessellated fillet stays straight. And no edge's curve leaves its
 * chord by more than 4 times the tessellation's own chord error around it
 * (the sagitta of the narrower face across each inner edge, or of a line
 * where it turns): a flat face framed by fine fillets stays flat although
 * the fillets tilt the normals at all its corners. Corners never move. HostFace, Bary, Kind and
 * Owner of every point stay as they are (they drive data interpolation).
 *
 * Safety: afterwards every triangle with a moved point is checked; one whose
 * normal turned against its normal before the move or against the host face
 * normal of one of its interior points (a flip), or whose quality fell below
 * QualityDropLimit times its quality before (degenerate), gets the moves of
 * its points undone, and so do the two triangles of a ridge on a line (an
 * edge between line points sharper than FeatureAngle before) that the moves
 * flattened to FeatureAngle or less; this repeats until no triangle is bad.
 *
 * Cost: linear in the number of host faces and new points (plus a few passes
 * over the new triangles for the checks).
 */
#ifndef vtkRemeshSurfaceRecovery_h
#define vtkRemeshSurfaceRecovery_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshMeshPoints

#include <vector> // for std::vector

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshSurfaceRecovery
{
public:
  /// How points are repositioned.
  enum class Mode
  {
    None = 0,
    ClosestPoint = 1,
    Quadratic = 2,
    Cubic = 3,
  };

  /// What Execute() did.
  struct Counts
  {
    vtkIdType Moved = 0;             ///< points whose position changed (and stayed changed)
    vtkIdType Undone = 0;            ///< points whose move was undone by the triangle checks
    vtkIdType BadTriangles = 0;      ///< triangles found flipped or degenerate (before undoing)
    vtkIdType IntersectingPairs = 0; ///< new intersecting pairs found (before undoing)
    vtkIdType FlattenedRidges = 0;   ///< line edges found flattened (before undoing)
    int Passes = 0;                  ///< check-and-undo passes
  };

  Mode RecoveryMode = Mode::Quadratic;
  /// ClosestPoint: largest move, as a fraction of the mean length of the
  /// point's new edges. Range (0, 1]. Default 0.25.
  double ClosestPointFraction = 0.25;
  /// A triangle whose quality (4 sqrt(3) A / sum l^2) drops below this times
  /// its quality before the move counts as degenerate. Range [0, 1). Default 0.1.
  double QualityDropLimit = 0.1;
  /// An edge between two line points whose triangles meet at more than this
  /// (degrees) before the moves, a ridge of the new mesh, must meet at more
  /// after: where it does not, the moves of its triangles' points are
  /// undone (a ridge of a little more than this between curved faces would
  /// round off). 0: no such check. Default 30, the remesher's FeatureAngle.
  double FeatureAngle = 30.0;
  /// Quadratic / Cubic: scale each edge tangent to the length that makes the
  /// edge's Hermite curve a circular arc (on: circles and spheres to O(h^6)
  /// along edges); off: the plain projection of the edge (length c cos a).
  bool CircleTangents = true;
  /// Optional, the symmetric map (row-major 3 x 3) from the input's space
  /// to that of `points` and the host (a stretched mesh, vtkRemeshStretch):
  /// the checks then compare normals in the input's space (S n), where a
  /// normal that turns by less than 90 degrees in the squeezed space can
  /// turn by more. Empty: one space.
  std::vector<double> Stretch;

  /// Repositions `points` (X only) for the triangulation `triangles` (3 ids
  /// per triangle) of the host `host` with its `features` and `patches`.
  Counts Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    const std::vector<vtkIdType>& triangles,
    vtkRemeshMeshPoints& points) const;

  /// The recovered surface of Quadratic / Cubic on its own. Keeps references
  /// to `host` and `features`, which must outlive it. Memory: one normal per
  /// host vertex and side around it (sides are separated by line edges: the
  /// patches, and the two sides of an internal line), one id per face
  /// corner, one chord error per host edge; the edge tangents are computed
  /// when evaluated.
  class Surface
  {
  public:
    Surface(const vtkRemeshHostSurface& host,
      const vtkRemeshFeatures& features,
      bool circleTangents = true);
    /// The point at barycentric coordinates `bary` of host face `face`.
    void EvaluateQuadratic(vtkIdType face, const double bary[3], double x[3]) const;
    void EvaluateCubic(vtkIdType face, const double bary[3], double x[3]) const;
    /// The unit normal of `face`'s side at its corner k (0..2).
    const double* CornerNormal(vtkIdType face, int k) const
    {
      return this->Normals.data() + 3 * this->CornerNormalIds[3 * face + k];
    }
    /// The tangent T at corner `from` of `face` towards corner `to`.
    void Tangent(vtkIdType face, int from, int to, double tangent[3]) const;
    /// The edge from corner `from` to `to` projected onto the tangent line
    /// (a line edge) or plane (any other edge) at `from`.
    void Projection(vtkIdType face, int from, int to, double projection[3]) const;

  private:
    /// The host edge of `face` between its corners `from` and `to` (edge k
    /// joins corners k, k + 1).
    vtkIdType EdgeOf(vtkIdType face, int from, int to) const;
    void Corners(vtkIdType face,
      const double bary[3],
      double corners[3][3],
      double origin[3]) const;
    const vtkRemeshHostSurface& Host;
    const vtkRemeshFeatures& Features;
    bool CircleTangents;
    std::vector<double> Normals;                   ///< 3 per (vertex, side), unit
    std::vector<vtkIdType> CornerNormalIds;        ///< 3 per face: its corners' normals
    std::vector<std::vector<double>> LineTangents; ///< per line: 3 per line vertex
    std::vector<vtkIdType> EdgeIndex;              ///< per host edge: its index in its line, or -1
    std::vector<double> EdgeDeviation;             ///< per host edge: the chord error along it
    std::vector<std::vector<double>> LineEdgeErrors; ///< per line: chord error per line edge
  };
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshSurfaceRecovery.h
