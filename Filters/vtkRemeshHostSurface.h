// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshHostSurface
 * @brief the input triangulation with its edge table, neighbours and normals.
 *
 * Built once from a vtkRemeshPreparedSurface; every later stage reads it.
 * Holds points (double), triangles, the vertex-to-face rows, the edge table
 * (each edge once, smaller vertex first) with the faces on each edge, the
 * three edges of each face (edge k joins corners k and k+1) and unit face
 * normals and areas.
 *
 * Orientation: where some manifold edge is wound the same way by both of its
 * faces, faces are made consistent across manifold edges, per edge-connected
 * component, by a breadth-first walk; the orientation held by the larger area
 * of a component wins. Edges that were inconsistent before,
 * faces that were flipped, and edges that stay inconsistent (a non-orientable
 * component) are counted. Non-manifold edges do not carry orientation.
 *
 * Cost: linear in the number of faces (edges found per smallest vertex).
 */
#ifndef vtkRemeshHostSurface_h
#define vtkRemeshHostSurface_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshPreparedSurface

#include <array>  // for std::array
#include <vector> // for std::vector

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshHostSurface
{
public:
  std::vector<double> Points;                  ///< 3 per vertex
  std::vector<vtkIdType> Triangles;            ///< 3 per face, consistently oriented
  std::vector<std::array<vtkIdType, 2>> Edges; ///< (smaller, larger) vertex
  std::vector<vtkIdType> FaceEdges;            ///< 3 per face: edge k joins corners k, k+1
  /// 3 per face: the half-edge 3g+j on the other side of half-edge 3f+k (the
  /// edge from corner k to k+1 of face f); -1 on a boundary edge, -2 on a
  /// non-manifold edge (then EdgeFaces lists the faces).
  std::vector<vtkIdType> Twins;
  /// Per edge: 1 if it has two faces that run along it in opposite directions.
  std::vector<char> EdgeConsistent;
  vtkRemeshCompressedRows EdgeFaces;   ///< faces of each edge, ascending
  vtkRemeshCompressedRows VertexFaces; ///< faces of each vertex, ascending
  std::vector<double> FaceNormals;     ///< 3 per face, unit (zero if degenerate)
  std::vector<double> FaceAreas;       ///< per face
  std::vector<char> FaceFlipped;       ///< per face: reversed by orientation repair
  std::array<double, 6> Bounds{ { 0, 0, 0, 0, 0, 0 } };

  vtkIdType InconsistentEdges = 0;  ///< manifold edges wound the same way, as read
  vtkIdType ReorientedFaces = 0;    ///< faces flipped by orientation repair
  vtkIdType NonOrientableEdges = 0; ///< still inconsistent after repair
  bool OrientationRepaired = false; ///< built with Options::RepairOrientation

  /// Options of Build().
  struct Options
  {
    bool RepairOrientation = true;
  };

  /// Builds the host from a prepared surface (which must have Status.Ok).
  static vtkRemeshHostSurface Build(const vtkRemeshPreparedSurface& prepared,
    const Options& options);
  static vtkRemeshHostSurface Build(const vtkRemeshPreparedSurface& prepared)
  {
    return Build(prepared, Options());
  }
  /// Builds the host from points and triangles that it takes over (no copy).
  static vtkRemeshHostSurface Build(std::vector<double>&& points,
    std::vector<vtkIdType>&& triangles,
    const std::array<double, 6>& bounds,
    const Options& options);

  vtkIdType GetNumberOfPoints() const { return static_cast<vtkIdType>(this->Points.size() / 3); }
  vtkIdType GetNumberOfFaces() const { return static_cast<vtkIdType>(this->Triangles.size() / 3); }
  vtkIdType GetNumberOfEdges() const { return static_cast<vtkIdType>(this->Edges.size()); }
  const double* GetPoint(vtkIdType vertex) const { return this->Points.data() + 3 * vertex; }
  const double* GetFaceNormal(vtkIdType face) const { return this->FaceNormals.data() + 3 * face; }

  /// True if `face` runs along `edge` from its smaller to its larger vertex.
  bool RunsForward(vtkIdType face, vtkIdType edge) const
  {
    const int k = this->LocalEdge(face, edge);
    return k >= 0 && this->Triangles[3 * face + k] == this->Edges[edge][0];
  }

  /// The corner index k (0..2) of `face` whose edge k is `edge`, or -1.
  int LocalEdge(vtkIdType face, vtkIdType edge) const
  {
    const vtkIdType* edges = this->FaceEdges.data() + 3 * face;
    return edges[0] == edge ? 0 : (edges[1] == edge ? 1 : (edges[2] == edge ? 2 : -1));
  }

  /// The edge joining vertices a and b, or -1 if there is none.
  vtkIdType FindEdge(vtkIdType a, vtkIdType b) const;

  /// The length of the polyline through `vertices` (a line's host path).
  double PathLength(const std::vector<vtkIdType>& vertices) const;

  /// The corner index (0..2) of `face` at `vertex` (which must be one).
  int Corner(vtkIdType face, vtkIdType vertex) const
  {
    const vtkIdType* corners = this->Triangles.data() + 3 * face;
    return corners[0] == vertex ? 0 : (corners[1] == vertex ? 1 : 2);
  }

  /// The sides of the faces round `vertex`: faces joined across the edges
  /// at the vertex that have two faces and are on no line (`edgeLine`: the
  /// line of each edge or -1, as vtkRemeshFeatures::EdgeLine; empty: none).
  /// `sides[i]` (for face i of VertexFaces' row) is the same for the faces
  /// of one side: the position in the row of one of them.
  void VertexSides(vtkIdType vertex,
    const std::vector<vtkIdType>& edgeLine,
    std::vector<vtkIdType>& sides) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshHostSurface.h
