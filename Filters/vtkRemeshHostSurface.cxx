// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * The host surface: connectivity of the input triangulation.
 *
 * Passes:
 *   1. vertex -> faces rows (count, prefix sum, fill);
 *   2. edges: every half-edge is filed under its smaller vertex; each small
 *      bucket is sorted by the larger vertex, equal neighbours are one edge.
 *      Edges come out ordered by (smaller, larger) vertex, faces on an edge
 *      by face id, so the table is the same for any thread count;
 *   3. orientation repair by a breadth-first walk over manifold edges;
 *   4. unit normals and areas (data parallel).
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
  vtkIdType Face;
  bool operator<(const HalfEdge& other) const
  {
    return this->Larger < other.Larger || (this->Larger == other.Larger && this->Face < other.Face);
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
      double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0] };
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
bool vtkRemeshHostSurface::RunsForward(vtkIdType face, vtkIdType edge) const
{
  const int k = this->LocalEdge(face, edge);
  return k >= 0 && this->Triangles[3 * face + k] == this->Edges[edge][0];
}

//------------------------------------------------------------------------------
int vtkRemeshHostSurface::LocalEdge(vtkIdType face, vtkIdType edge) const
{
  for (int k = 0; k < 3; ++k)
  {
    if (this->FaceEdges[3 * face + k] == edge)
    {
      return k;
    }
  }
  return -1;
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
vtkRemeshHostSurface vtkRemeshHostSurface::Build(
  const vtkRemeshPreparedSurface& prepared, const Options& options)
{
  vtkRemeshHostSurface host;
  host.Points = prepared.Points;
  host.Triangles = prepared.Triangles;
  host.Bounds = prepared.Bounds;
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

  // 2. Edges, filed under their smaller vertex.
  {
    std::vector<vtkIdType> offsets(numberOfPoints + 1, 0);
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = host.Triangles[3 * f + k], b = host.Triangles[3 * f + (k + 1) % 3];
        ++offsets[std::min(a, b) + 1];
      }
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<HalfEdge> halfEdges(offsets.back());
    {
      std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
      for (vtkIdType f = 0; f < numberOfFaces; ++f)
      {
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType a = host.Triangles[3 * f + k], b = host.Triangles[3 * f + (k + 1) % 3];
          halfEdges[fill[std::min(a, b)]++] = { std::max(a, b), f };
        }
      }
    }
    host.FaceEdges.assign(3 * static_cast<std::size_t>(numberOfFaces), -1);
    host.Edges.reserve(halfEdges.size() / 2 + 1);
    host.EdgeFaces.Offsets.reserve(halfEdges.size() / 2 + 2);
    host.EdgeFaces.Values.reserve(halfEdges.size());
    for (vtkIdType v = 0; v < numberOfPoints; ++v)
    {
      auto begin = halfEdges.begin() + offsets[v], end = halfEdges.begin() + offsets[v + 1];
      std::sort(begin, end);
      for (auto it = begin; it != end;)
      {
        auto last = it;
        const vtkIdType edge = static_cast<vtkIdType>(host.Edges.size());
        host.Edges.push_back({ { v, it->Larger } });
        for (; last != end && last->Larger == it->Larger; ++last)
        {
          // A face lists an edge once (its vertices are distinct).
          if (host.EdgeFaces.Values.size() ==
              static_cast<std::size_t>(host.EdgeFaces.Offsets.back()) ||
            host.EdgeFaces.Values.back() != last->Face)
          {
            host.EdgeFaces.Values.push_back(last->Face);
          }
          const vtkIdType* t = host.Triangles.data() + 3 * last->Face;
          for (int k = 0; k < 3; ++k)
          {
            const vtkIdType a = t[k], b = t[(k + 1) % 3];
            if (std::min(a, b) == v && std::max(a, b) == it->Larger)
            {
              host.FaceEdges[3 * last->Face + k] = edge;
            }
          }
        }
        host.EdgeFaces.Offsets.push_back(static_cast<vtkIdType>(host.EdgeFaces.Values.size()));
        it = last;
      }
    }
  }

  // 3. Orientation.
  const vtkIdType numberOfEdges = host.GetNumberOfEdges();
  host.FaceFlipped.assign(numberOfFaces, 0);
  for (vtkIdType e = 0; e < numberOfEdges; ++e)
  {
    if (host.EdgeFaces.GetRowSize(e) == 2)
    {
      const vtkIdType* faces = host.EdgeFaces.GetRow(e);
      if (host.RunsForward(faces[0], e) == host.RunsForward(faces[1], e))
      {
        ++host.InconsistentEdges;
      }
    }
  }
  {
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
      const vtkIdType id = host.NumberOfComponents++;
      component[seed] = id;
      queue.clear();
      queue.push_back(seed);
      for (std::size_t head = 0; head < queue.size(); ++head)
      {
        const vtkIdType f = queue[head];
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType e = host.FaceEdges[3 * f + k];
          const vtkIdType* faces = host.EdgeFaces.GetRow(e);
          const vtkIdType count = host.EdgeFaces.GetRowSize(e);
          for (vtkIdType i = 0; i < count; ++i)
          {
            const vtkIdType g = faces[i];
            if (component[g] < 0)
            {
              component[g] = id;
              queue.push_back(g);
              // Manifold edges carry orientation: g must run the other way.
              if (count == 2)
              {
                flip[g] = flip[f] ^ (host.RunsForward(f, e) == host.RunsForward(g, e));
              }
            }
          }
        }
      }
      if (!options.RepairOrientation)
      {
        continue;
      }
      // The orientation held by the larger area wins.
      double flippedArea = 0.0, keptArea = 0.0;
      for (vtkIdType f : queue)
      {
        const vtkIdType* t = host.Triangles.data() + 3 * f;
        const double* a = host.GetPoint(t[0]);
        const double* b = host.GetPoint(t[1]);
        const double* c = host.GetPoint(t[2]);
        const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
        const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
        const double n[3] = { u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
          u[0] * v[1] - u[1] * v[0] };
        const double area = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        (flip[f] ? flippedArea : keptArea) += area;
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
          host.FaceFlipped[f] = 1;
          ++host.ReorientedFaces;
        }
      }
    }
  }
  for (vtkIdType e = 0; e < numberOfEdges; ++e)
  {
    if (host.EdgeFaces.GetRowSize(e) == 2)
    {
      const vtkIdType* faces = host.EdgeFaces.GetRow(e);
      if (host.RunsForward(faces[0], e) == host.RunsForward(faces[1], e))
      {
        ++host.NonOrientableEdges;
      }
    }
  }

  // 4. Normals and areas.
  host.FaceNormals.resize(3 * static_cast<std::size_t>(numberOfFaces));
  host.FaceAreas.resize(numberOfFaces);
  ComputeNormals worker{ host };
  vtkSMPTools::For(0, numberOfFaces, worker);
  return host;
}
