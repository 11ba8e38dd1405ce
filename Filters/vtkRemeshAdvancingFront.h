// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshAdvancingFront
 * @brief triangulates one patch by an advancing front on the host (paper §3-4).
 *
 * Consumes a patch's locator (projection onto its host faces), the sizing
 * field and the initial front (the discretised boundary loops as directed
 * sides with the patch on their left; empty for a closed patch, which is
 * then seeded with one triangle on its largest face). Appends new interior
 * points to the vtkRemeshMeshPoints and the patch's triangles to `triangles`.
 *
 * Each step takes the shortest side (failed sides wait behind all others),
 * builds a tangent frame from the host normal at its midpoint, places the
 * best point at the desired size, prefers an existing front point near it,
 * and accepts the first candidate whose triangle is well shaped, does not
 * cross the front and holds no front point, all checked in 2D in the tangent
 * plane (§4.1). Front points and sides are filtered by their normals and by
 * their distance from the tangent plane (§4.2-4.3), so the other side of a
 * thin part or a fold does not interfere. New points are projected onto the
 * patch (never another patch). A side that fails is retried later with
 * relaxed criteria; holes the front leaves are closed by ear clipping in
 * their own tangent plane.
 */
#ifndef vtkRemeshAdvancingFront_h
#define vtkRemeshAdvancingFront_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs
#include "vtkType.h"                                 // for VTK_LONG_MAX

#include <array>      // for std::array
#include <functional> // for std::function
#include <vector>     // for std::vector

class vtkRemeshEdgeSet;
class vtkRemeshHostLocator;
class vtkRemeshSizingField;
class vtkRemeshVisibility;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshAdvancingFront
{
public:
  /// Counts of one run.
  struct Counts
  {
    vtkIdType Triangles = 0;
    vtkIdType NewPoints = 0;
    vtkIdType ExistingPoints = 0;       ///< triangles closed onto an existing front point
    vtkIdType Retries = 0;              ///< sides that failed once and were tried again
    vtkIdType EarClipped = 0;           ///< triangles made by the final hole closing
    vtkIdType Reopened = 0;             ///< times triangles around a stuck front were removed
    vtkIdType TurnRepairs = 0; ///< times a closed front was remeshed round triangles it turned over
    vtkIdType FannedHoles = 0; ///< last holes closed as fans round a new point (no clean ears)
    vtkIdType DroppedDanglingLines = 0; ///< dangling lines the mesh closed over, given up
    vtkIdType DroppedInnerLines = 0;    ///< inner lines the front could not close round, given up
    vtkIdType Intersecting = 0; ///< patch meshes refused because their triangles intersect
    vtkIdType TurnedLineTriangles = 0; ///< refused by RejectTurnedLineTriangles
    vtkIdType OutOfWork = 0;           ///< fronts given up at their work limit

    Counts& operator+=(const Counts& other)
    {
      this->Triangles += other.Triangles;
      this->NewPoints += other.NewPoints;
      this->ExistingPoints += other.ExistingPoints;
      this->Retries += other.Retries;
      this->EarClipped += other.EarClipped;
      this->Reopened += other.Reopened;
      this->TurnRepairs += other.TurnRepairs;
      this->FannedHoles += other.FannedHoles;
      this->DroppedDanglingLines += other.DroppedDanglingLines;
      this->DroppedInnerLines += other.DroppedInnerLines;
      this->Intersecting += other.Intersecting;
      this->TurnedLineTriangles += other.TurnedLineTriangles;
      this->OutOfWork += other.OutOfWork;
      return *this;
    }
  };

  /// Smallest angle (degrees) of a new triangle on the first try of a side.
  double MinimumAngle = 30.0;
  /// Patch id stored as the owner of new points.
  vtkIdType Patch = 0;
  /// V - E + F of the patch on the input; the closed front must give the
  /// same, or the patch counts as not meshed (a fold or a missed hole).
  /// Not checked when left at its default.
  long ExpectedEulerCharacteristic = VTK_LONG_MAX;
  /// Edges (vtkRemeshEdgeSet::UndirectedKey of global point ids) that the
  /// patches meshed before use inside themselves between two of their
  /// boundary points, or null. No triangle here may use one: where two
  /// patches share all of a small boundary (the two sheets of a flattened
  /// part), both could take the same chord, and four triangles would meet
  /// on it.
  const vtkRemeshEdgeSet* TakenEdges = nullptr;
  /// Edges (vtkRemeshEdgeSet::UndirectedKey of global point ids) of every
  /// line, and of this patch's lines, or null: no triangle here may use an
  /// edge of a line that does not bound this patch. A line between two
  /// corners that are both on this patch's boundary belongs to the patches
  /// on its sides only; a triangle here along it would be a third on it.
  const vtkRemeshEdgeSet* LineEdges = nullptr;
  const vtkRemeshEdgeSet* PatchLineEdges = nullptr;
  /// If set, a failed Execute() appends the line points and corners (global
  /// ids) at the ends of the sides it could not close: where it got stuck.
  std::vector<vtkIdType>* StuckLinePoints = nullptr;
  /// A closed front with a triangle turned over (facing against the host
  /// and its points' normals) does not count as meshed, and no triangle of
  /// three line points may lie along another patch (see the front's
  /// OnOwnSurface); off, the last resort of vtkRemeshPatchMeshing.
  bool RejectTurnedTriangles = true;
  /// No triangle of three line points may turn from its patch by more than
  /// 78 degrees (cosine 0.2 between its normal and the host's under its
  /// centroid): where a front closes round a thin part or an inner ridge by
  /// turning such a triangle over, a fold. vtkRemeshPatchMeshing runs the
  /// front without this where it cannot close with it.
  bool RejectTurnedLineTriangles = true;
  /// The angle of visibility from the host's curvature (§4.3), or null for
  /// a fixed one (an unbuilt vtkRemeshVisibility's: 70 degrees on the first
  /// tries, 85 on the relaxed ones).
  const vtkRemeshVisibility* Visibility = nullptr;
  /// Where the front stays stuck, the triangles round it are removed and it
  /// advances again, over a wider region each round (up to 5 rounds); the
  /// region of round k is remeshed at ReopenScales[k] times the size (graded
  /// back to the size over two sizes beyond it; 1 past the end).
  std::vector<double> ReopenScales;
  /// If set, called every 1024 triangles with the fraction of the triangles
  /// the patch's area asks for that are made (below 1); returning true stops
  /// the front, and Execute() fails with the message "aborted".
  std::function<bool(double)> Progress;

  /// The triangles from `first` on must form a surface with the patch's
  /// boundary and topology: every edge on two triangles that run along it in
  /// opposite directions, except the sides of `front` (less `dropped`), each
  /// on exactly one triangle that runs along it; and V - E + F = `expected`
  /// (unless VTK_LONG_MAX).
  static vtkRemeshStatus CheckPatchMesh(const std::vector<std::array<vtkIdType, 2>>& front,
    const std::vector<std::array<vtkIdType, 2>>& dropped,
    const std::vector<vtkIdType>& triangles,
    std::size_t first,
    long expected);

  vtkRemeshStatus Execute(vtkRemeshHostLocator& locator,
    const vtkRemeshSizingField& size,
    const std::vector<std::array<vtkIdType, 2>>& front,
    vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    Counts& counts) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshAdvancingFront.h
