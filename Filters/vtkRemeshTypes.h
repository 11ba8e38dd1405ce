// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRemeshTypes.h
 * @brief plain data passed between the internal stages of the remesher.
 *
 * Every stage consumes some of these structs by const reference and returns
 * one by value. None of them owns a VTK object, so the stages stay plain C++
 * units that can be tested without a pipeline. Connectivity is stored in
 * compressed rows (an offsets array of size n+1 and a flat values array).
 */
#ifndef vtkRemeshTypes_h
#define vtkRemeshTypes_h

#include "vtkType.h" // for vtkIdType

#include <array>
#include <cstdint>
#include <string>
#include <vector>

/// Outcome of a stage: Ok, or a message naming what went wrong.
struct vtkRemeshStatus
{
  bool Ok = true;
  std::string Message;
};

/// Compressed rows: the items of row i are Values[Offsets[i] .. Offsets[i+1]).
struct vtkRemeshCompressedRows
{
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Values;

  vtkIdType GetNumberOfRows() const { return static_cast<vtkIdType>(this->Offsets.size()) - 1; }
  vtkIdType GetRowSize(vtkIdType row) const { return this->Offsets[row + 1] - this->Offsets[row]; }
  const vtkIdType* GetRow(vtkIdType row) const { return this->Values.data() + this->Offsets[row]; }
};

/// Counts of what preparing the host surface did to the input.
struct vtkRemeshPreparationCounts
{
  vtkIdType InputPoints = 0;
  vtkIdType InputCells = 0;
  vtkIdType InputTriangles = 0;       ///< triangles after splitting polygons and strips
  vtkIdType TriangulatedPolygons = 0; ///< polygons (> 3 points) split into triangles
  vtkIdType TriangulatedStrips = 0;   ///< triangle strips split into triangles
  vtkIdType SkippedVertices = 0;      ///< vertex cells put aside
  vtkIdType SkippedLines = 0;         ///< line cells put aside
  vtkIdType NonFinitePoints = 0;      ///< points with a NaN or infinite coordinate
  vtkIdType NonFiniteFaces = 0;       ///< faces dropped because they use such a point
  vtkIdType InvalidFaces = 0;         ///< faces dropped: a point id out of range
  vtkIdType MergedPoints = 0;         ///< points merged into another within the tolerance
  vtkIdType DegenerateFaces = 0;      ///< faces dropped: repeated vertex or zero area
  vtkIdType DuplicateFaces = 0;       ///< faces dropped: same three vertices as another
};

/// The triangulated, merged and cleaned input: what every later stage reads.
struct vtkRemeshPreparedSurface
{
  vtkRemeshStatus Status;
  std::vector<double> Points;               ///< 3 per point (merged, double)
  std::vector<vtkIdType> Triangles;         ///< 3 per face
  std::vector<vtkIdType> FaceToInputCell;   ///< input cell each face came from
  std::vector<vtkIdType> PointToInputPoint; ///< one input point per prepared point
  double MergeTolerance = 0.0;              ///< absolute tolerance used for merging
  std::array<double, 6> Bounds{ { 0, 0, 0, 0, 0, 0 } };
  vtkRemeshPreparationCounts Counts;

  vtkIdType GetNumberOfPoints() const { return static_cast<vtkIdType>(this->Points.size() / 3); }
  vtkIdType GetNumberOfFaces() const { return static_cast<vtkIdType>(this->Triangles.size() / 3); }
};

/// What a host edge is, as far as feature recovery is concerned.
enum class vtkRemeshEdgeKind : std::uint8_t
{
  Smooth = 0,      ///< interior, not a feature
  Ridge = 1,       ///< normals of its two faces differ by more than the feature angle
  Boundary = 2,    ///< one face only
  NonManifold = 3, ///< three or more faces
  Region = 4,      ///< its faces carry different region labels
  User = 5,        ///< marked by the user's feature-edge input
};

/// A name for an edge kind, as used in reports and the lines' `LineKind` array.
inline const char* vtkRemeshEdgeKindName(vtkRemeshEdgeKind kind)
{
  switch (kind)
  {
    case vtkRemeshEdgeKind::Smooth:
      return "smooth";
    case vtkRemeshEdgeKind::Ridge:
      return "ridge";
    case vtkRemeshEdgeKind::Boundary:
      return "boundary";
    case vtkRemeshEdgeKind::NonManifold:
      return "non-manifold";
    case vtkRemeshEdgeKind::Region:
      return "region";
    case vtkRemeshEdgeKind::User:
      return "user";
  }
  return "unknown";
}

/// Why a vertex is a corner (bit flags, a vertex may have several reasons).
enum vtkRemeshCornerReason : std::uint8_t
{
  vtkRemeshCornerNone = 0,
  vtkRemeshCornerLineEnd = 1,     ///< on exactly one line edge (a dangling end)
  vtkRemeshCornerJunction = 2,    ///< on more than two line edges
  vtkRemeshCornerTurn = 4,        ///< on two line edges that turn by more than the corner angle
  vtkRemeshCornerNonManifold = 8, ///< its faces form more than one fan
  vtkRemeshCornerLoopSeed = 16,   ///< chosen to open a closed line loop without a corner
  vtkRemeshCornerKindChange = 32, ///< on two line edges of different kinds
};

/// A discrete line: a chain of feature edges from corner to corner.
struct vtkRemeshLine
{
  std::vector<vtkIdType> Vertices; ///< host vertices; Front() and Back() are corners
  std::vector<vtkIdType> Edges;    ///< host edges, Edges[i] joins Vertices[i] and [i+1]
  vtkRemeshEdgeKind Kind = vtkRemeshEdgeKind::Ridge;
  bool Closed = false;            ///< Front() == Back()
  std::vector<vtkIdType> Patches; ///< patches on its sides (sorted, unique)
  bool Internal = false;          ///< lies inside one patch, which sees it from both sides
};

/// Feature edges, corners and lines of a host surface.
struct vtkRemeshFeatures
{
  std::vector<vtkRemeshEdgeKind> EdgeKinds; ///< per host edge
  std::vector<std::uint8_t> CornerReasons;  ///< per host vertex, vtkRemeshCornerReason bits
  std::vector<vtkIdType> EdgeLine;          ///< per host edge: its line, or -1
  std::vector<vtkRemeshLine> Lines;
  vtkIdType NumberOfFeatureEdges = 0; ///< edges that are not smooth
  vtkIdType NumberOfRidgeEdges = 0;
  vtkIdType NumberOfBoundaryEdges = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType NumberOfRegionEdges = 0;
  vtkIdType NumberOfUserEdges = 0;
  vtkIdType NumberOfCorners = 0;
  vtkIdType NumberOfNonManifoldVertices = 0;
  vtkIdType UnmatchedUserSegments = 0; ///< user segments that match no host edge

  bool IsCorner(vtkIdType vertex) const { return this->CornerReasons[vertex] != 0; }
};

/// One oriented use of a line in a patch boundary loop.
struct vtkRemeshLineUse
{
  vtkIdType Line = -1;
  bool Reversed = false; ///< the loop runs from the line's Back() to its Front()
};

/// Faces grouped into patches, with each patch's boundary loops.
struct vtkRemeshPatches
{
  vtkRemeshStatus Status;
  std::vector<vtkIdType> FacePatch; ///< per host face
  vtkIdType NumberOfPatches = 0;
  vtkIdType NumberOfComponents = 0;   ///< edge-connected components of the host
  vtkRemeshCompressedRows PatchFaces; ///< faces of each patch, ascending
  /// Per patch: its boundary loops, each an ordered list of line uses that
  /// keeps the patch on its left (for faces oriented counter-clockwise).
  std::vector<std::vector<std::vector<vtkRemeshLineUse>>> Loops;
};

/// Where a point of the new mesh comes from.
enum class vtkRemeshPointKind : std::uint8_t
{
  Corner = 0,   ///< a corner of the host (kept exactly)
  Line = 1,     ///< on a discrete line
  Interior = 2, ///< inside a patch
};

/// The points of the new mesh, each with its host face and barycentric
/// coordinates there (surface-to-surface interpolation, paper §5).
struct vtkRemeshMeshPoints
{
  std::vector<double> X;           ///< 3 per point
  std::vector<vtkIdType> HostFace; ///< per point
  std::vector<double> Bary;        ///< 3 per point: weights of the host face's corners
  std::vector<vtkRemeshPointKind> Kind;
  std::vector<vtkIdType> Owner; ///< host vertex (corner), line, or patch

  vtkIdType GetNumberOfPoints() const { return static_cast<vtkIdType>(this->HostFace.size()); }
  const double* GetPoint(vtkIdType id) const { return this->X.data() + 3 * id; }
  /// Drops the points from `count` on (those of a patch that is meshed again).
  void Truncate(vtkIdType count)
  {
    const std::size_t n = static_cast<std::size_t>(count);
    this->X.resize(3 * n);
    this->HostFace.resize(n);
    this->Bary.resize(3 * n);
    this->Kind.resize(n);
    this->Owner.resize(n);
  }
  vtkIdType Add(const double x[3],
    vtkIdType face,
    const double bary[3],
    vtkRemeshPointKind kind,
    vtkIdType owner)
  {
    this->X.insert(this->X.end(), x, x + 3);
    this->HostFace.push_back(face);
    this->Bary.insert(this->Bary.end(), bary, bary + 3);
    this->Kind.push_back(kind);
    this->Owner.push_back(owner);
    return static_cast<vtkIdType>(this->HostFace.size()) - 1;
  }
};

/// The discretised lines: per line, the new points from its first corner to
/// its last (global ids in vtkRemeshMeshPoints).
struct vtkRemeshLinePoints
{
  std::vector<std::vector<vtkIdType>> Points; ///< per line
  std::vector<vtkIdType> CornerPoint;         ///< per host vertex: its point, or -1
  /// Non-manifold host vertices (parts touching at a point): each has a
  /// CornerPoint that every patch around must keep, on its lines or not.
  std::vector<vtkIdType> PinchCorners;
  /// Chords split because they and their host path enclosed another point.
  vtkIdType SplitChords = 0;
  /// Per patch (or empty): 1 where merged corners left its loops with every
  /// side met by its reverse (a sliver face between two one-segment lines
  /// and a short one): it has no triangle, its two lines share one segment.
  std::vector<char> VanishedPatches;
  /// Per patch (or empty): its loops round a vanished island, now slits
  /// that the patch is meshed across (one hole fewer each).
  std::vector<int> SlitLoops;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshTypes.h
