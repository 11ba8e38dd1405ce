// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Feature recovery on a discrete surface (Löhner 1996, §2).
 *
 * Terms: a feature edge is any edge that is not smooth (see the header for the
 * kinds); a corner is a vertex where a line must start or end; a line is a
 * maximal chain of feature edges whose inner vertices are not corners.
 *
 * Passes:
 *   1. classify every edge (data parallel, one kind per edge);
 *   2. vertex -> feature edge rows (count, prefix sum, fill);
 *   3. corners from the number, turn and kinds of the feature edges at each
 *      vertex, and from the fans of faces around it;
 *   4. trace lines from corners in ascending vertex order; then every chain
 *      left is a closed loop without a corner: the first vertex met in
 *      ascending order is its smallest, it becomes the loop's corner.
 */
#include "vtkRemeshFeatureDetection.h"

#include "vtkMath.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshStretch.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace
{
struct ClassifyEdges
{
  const vtkRemeshHostSurface& Host;
  const vtkRemeshFeatureDetection& Options;
  const std::vector<char>& UserMarks;
  double CosineFeatureAngle;
  std::vector<vtkRemeshEdgeKind>& Kinds;

  void operator()(vtkIdType begin, vtkIdType end) const
  {
    const bool regions = !this->Options.FaceRegions.empty();
    for (vtkIdType e = begin; e < end; ++e)
    {
      const vtkIdType count = this->Host.EdgeFaces.GetRowSize(e);
      vtkRemeshEdgeKind kind = vtkRemeshEdgeKind::Smooth;
      if (count > 2)
      {
        kind = vtkRemeshEdgeKind::NonManifold;
      }
      else if (count == 1)
      {
        kind = vtkRemeshEdgeKind::Boundary;
      }
      else
      {
        const vtkIdType* faces = this->Host.EdgeFaces.GetRow(e);
        if (regions && this->Options.FaceRegions[faces[0]] != this->Options.FaceRegions[faces[1]])
        {
          kind = vtkRemeshEdgeKind::Region;
        }
        else if (this->UserMarks[e])
        {
          kind = vtkRemeshEdgeKind::User;
        }
        else if (!this->Host.EdgeConsistent[e] && this->Host.OrientationRepaired)
        {
          // Where the orientation repair could not make the two faces agree
          // (a non-orientable part): a line, so that every patch is
          // orientable (the front cannot mesh one that is not).
          kind = vtkRemeshEdgeKind::Ridge;
        }
        else if (this->Options.DetectRidges &&
                 (this->Options.SuppressedRidges.empty() || !this->Options.SuppressedRidges[e]))
        {
          double n0[3], n1[3];
          std::copy_n(this->Host.GetFaceNormal(faces[0]), 3, n0);
          std::copy_n(this->Host.GetFaceNormal(faces[1]), 3, n1);
          if (this->Options.Stretch.size() == 9)
          {
            // A normal of the host is S^-T times the input's: the input's
            // is S times the host's (S symmetric).
            vtkRemeshStretch::Apply(this->Options.Stretch, n0);
            vtkRemeshStretch::Apply(this->Options.Stretch, n1);
            vtkMath::Normalize(n0);
            vtkMath::Normalize(n1);
          }
          double cosine = vtkMath::Dot(n0, n1);
          // Faces wound the same way along the edge disagree in orientation:
          // compare one normal reversed, so a flip does not fake a ridge.
          if (!this->Host.EdgeConsistent[e])
          {
            cosine = -cosine;
          }
          if (cosine < this->CosineFeatureAngle)
          {
            kind = vtkRemeshEdgeKind::Ridge;
          }
        }
      }
      this->Kinds[e] = kind;
    }
  }
};

//------------------------------------------------------------------------------
// Number of fans of faces around `vertex`: faces joined through the edges
// they share at that vertex (any number of faces per edge). A walk from each
// unvisited face; `visited` and `stack` are scratch space.
int CountFans(const vtkRemeshHostSurface& host,
  vtkIdType vertex,
  std::vector<char>& visited,
  std::vector<vtkIdType>& stack)
{
  const vtkIdType* faces = host.VertexFaces.GetRow(vertex);
  const vtkIdType count = host.VertexFaces.GetRowSize(vertex);
  visited.assign(count, 0);
  int fans = 0;
  vtkIdType seen = 0;
  for (vtkIdType seed = 0; seed < count && seen < count; ++seed)
  {
    if (visited[seed])
    {
      continue;
    }
    ++fans;
    visited[seed] = 1;
    ++seen;
    stack.assign(1, seed);
    while (!stack.empty())
    {
      const vtkIdType f = faces[stack.back()];
      stack.pop_back();
      const vtkIdType* t = host.Triangles.data() + 3 * f;
      const int c = t[0] == vertex ? 0 : (t[1] == vertex ? 1 : 2);
      for (const vtkIdType edge :
        { host.FaceEdges[3 * f + c], host.FaceEdges[3 * f + (c + 2) % 3] })
      {
        const vtkIdType* edgeFaces = host.EdgeFaces.GetRow(edge);
        for (vtkIdType j = 0; j < host.EdgeFaces.GetRowSize(edge); ++j)
        {
          // Faces of a vertex are sorted: find the other face's slot.
          const vtkIdType other =
            static_cast<vtkIdType>(std::lower_bound(faces, faces + count, edgeFaces[j]) - faces);
          if (!visited[other])
          {
            visited[other] = 1;
            ++seen;
            stack.push_back(other);
          }
        }
      }
    }
  }
  return fans;
}

//------------------------------------------------------------------------------
// True if the faces around `vertex` form more than one fan. Turns around the
// vertex through the half-edge twins (both ways from the first face) and
// counts the faces met; only vertices on a non-manifold edge take the general
// walk of CountFans.
bool IsNonManifoldVertex(const vtkRemeshHostSurface& host,
  vtkIdType vertex,
  std::vector<char>& visited,
  std::vector<vtkIdType>& stack)
{
  const vtkIdType count = host.VertexFaces.GetRowSize(vertex);
  if (count < 2)
  {
    return false;
  }
  const vtkIdType start = host.VertexFaces.GetRow(vertex)[0];
  vtkIdType met = 1;
  for (int direction = 0; direction < 2; ++direction)
  {
    vtkIdType f = start;
    const vtkIdType* t = host.Triangles.data() + 3 * f;
    const int c0 = t[0] == vertex ? 0 : (t[1] == vertex ? 1 : 2);
    // Leave the start face through its edge after (0) or before (1) the vertex.
    int leave = direction == 0 ? c0 : (c0 + 2) % 3;
    for (vtkIdType steps = 0; steps < count; ++steps)
    {
      const vtkIdType twin = host.Twins[3 * f + leave];
      if (twin == -2)
      {
        return CountFans(host, vertex, visited, stack) > 1;
      }
      if (twin < 0)
      {
        break; // a boundary: the other direction goes on from the start
      }
      f = twin / 3;
      if (f == start)
      {
        return met < count; // closed fan
      }
      ++met;
      const int entered = static_cast<int>(twin % 3);
      const vtkIdType* g = host.Triangles.data() + 3 * f;
      const int c = g[0] == vertex ? 0 : (g[1] == vertex ? 1 : 2);
      leave = entered == c ? (c + 2) % 3 : c;
    }
  }
  return met < count;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshFeatures vtkRemeshFeatureDetection::Execute(const vtkRemeshHostSurface& host) const
{
  vtkRemeshFeatures features;
  const vtkIdType numberOfEdges = host.GetNumberOfEdges();
  const vtkIdType numberOfPoints = host.GetNumberOfPoints();

  // 1. Edge kinds.
  std::vector<char> userMarks(numberOfEdges, 0);
  for (const auto& pair : this->UserEdges)
  {
    const vtkIdType edge = host.FindEdge(pair[0], pair[1]);
    if (edge >= 0)
    {
      userMarks[edge] = 1;
    }
    else
    {
      ++features.UnmatchedUserSegments;
    }
  }
  features.EdgeKinds.assign(numberOfEdges, vtkRemeshEdgeKind::Smooth);
  ClassifyEdges classify{ host,
    *this,
    userMarks,
    std::cos(vtkMath::RadiansFromDegrees(std::min(180.0, std::max(0.0, this->FeatureAngle)))),
    features.EdgeKinds };
  vtkSMPTools::For(0, numberOfEdges, classify);
  for (vtkRemeshEdgeKind kind : features.EdgeKinds)
  {
    switch (kind)
    {
      case vtkRemeshEdgeKind::Smooth:
        continue;
      case vtkRemeshEdgeKind::Ridge:
        ++features.NumberOfRidgeEdges;
        break;
      case vtkRemeshEdgeKind::Boundary:
        ++features.NumberOfBoundaryEdges;
        break;
      case vtkRemeshEdgeKind::NonManifold:
        ++features.NumberOfNonManifoldEdges;
        break;
      case vtkRemeshEdgeKind::Region:
        ++features.NumberOfRegionEdges;
        break;
      case vtkRemeshEdgeKind::User:
        ++features.NumberOfUserEdges;
        break;
    }
    ++features.NumberOfFeatureEdges;
  }

  // 2. Vertex -> feature edges.
  vtkRemeshCompressedRows vertexEdges;
  vertexEdges.Offsets.assign(numberOfPoints + 1, 0);
  for (vtkIdType e = 0; e < numberOfEdges; ++e)
  {
    if (features.EdgeKinds[e] != vtkRemeshEdgeKind::Smooth)
    {
      ++vertexEdges.Offsets[host.Edges[e][0] + 1];
      ++vertexEdges.Offsets[host.Edges[e][1] + 1];
    }
  }
  std::partial_sum(
    vertexEdges.Offsets.begin(), vertexEdges.Offsets.end(), vertexEdges.Offsets.begin());
  vertexEdges.Values.resize(vertexEdges.Offsets.back());
  {
    std::vector<vtkIdType> fill(vertexEdges.Offsets.begin(), vertexEdges.Offsets.end() - 1);
    for (vtkIdType e = 0; e < numberOfEdges; ++e)
    {
      if (features.EdgeKinds[e] != vtkRemeshEdgeKind::Smooth)
      {
        vertexEdges.Values[fill[host.Edges[e][0]]++] = e;
        vertexEdges.Values[fill[host.Edges[e][1]]++] = e;
      }
    }
  }
  auto otherEnd = [&](vtkIdType edge, vtkIdType vertex)
  { return host.Edges[edge][0] == vertex ? host.Edges[edge][1] : host.Edges[edge][0]; };

  // A direction of the host's space in the input's: S^-1 times it.
  std::vector<double> inverse;
  if (this->Stretch.size() == 9)
  {
    double m[3][3], mi[3][3];
    for (int i = 0; i < 9; ++i)
    {
      m[i / 3][i % 3] = this->Stretch[i];
    }
    vtkMath::Invert3x3(m, mi);
    for (int i = 0; i < 9; ++i)
    {
      inverse.push_back(mi[i / 3][i % 3]);
    }
  }
  // Whether the chain a -> p -> b turns by more than the angle of `cosine`
  // at p, measured in the input's space.
  auto turns = [&](vtkIdType a, vtkIdType p, vtkIdType b, double cosine)
  {
    const double* x = host.GetPoint(p);
    const double* xa = host.GetPoint(a);
    const double* xb = host.GetPoint(b);
    double incoming[3] = { x[0] - xa[0], x[1] - xa[1], x[2] - xa[2] };
    double outgoing[3] = { xb[0] - x[0], xb[1] - x[1], xb[2] - x[2] };
    vtkRemeshStretch::Apply(inverse, incoming); // no-op when empty
    vtkRemeshStretch::Apply(inverse, outgoing);
    vtkMath::Normalize(incoming);
    vtkMath::Normalize(outgoing);
    return vtkMath::Dot(incoming, outgoing) < cosine;
  };
  // The point TurnScale along the chain of feature edges from v over
  // `edge` (not past a vertex of fewer or more than two feature edges, of
  // another kind, or back at v; the farthest point reached there).
  auto alongChain = [&](vtkIdType v, vtkIdType edge) -> vtkIdType
  {
    const vtkRemeshEdgeKind kind = features.EdgeKinds[edge];
    vtkIdType vertex = v;
    double arc = 0.0;
    for (;;)
    {
      const vtkIdType next = otherEnd(edge, vertex);
      arc += std::sqrt(vtkMath::Distance2BetweenPoints(host.GetPoint(vertex), host.GetPoint(next)));
      vertex = next;
      if (arc >= this->TurnScale || vertex == v || vertexEdges.GetRowSize(vertex) != 2)
      {
        return vertex;
      }
      const vtkIdType* pair = vertexEdges.GetRow(vertex);
      edge = pair[0] == edge ? pair[1] : pair[0];
      if (features.EdgeKinds[edge] != kind)
      {
        return vertex;
      }
    }
  };
  // Whether the chain through v turns by more than the corner angle between
  // the points TurnScale back and ahead: a jagged scan boundary turns at
  // every vertex and hardly at all over a fraction of the mesh size.
  auto TurnsAtScale = [&](vtkIdType v, const vtkIdType* edges, double cosine)
  {
    const vtkIdType back = alongChain(v, edges[0]);
    const vtkIdType ahead = alongChain(v, edges[1]);
    if (back == ahead || back == v || ahead == v)
    {
      return true; // a loop shorter than twice the scale: keep what turns
    }
    return turns(back, v, ahead, cosine);
  };

  // 3. Corners.
  features.CornerReasons.assign(numberOfPoints, vtkRemeshCornerNone);
  const double cosineCornerAngle =
    std::cos(vtkMath::RadiansFromDegrees(std::min(180.0, std::max(0.0, this->CornerAngle))));
  std::vector<char> fanVisited;
  std::vector<vtkIdType> fanStack;
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    std::uint8_t reasons = vtkRemeshCornerNone;
    const vtkIdType count = vertexEdges.GetRowSize(v);
    const vtkIdType* edges = vertexEdges.GetRow(v);
    if (count == 1)
    {
      reasons |= vtkRemeshCornerLineEnd;
    }
    else if (count > 2)
    {
      reasons |= vtkRemeshCornerJunction;
    }
    else if (count == 2)
    {
      if (features.EdgeKinds[edges[0]] != features.EdgeKinds[edges[1]])
      {
        reasons |= vtkRemeshCornerKindChange;
      }
      if (turns(otherEnd(edges[0], v), v, otherEnd(edges[1], v), cosineCornerAngle) &&
          (!(this->TurnScale > 0.0) || TurnsAtScale(v, edges, cosineCornerAngle)))
      {
        reasons |= vtkRemeshCornerTurn;
      }
    }
    if (IsNonManifoldVertex(host, v, fanVisited, fanStack))
    {
      reasons |= vtkRemeshCornerNonManifold;
      ++features.NumberOfNonManifoldVertices;
    }
    features.CornerReasons[v] = reasons;
  }

  // 4. Lines.
  features.EdgeLine.assign(numberOfEdges, -1);
  auto trace = [&](vtkIdType start, vtkIdType firstEdge)
  {
    vtkRemeshLine line;
    line.Kind = features.EdgeKinds[firstEdge];
    line.Vertices.push_back(start);
    const vtkIdType id = static_cast<vtkIdType>(features.Lines.size());
    vtkIdType vertex = start, edge = firstEdge;
    while (true)
    {
      features.EdgeLine[edge] = id;
      line.Edges.push_back(edge);
      vertex = otherEnd(edge, vertex);
      line.Vertices.push_back(vertex);
      if (features.CornerReasons[vertex] != vtkRemeshCornerNone)
      {
        break;
      }
      // Not a corner: exactly two feature edges, take the one not yet used.
      const vtkIdType* edges = vertexEdges.GetRow(vertex);
      edge = features.EdgeLine[edges[0]] < 0 ? edges[0] : edges[1];
      if (features.EdgeLine[edge] >= 0)
      {
        break; // cannot happen on a consistent edge table; never loop forever
      }
    }
    line.Closed = line.Vertices.front() == line.Vertices.back();
    features.Lines.push_back(std::move(line));
  };
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    if (features.CornerReasons[v] == vtkRemeshCornerNone)
    {
      continue;
    }
    for (vtkIdType i = 0; i < vertexEdges.GetRowSize(v); ++i)
    {
      const vtkIdType edge = vertexEdges.GetRow(v)[i];
      if (features.EdgeLine[edge] < 0)
      {
        trace(v, edge);
      }
    }
  }
  for (vtkIdType v = 0; v < numberOfPoints; ++v)
  {
    for (vtkIdType i = 0; i < vertexEdges.GetRowSize(v); ++i)
    {
      const vtkIdType edge = vertexEdges.GetRow(v)[i];
      if (features.EdgeLine[edge] < 0)
      {
        features.CornerReasons[v] |= vtkRemeshCornerLoopSeed;
        trace(v, edge);
      }
    }
  }
  for (std::uint8_t reasons : features.CornerReasons)
  {
    features.NumberOfCorners += reasons != vtkRemeshCornerNone ? 1 : 0;
  }
  return features;
}
