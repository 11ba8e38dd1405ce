// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshHostLocator
 * @brief host-face location and projection onto one patch (paper §5).
 *
 * For a point in space it finds the closest point on the host faces of one
 * patch, the face that holds it and its barycentric coordinates. It never
 * leaves the patch, so a point near a ridge is projected onto its own side.
 *
 * The search is the paper's cascade: a neighbour-to-neighbour walk from a hint
 * face (the previous host), across smooth edges only, towards the face whose
 * plane holds the point inside its edges; if the walk ends farther than
 * `WalkAcceptance` from the patch, or stalls, a vtkCellLocator (octree) over
 * the patch's faces, built on first use; brute force over the patch's faces
 * only when neither answers. Counts of each kind are kept.
 *
 * Cost: a walk is a few steps when the hint is close; the octree is built
 * once per patch in O(n log n), on a copy of the patch's own vertices. One
 * thread at a time per locator (it keeps counts and a scratch cell); the
 * locators of different patches may work on different threads at once.
 */
#ifndef vtkRemeshHostLocator_h
#define vtkRemeshHostLocator_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkIdType
#include "vtkSmartPointer.h"                         // for the octree

#include <array>         // for std::array
#include <unordered_map> // for std::unordered_map
#include <vector>        // for std::vector

class vtkCellLocator;
class vtkGenericCell;
class vtkRemeshHostSurface;

/// Where a point lands on the host.
struct vtkRemeshHostPoint
{
  vtkIdType Face = -1;
  double Bary[3] = { 0, 0, 0 }; ///< weights of the face's corners 0, 1, 2
  double X[3] = { 0, 0, 0 };    ///< the projected point
  double Distance = 0.0;        ///< from the query point to X
};

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshHostLocator
{
public:
  /// Counts of how queries were answered.
  struct Counts
  {
    vtkIdType Walks = 0;
    vtkIdType Octree = 0;
    vtkIdType BruteForce = 0;
  };

  /// Locator over the faces of `patch` (from patches.PatchFaces); `host` and
  /// `patches` must outlive it. Locators of different patches share nothing
  /// they write (each octree has its own copy of its patch's vertices), so
  /// they may be used on different threads at once.
  vtkRemeshHostLocator(
    const vtkRemeshHostSurface& host, const vtkRemeshPatches& patches, vtkIdType patch);
  ~vtkRemeshHostLocator();
  vtkRemeshHostLocator(const vtkRemeshHostLocator&) = delete;
  vtkRemeshHostLocator& operator=(const vtkRemeshHostLocator&) = delete;

  /// A walk that ends farther than this from the patch is not trusted.
  double WalkAcceptance = 0.0;

  /// Closest point of the patch to `x`; `hint` is a face of the patch or -1.
  vtkRemeshHostPoint Project(const double x[3], vtkIdType hint);

  /// Projection for a side along `direction` through x (paper §4.4, eq. 1):
  /// of the faces as close to x as the closest one (x on a host edge or
  /// vertex, as on a ridge or an internal line), the one that lies most to
  /// the left of the side, seen along its own normal.
  vtkRemeshHostPoint ProjectOnLeft(const double x[3], vtkIdType hint, const double direction[3]);

  /// The unit normal of a host face.
  const double* FaceNormal(vtkIdType face) const;

  /// Of the faces of the patch that hold the point at `bary` of `face` (that
  /// face; also the one across the edge the point lies on; all round the
  /// vertex it is), the largest cosine between a face normal and
  /// `direction`. A point on a line faces the sides that touch it there.
  double Facing(vtkIdType face, const double bary[3], const double direction[3]) const;

  /// For `at`, the projection of x onto this patch: whether it ended on the
  /// patch's boundary (a host edge or vertex) next to a face of another
  /// patch that lies less than half as far from x. Then x lies along that
  /// other patch, not this one (a chord across a strip of another patch
  /// between two of this patch's lines).
  bool NearerOtherPatch(const double x[3], const vtkRemeshHostPoint& at) const;
  /// The patch's smooth normal at barycentric coordinates `bary` of `face`:
  /// area-weighted vertex normals of this patch's faces only (so a ridge
  /// point gets the normal of this side), interpolated and normalised. Far
  /// less noisy than single face normals on scans and sliver tessellations.
  /// With `EdgeLine`, a vertex on an internal line of the patch has one
  /// normal per side of it (the faces around it joined across edges that are
  /// not on a line), so the two sides of an internal ridge or of a thin
  /// part's edge keep their own.
  void Normal(vtkIdType face, const double bary[3], double normal[3]);

  /// The line of each host edge or -1 (vtkRemeshFeatures::EdgeLine), or
  /// null; read when the normals are first built.
  const std::vector<vtkIdType>* EdgeLine = nullptr;

  /// The point at barycentric coordinates `bary` of `face`.
  void Evaluate(vtkIdType face, const double bary[3], double x[3]) const;

  /// Closest point of one triangle to `x`, with barycentric coordinates.
  static double ClosestPointOnTriangle(const double x[3],
    const double* a,
    const double* b,
    const double* c,
    double closest[3],
    double bary[3]);

  const Counts& GetCounts() const { return this->QueryCounts; }
  vtkIdType GetPatch() const { return this->Patch; }
  const std::vector<vtkIdType>& GetFaces() const { return this->Faces; }

private:
  /// The host faces round the point at `bary` of `face` when it lies on an
  /// edge (the edge's faces) or at a vertex (the vertex's), of any patch, in
  /// `faces`; returns their count, 0 (and null) inside the face.
  vtkIdType FacesHolding(vtkIdType face, const double bary[3], const vtkIdType*& faces) const;
  bool Walk(const double x[3], vtkIdType start, vtkRemeshHostPoint& result) const;
  void BuildOctree();

  const vtkRemeshHostSurface& Host;
  const std::vector<vtkIdType>& FacePatch;
  vtkIdType Patch;
  std::vector<vtkIdType> Faces;      ///< the patch's host faces (octree cell -> host face)
  std::vector<double> VertexNormals; ///< 3 per patch vertex, built on first use
  std::vector<double> VertexNormalLengths; ///< of each of VertexNormals
  std::vector<vtkIdType> VertexSlot; ///< host vertex -> patch vertex (or -1)
  /// Faces at a vertex with more than one side: the normal slot per corner
  /// (-1: the vertex's own slot).
  std::unordered_map<vtkIdType, std::array<vtkIdType, 3>> CornerSlots;
  void BuildNormals();
  void Slots(vtkIdType face, vtkIdType slots[3]) const; ///< normal slots of a face's corners
  vtkSmartPointer<vtkCellLocator> Octree;
  /// Scratch cell of the octree queries, made with the octree: a
  /// vtkGenericCell per query cost more than the query itself.
  vtkSmartPointer<vtkGenericCell> OctreeCell;
  Counts QueryCounts;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshHostLocator.h
