// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * The host surface: connectivity of the input triangulation.
 *
 * Passes:
 *   1. vertex -> faces rows (count, prefix sum, fill);
 *   2. edges: the half-edges of the faces around each vertex that lead to a
 *      larger vertex are sorted by that vertex; equal neighbours are one edge.
 *      Edges come out ordered by (smaller, larger) vertex, faces on an edge
 *      by face id, so the table is the same for any thread count;
 *   3. unit normals and areas (data parallel);
 *   4. orientation repair by a breadth-first walk over manifold edges.
 */
#include "vtkRemeshHostSurface.h"

#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>

namespace
{
//------------------------------------------------------------------------------
struct HalfEdge
{
  vtkIdType Larger;
  vtkIdType Code; // 2 * (3 * face + k) + forward: runs from corner k to k + 1 of
                  // face, forward if from the smaller to the larger vertex
  vtkIdType Slot() const { return this->Code >> 1; }
  bool Forward() const { return (this->Code & 1) != 0; }
  bool operator<(const HalfEdge& other) const
  {
    return this->Larger < other.Larger || (this->Larger == other.Larger && this->Code < other.Code);
  }
};

//------------------------------------------------------------------------------
struct ComputeNormals
{
  vtkRemeshHostSurface& Host;
  void operator()(vtkIdType begin, vtkIdType end) const
  {
    for (vtkIdType f = begin; f < end; ++f)
    {
      const vtkIdType* t = this->Host.Triangles.data() + 3 * f;
      const double* a = this->Host.GetPoint(t[0]);
      const double* b = this->Host.GetPoint(t[1]);
      const double* c = this->Host.GetPoint(t[2]);
      const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
      double n[3] = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
      };
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      this->Host.FaceAreas[f] = 0.5 * length;
      const double scale = length > 0.0 ? 1.0 / length : 0.0;
      for (int k = 0; k < 3; ++k)
      {
        this->Host.FaceNormals[3 * f + k] = n[k] * scale;
      }
    }
  }
};
} // namespace

//------------------------------------------------------------------------------
void vtkRemeshHostSurface::VertexSides(vtkIdType vertex,
  const std::vector<vtkIdType>& edgeLine,
  std::vector<vtkIdType>& sides) const
{
  // Union-find over the fan; the row is sorted, so a face is found in it by
  // binary search.
  const vtkIdType* faces = this->VertexFaces.GetRow(vertex);
  const vtkIdType count = this->VertexFaces.GetRowSize(vertex);
  sides.resize(static_cast<std::size_t>(count));
  for (vtkIdType i = 0; i < count; ++i)
  {
    sides[i] = i;
  }
  const auto root = [&sides](vtkIdType i)
  {
    while (sides[i] != i)
    {
      i = sides[i] = sides[sides[i]];
    }
    return i;
  };
  for (vtkIdType i = 0; i < count; ++i)
  {
    const vtkIdType f = faces[i];
    const int k = this->Corner(f, vertex);
    for (const vtkIdType e : { this->FaceEdges[3 * f + k], this->FaceEdges[3 * f + (k + 2) % 3] })
    {
      if ((!edgeLine.empty() && edgeLine[e] >= 0) || this->EdgeFaces.GetRowSize(e) != 2)
      {
        continue;
      }
      const vtkIdType* two = this->EdgeFaces.GetRow(e);
      const vtkIdType g = two[0] == f ? two[1] : two[0];
      const vtkIdType j = static_cast<vtkIdType>(std::lower_bound(faces, faces + count, g) - faces);
      if (j < count && faces[j] == g)
      {
        sides[root(i)] = root(j);
      }
    }
  }
  for (vtkIdType i = 0; i < count; ++i)
  {
    sides[i] = root(i);
  }
}

//------------------------------------------------------------------------------
double vtkRemeshHostSurface::PathLength(const std::vector<vtkIdType>& vertices) const
{
  double length = 0.0;
  for (std::size_t i = 0; i + 1 < vertices.size(); ++i)
  {
    const double* a = this->GetPoint(vertices[i]);
    const double* b = this->GetPoint(vertices[i + 1]);
    length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                        (a[2] - b[2]) * (a[2] - b[2]));
  }
  return length;
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshHostSurface::FindEdge(vtkIdType a, vtkIdType b) const
{
  if (a < 0 || b < 0 || a >= this->GetNumberOfPoints() || b >= this->GetNumberOfPoints())
  {
    return -1;
  }
  const vtkIdType* faces = this->VertexFaces.GetRow(a);
  for (vtkIdType i = 0; i < this->VertexFaces.GetRowSize(a); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType edge = this->FaceEdges[3 * faces[i] + k];
      const auto& ends = this->Edges[edge];
      if ((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a))
      {
        return edge;
      }
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
vtkRemeshHostSurface vtkRemeshHostSurface::Build(const vtkRemeshPreparedSurface& prepared,
  const Options& options)
{
  return Build(std::vector<double>(prepared.Points),
    std::vector<vtkIdType>(prepared.Triangles),
    prepared.Bounds,
    options);
}

//------------------------------------------------------------------------------
vtkRemeshHostSurface vtkRemeshHostSurface::Build(std::vector<double>&& points,
  std::vector<vtkIdType>&& triangles,
  const std::array<double, 6>& bounds,
  const Options& options)
{
  vtkRemeshHostSurface host;
  host.Points = std::move(points);
  host.Triangles = std::move(triangles);
  host.Bounds = bounds;
  const vtkIdType numberOfPoints = host.GetNumberOfPoints();
  const vtkIdType numberOfFaces = host.GetNumberOfFaces();

  // 1. Vertex -> faces.
  {
    auto& rows = host.VertexFaces;
    rows.Offsets.assign(numberOfPoints + 1, 0);
    for (vtkIdType id : host.Triangles)
    {
      ++rows.Offsets[id + 1];
    }
    std::partial_sum(rows.Offsets.begin(), rows.Offsets.end(), rows.Offsets.begin());
    rows.Values.resize(rows.Offsets.back());
    std::vector<vtkIdType> fill(rows.Offsets.begin(), rows.Offsets.end() - 1);
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        rows.Values[fill[host.Triangles[3 * f + k]]++] = f;
      }
    }
  }

  // 2. Edges, gathered at their smaller vertex from the faces around it.
  {
    std::vector<HalfEdge> halfEdges; // those of the current vertex
    host.FaceEdges.assign(3 * static_cast<std::size_t>(numberOfFaces), -1);
    host.Twins.assign(3 * static_cast<std::size_t>(numberOfFaces), -1);
    const std::size_t expected = 3 * static_cast<std::size_t>(numberOfFaces) / 2 + 1;
    host.EdgeConsistent.reserve(expected);
    host.Edges.reserve(expected);
    host.EdgeFaces.Offsets.reserve(expected + 1);
    host.EdgeFaces.Values.reserve(3 * static_cast<std::size_t>(numberOfFaces));
    for (vtkIdType v = 0; v < numberOfPoints; ++v)
    {
      // The half-edges of the faces at v whose other end is larger than v.
      halfEdges.clear();
      const vtkIdType* faces = host.VertexFaces.GetRow(v);
      for (vtkIdType i = 0; i < host.VertexFaces.GetRowSize(v); ++i)
      {
        const vtkIdType f = faces[i];
        const vtkIdType* t = host.Triangles.data() + 3 * f;
        const int c = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        const vtkIdType next = t[(c + 1) % 3], previous = t[(c + 2) % 3];
        if (next > v)
        {
          halfEdges.push_back({ next, 2 * (3 * f + c) + 1 });
        }
        if (previous > v)
        {
          halfEdges.push_back({ previous, 2 * (3 * f + (c + 2) % 3) });
        }
      }
      const auto begin = halfEdges.begin(), end = halfEdges.end();
      std::sort(begin, end);
      for (auto it = begin; it != end;)
      {
        auto last = it;
        const vtkIdType edge = static_cast<vtkIdType>(host.Edges.size());
        host.Edges.push_back({ { v, it->Larger } });
        for (; last != end && last->Larger == it->Larger; ++last)
        {
          // A face lists an edge once (its vertices are distinct).
          host.EdgeFaces.Values.push_back(last->Slot() / 3);
          host.FaceEdges[last->Slot()] = edge;
        }
        const auto count = last - it;
        if (count == 2)
        {
          host.Twins[it->Slot()] = (it + 1)->Slot();
          host.Twins[(it + 1)->Slot()] = it->Slot();
          const bool consistent = it->Forward() != (it + 1)->Forward();
          host.EdgeConsistent.push_back(consistent ? 1 : 0);
          host.InconsistentEdges += consistent ? 0 : 1;
        }
        else
        {
          host.EdgeConsistent.push_back(0);
          for (auto h = it; count > 2 && h != last; ++h)
          {
            host.Twins[h->Slot()] = -2;
          }
        }
        host.EdgeFaces.Offsets.push_back(static_cast<vtkIdType>(host.EdgeFaces.Values.size()));
        it = last;
      }
    }
  }

  // 3. Normals and areas (data parallel; flipped below with their faces).
  host.FaceNormals.resize(3 * static_cast<std::size_t>(numberOfFaces));
  host.FaceAreas.resize(numberOfFaces);
  ComputeNormals worker{ host };
  vtkSMPTools::For(0, numberOfFaces, worker);

  // 4. Orientation, only where some manifold edge is wound the same way twice.
  const vtkIdType numberOfEdges = host.GetNumberOfEdges();
  host.FaceFlipped.assign(numberOfFaces, 0);
  host.OrientationRepaired = options.RepairOrientation;
  if (options.RepairOrientation && host.InconsistentEdges > 0)
  {
    vtkIdType components = 0;
    std::vector<vtkIdType> component(numberOfFaces, -1);
    std::vector<char> flip(numberOfFaces, 0);
    std::vector<vtkIdType> queue;
    queue.reserve(numberOfFaces);
    for (vtkIdType seed = 0; seed < numberOfFaces; ++seed)
    {
      if (component[seed] >= 0)
      {
        continue;
      }
      const vtkIdType id = components++;
      component[seed] = id;
      queue.clear();
      queue.push_back(seed);
      for (std::size_t head = 0; head < queue.size(); ++head)
      {
        const vtkIdType f = queue[head];
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType twin = host.Twins[3 * f + k];
          if (twin >= 0)
          {
            // A manifold edge carries orientation: g must run the other way.
            const vtkIdType g = twin / 3;
            if (component[g] < 0)
            {
              component[g] = id;
              queue.push_back(g);
              flip[g] = flip[f] ^ (host.EdgeConsistent[host.FaceEdges[3 * f + k]] ? 0 : 1);
            }
            continue;
          }
          const vtkIdType e = host.FaceEdges[3 * f + k];
          const vtkIdType* faces = host.EdgeFaces.GetRow(e);
          for (vtkIdType i = 0; i < host.EdgeFaces.GetRowSize(e); ++i)
          {
            if (component[faces[i]] < 0)
            {
              component[faces[i]] = id;
              queue.push_back(faces[i]);
            }
          }
        }
      }
      // The orientation held by the larger area wins.
      double flippedArea = 0.0, keptArea = 0.0;
      for (vtkIdType f : queue)
      {
        (flip[f] ? flippedArea : keptArea) += host.FaceAreas[f];
      }
      const bool invert = flippedArea > keptArea;
      for (vtkIdType f : queue)
      {
        if (flip[f] != static_cast<char>(invert))
        {
          vtkIdType* t = host.Triangles.data() + 3 * f;
          std::swap(t[1], t[2]);
          vtkIdType* fe = host.FaceEdges.data() + 3 * f;
          std::swap(fe[0], fe[2]);
          for (int k = 0; k < 3; ++k)
          {
            host.FaceNormals[3 * f + k] = -host.FaceNormals[3 * f + k];
          }
          host.FaceFlipped[f] = 1;
          ++host.ReorientedFaces;
        }
      }
    }
  }
  // Flipping swapped corners 1 and 2 (so edges 0 and 2) of each flipped face:
  // rebuild the twins of those faces and the consistency of their edges.
  if (host.ReorientedFaces > 0)
  {
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      if (host.FaceFlipped[f])
      {
        std::swap(host.Twins[3 * f], host.Twins[3 * f + 2]);
      }
    }
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      for (int k = 0; k < 3 && host.FaceFlipped[f]; ++k)
      {
        const vtkIdType twin = host.Twins[3 * f + k];
        if (twin >= 0)
        {
          const vtkIdType g = twin / 3;
          host.Twins[3 * g + host.LocalEdge(g, host.FaceEdges[3 * f + k])] = 3 * f + k;
        }
      }
    }
    for (vtkIdType e = 0; e < numberOfEdges; ++e)
    {
      if (host.EdgeFaces.GetRowSize(e) == 2)
      {
        const vtkIdType* faces = host.EdgeFaces.GetRow(e);
        host.EdgeConsistent[e] = host.RunsForward(faces[0], e) != host.RunsForward(faces[1], e);
      }
    }
  }
  for (vtkIdType e = 0; e < numberOfEdges; ++e)
  {
    host.NonOrientableEdges += (host.EdgeFaces.GetRowSize(e) == 2 && !host.EdgeConsistent[e]);
  }
  return host;
}
