// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshLocalRemesher.h"

#include "vtkMath.h"
#include "vtkRemeshAdvancingFront.h"
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshLineDiscretization.h"
#include "vtkRemeshSizingField.h"
#include "vtkRemeshVector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace
{
using Vec = vtkRemeshVector;

constexpr auto EdgeKey = &vtkRemeshEdgeSet::UndirectedKey;

//------------------------------------------------------------------------------
// Smallest angle (radians) of a triangle.
double SmallestAngle(const Vec& a, const Vec& b, const Vec& c)
{
  const Vec corners[3] = { a, b, c };
  double smallest = 4.0;
  for (int k = 0; k < 3; ++k)
  {
    const Vec u = corners[(k + 1) % 3] - corners[k];
    const Vec v = corners[(k + 2) % 3] - corners[k];
    smallest = std::min(smallest, std::atan2(u.Cross(v).Norm(), u.Dot(v)));
  }
  return smallest;
}

struct Vertex
{
  Vec X{ 0, 0, 0 };
  Vec Normal{ 0, 0, 0 }; ///< the patch's smooth normal here
  vtkIdType Face = -1;
  double Bary[3] = { 0, 0, 0 };
  vtkIdType Global = -1; ///< a line point or corner: its point id
  bool OnLine = false;   ///< on a line of the patch: moves only along it, into a line point
  bool Pinch = false;    ///< a non-manifold vertex of the host (other parts touch here)
  bool Alive = true;
  std::vector<int> Triangles;
};

//------------------------------------------------------------------------------
// A triangle mesh of one patch with the local operations of the remesher.
class LocalMesh
{
public:
  LocalMesh(vtkRemeshHostLocator& locator, double h)
    : Locator(locator)
    , Tiny(1e-10 * h * h)
  {
  }

  vtkRemeshHostLocator& Locator;
  const double Tiny; ///< twice the area below which a triangle is degenerate
  std::vector<Vertex> V;
  std::vector<std::array<int, 3>> T;
  std::vector<char> Alive;
  std::unordered_set<std::uint64_t> Constrained; ///< line segments, undirected
  std::vector<int> Scratch;
  bool CheckSides = false; ///< also check the host face under each new triangle

  int AddVertex(const vtkRemeshHostPoint& at)
  {
    this->V.emplace_back();
    this->Place(static_cast<int>(this->V.size()) - 1, at);
    return static_cast<int>(this->V.size()) - 1;
  }
  void Place(int v, const vtkRemeshHostPoint& at)
  {
    Vertex& vertex = this->V[v];
    vertex.X = Vec(at.X);
    vertex.Face = at.Face;
    std::copy(at.Bary, at.Bary + 3, vertex.Bary);
    this->Locator.Normal(at.Face, at.Bary, &vertex.Normal.x);
  }
  int AddTriangle(int a, int b, int c)
  {
    const int t = static_cast<int>(this->T.size());
    this->T.push_back({ { a, b, c } });
    this->Alive.push_back(1);
    for (int v : { a, b, c })
    {
      this->V[v].Triangles.push_back(t);
    }
    return t;
  }
  void RemoveTriangle(int t)
  {
    this->Alive[t] = 0;
    for (int v : this->T[t])
    {
      auto& list = this->V[v].Triangles;
      list.erase(std::remove(list.begin(), list.end(), t), list.end());
    }
  }
  static bool Has(const std::array<int, 3>& tri, int v)
  {
    return tri[0] == v || tri[1] == v || tri[2] == v;
  }
  void EdgeTriangles(int a, int b, std::vector<int>& out) const
  {
    out.clear();
    for (int t : this->V[a].Triangles)
    {
      if (Has(this->T[t], b))
      {
        out.push_back(t);
      }
    }
  }
  void Neighbours(int v, std::vector<int>& out) const
  {
    out.clear();
    for (int t : this->V[v].Triangles)
    {
      for (int u : this->T[t])
      {
        if (u != v && std::find(out.begin(), out.end(), u) == out.end())
        {
          out.push_back(u);
        }
      }
    }
  }
  bool IsConstrained(int a, int b) const { return this->Constrained.count(EdgeKey(a, b)) > 0; }

  /// Cosine between the normal of a triangle at these positions and the
  /// smooth normal of the patch at its corners.
  double FacingAt(const int corners[3], const Vec& xa, const Vec& xb, const Vec& xc) const
  {
    const Vec n = (xb - xa).Cross(xc - xa);
    const Vec r =
      this->V[corners[0]].Normal + this->V[corners[1]].Normal + this->V[corners[2]].Normal;
    const double norms = n.Norm() * r.Norm();
    return norms > 0.0 ? n.Dot(r) / norms : -1.0;
  }
  double Facing(int t)
  {
    const auto& tri = this->T[t];
    return this->FacingAt(tri.data(), this->V[tri[0]].X, this->V[tri[1]].X, this->V[tri[2]].X);
  }
  /// A triangle at these positions is acceptable: not degenerate, facing
  /// the host by more than `minimumCosine`, and (when `before` is given)
  /// turned by less than 90 degrees from it.
  bool Acceptable(int a, int b, int c, const Vec& xa, const Vec& xb, const Vec& xc,
    double minimumCosine, const Vec* before = nullptr)
  {
    const int corners[3] = { a, b, c };
    const Vec n = (xb - xa).Cross(xc - xa);
    if (!(n.Norm() > this->Tiny) || (before && !(n.Dot(*before) > 0.0)))
    {
      return false;
    }
    if (!(this->FacingAt(corners, xa, xb, xc) > minimumCosine))
    {
      return false;
    }
    // The host face under the centroid must not face the other way: the
    // smooth normal alone cannot tell the two sides of a thin part apart
    // (not while the boundary is made to conform: that must succeed).
    if (!this->CheckSides)
    {
      return true;
    }
    const Vec centroid = (xa + xb + xc) * (1.0 / 3.0);
    const vtkRemeshHostPoint under = this->Locator.Project(&centroid.x, this->V[a].Face);
    return under.Face >= 0 && n.Dot(Vec(this->Locator.FaceNormal(under.Face))) > 0.0;
  }
  /// The facing a change must keep: `wanted`, or the worst of the triangles
  /// it replaces when that is lower already (a change may not make it worse).
  double Floor(const std::vector<int>& replaced, double wanted)
  {
    double floor = wanted;
    for (int t : replaced)
    {
      floor = std::min(floor, this->Facing(t) - 1e-9);
    }
    return floor;
  }
  Vec NormalOf(int t) const
  {
    const auto& tri = this->T[t];
    return (this->V[tri[1]].X - this->V[tri[0]].X).Cross(this->V[tri[2]].X - this->V[tri[0]].X);
  }

  /// Splits edge a-b at `at` (a point of the patch); returns the new vertex,
  /// or -1 when a triangle of the split would not be acceptable.
  int Split(int a, int b, const vtkRemeshHostPoint& at, double minimumCosine)
  {
    std::vector<int> around;
    this->EdgeTriangles(a, b, around);
    if (around.empty())
    {
      return -1;
    }
    minimumCosine = this->Floor(around, minimumCosine);
    const int p = this->AddVertex(at);
    for (int t : around)
    {
      const auto& tri = this->T[t];
      int k = 0;
      while (!((tri[k] == a || tri[k] == b) && (tri[(k + 1) % 3] == a || tri[(k + 1) % 3] == b)))
      {
        ++k;
      }
      const int s0 = tri[k], s1 = tri[(k + 1) % 3], c = tri[(k + 2) % 3];
      const Vec before = this->NormalOf(t);
      if (!this->Acceptable(s0, p, c, this->V[s0].X, this->V[p].X, this->V[c].X, minimumCosine,
            &before) ||
        !this->Acceptable(p, s1, c, this->V[p].X, this->V[s1].X, this->V[c].X, minimumCosine,
          &before))
      {
        this->V.pop_back();
        return -1;
      }
    }
    for (int t : around)
    {
      const auto tri = this->T[t];
      int k = 0;
      while (!((tri[k] == a || tri[k] == b) && (tri[(k + 1) % 3] == a || tri[(k + 1) % 3] == b)))
      {
        ++k;
      }
      this->RemoveTriangle(t);
      this->AddTriangle(tri[k], p, tri[(k + 2) % 3]);
      this->AddTriangle(p, tri[(k + 1) % 3], tri[(k + 2) % 3]);
    }
    if (this->Constrained.erase(EdgeKey(a, b)))
    {
      this->Constrained.insert(EdgeKey(a, p));
      this->Constrained.insert(EdgeKey(p, b));
    }
    return p;
  }

  /// The link condition of a collapse along v-w, given the triangles on
  /// v-w and the neighbours of v and of w: the first neighbour of both that
  /// is on none of those triangles (a collapse would join it to w twice),
  /// or -1; `common` counts the neighbours of both up to there.
  int OutsideLink(const std::vector<int>& around,
    const std::vector<int>& nv,
    const std::vector<int>& nw,
    int& common) const
  {
    common = 0;
    for (int u : nv)
    {
      if (std::find(nw.begin(), nw.end(), u) == nw.end())
      {
        continue;
      }
      ++common;
      bool opposite = false;
      for (int t : around)
      {
        opposite = opposite || Has(this->T[t], u);
      }
      if (!opposite)
      {
        return u;
      }
    }
    return -1;
  }
  int OutsideLink(int v, int w)
  {
    std::vector<int> around, nv, nw;
    this->EdgeTriangles(v, w, around);
    this->Neighbours(v, nv);
    this->Neighbours(w, nw);
    int common;
    return this->OutsideLink(around, nv, nw, common);
  }

  /// The far edge of a triangle of v (not on edge v-w) that turns over or
  /// degenerates when v is put at w's place, or {-1, -1}.
  std::array<int, 2> FlippedBy(int v, int w) const
  {
    for (int t : this->V[v].Triangles)
    {
      const auto& tri = this->T[t];
      if (Has(tri, w))
      {
        continue;
      }
      int k = 0;
      Vec x[3];
      for (int j = 0; j < 3; ++j)
      {
        k = tri[j] == v ? j : k;
        x[j] = tri[j] == v ? this->V[w].X : this->V[tri[j]].X;
      }
      const Vec after = (x[1] - x[0]).Cross(x[2] - x[0]);
      if (!(after.Norm() > this->Tiny) || !(after.Dot(this->NormalOf(t)) > 0.0))
      {
        return { { tri[(k + 1) % 3], tri[(k + 2) % 3] } };
      }
    }
    return { { -1, -1 } };
  }

  /// Vertex v merged into w (which keeps its place): the triangles on edge
  /// v-w go, the others of v take w. Refused unless the link condition holds
  /// (the neighbours common to v and w are exactly the far corners of the
  /// triangles on v-w), no triangle becomes unacceptable, and no new edge is
  /// longer than `longest`.
  bool Collapse(int v, int w, double minimumCosine, double longest)
  {
    std::vector<int> around, nv, nw;
    this->EdgeTriangles(v, w, around);
    if (around.empty())
    {
      return false;
    }
    this->Neighbours(v, nv);
    this->Neighbours(w, nw);
    int common;
    if (this->OutsideLink(around, nv, nw, common) >= 0 || common != static_cast<int>(around.size()))
    {
      return false;
    }
    minimumCosine = this->Floor(this->V[v].Triangles, minimumCosine);
    for (int t : this->V[v].Triangles)
    {
      const auto& tri = this->T[t];
      if (Has(tri, w))
      {
        continue;
      }
      Vec x[3];
      int ids[3];
      for (int k = 0; k < 3; ++k)
      {
        ids[k] = tri[k] == v ? w : tri[k];
        x[k] = this->V[ids[k]].X;
      }
      const Vec before = this->NormalOf(t);
      if (!this->Acceptable(ids[0], ids[1], ids[2], x[0], x[1], x[2], minimumCosine, &before))
      {
        return false;
      }
      for (int k = 0; k < 3; ++k)
      {
        if (ids[k] != w && (x[k] - this->V[w].X).Norm() > longest)
        {
          return false;
        }
        // Two pinch corners are joined only where the host joins them: the
        // parts that touch there may have such an edge of their own.
        if (ids[k] != w && this->V[ids[k]].Pinch && this->V[w].Pinch &&
          !this->IsConstrained(ids[k], v))
        {
          return false;
        }
      }
    }
    // Constraints at v move to w.
    for (int u : nv)
    {
      if (u != w && this->IsConstrained(v, u))
      {
        this->Constrained.erase(EdgeKey(v, u));
        this->Constrained.insert(EdgeKey(w, u));
      }
    }
    this->Constrained.erase(EdgeKey(v, w));
    const std::vector<int> triangles = this->V[v].Triangles;
    for (int t : triangles)
    {
      if (Has(this->T[t], w))
      {
        this->RemoveTriangle(t);
      }
    }
    for (int t : this->V[v].Triangles)
    {
      for (int& u : this->T[t])
      {
        u = u == v ? w : u;
      }
      this->V[w].Triangles.push_back(t);
    }
    this->V[v].Triangles.clear();
    this->V[v].Alive = false;
    return true;
  }

  /// Swaps edge a-b of triangles (a, b, x) and (b, a, y) for x-y when that
  /// makes the smallest angle of the pair larger (or, `anyGain`, whenever
  /// the new triangles are acceptable).
  bool Swap(int a, int b, double minimumCosine, bool anyGain = false)
  {
    std::vector<int> around;
    this->EdgeTriangles(a, b, around);
    if (around.size() != 2 || this->IsConstrained(a, b))
    {
      return false;
    }
    int t1 = around[0], t2 = around[1];
    auto third = [&](int t)
    {
      for (int k = 0; k < 3; ++k)
      {
        if (this->T[t][k] == a && this->T[t][(k + 1) % 3] == b)
        {
          return this->T[t][(k + 2) % 3];
        }
      }
      return -1;
    };
    if (third(t1) < 0)
    {
      std::swap(t1, t2);
    }
    const int x = third(t1);
    int y = -1;
    for (int k = 0; k < 3; ++k)
    {
      if (this->T[t2][k] == b && this->T[t2][(k + 1) % 3] == a)
      {
        y = this->T[t2][(k + 2) % 3];
      }
    }
    if (x < 0 || y < 0 || x == y)
    {
      return false;
    }
    this->EdgeTriangles(x, y, this->Scratch);
    if (!this->Scratch.empty() || (this->V[x].Pinch && this->V[y].Pinch))
    {
      return false; // x-y is an edge already, or would join two pinch corners
    }
    minimumCosine = this->Floor(around, minimumCosine);
    const Vec &xa = this->V[a].X, &xb = this->V[b].X, &xx = this->V[x].X, &xy = this->V[y].X;
    if (!this->Acceptable(a, y, x, xa, xy, xx, minimumCosine) ||
      !this->Acceptable(y, b, x, xy, xb, xx, minimumCosine))
    {
      return false;
    }
    const double before = std::min(SmallestAngle(xa, xb, xx), SmallestAngle(xb, xa, xy));
    const double after = std::min(SmallestAngle(xa, xy, xx), SmallestAngle(xy, xb, xx));
    if (!anyGain && !(after > before + 1e-3))
    {
      return false;
    }
    this->RemoveTriangle(t1);
    this->RemoveTriangle(t2);
    this->AddTriangle(a, y, x);
    this->AddTriangle(y, b, x);
    return true;
  }

  /// Moves an inner vertex towards the centre of its neighbours, in its
  /// tangent plane, then onto the patch.
  bool Smooth(int v, double minimumCosine)
  {
    Vertex& vertex = this->V[v];
    if (vertex.OnLine || vertex.Triangles.empty())
    {
      return false;
    }
    this->Neighbours(v, this->Scratch);
    Vec centre(0, 0, 0);
    for (int u : this->Scratch)
    {
      centre = centre + this->V[u].X;
    }
    centre = centre * (1.0 / static_cast<double>(this->Scratch.size()));
    Vec step = centre - vertex.X;
    step = step - vertex.Normal * step.Dot(vertex.Normal);
    const Vec target = vertex.X + step;
    const vtkRemeshHostPoint at = this->Locator.Project(&target.x, vertex.Face);
    if (at.Face < 0)
    {
      return false;
    }
    const Vec x(at.X);
    minimumCosine = this->Floor(vertex.Triangles, minimumCosine);
    for (int t : vertex.Triangles)
    {
      const auto& tri = this->T[t];
      Vec corners[3];
      for (int k = 0; k < 3; ++k)
      {
        corners[k] = tri[k] == v ? x : this->V[tri[k]].X;
      }
      const Vec before = this->NormalOf(t);
      if (!this->Acceptable(
            tri[0], tri[1], tri[2], corners[0], corners[1], corners[2], minimumCosine, &before))
      {
        return false;
      }
    }
    this->Place(v, at);
    return true;
  }

  /// Each edge once (alive triangles only).
  std::vector<std::array<int, 2>> Edges() const
  {
    std::unordered_set<std::uint64_t> seen;
    std::vector<std::array<int, 2>> edges;
    for (std::size_t t = 0; t < this->T.size(); ++t)
    {
      if (!this->Alive[t])
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        const int a = this->T[t][k], b = this->T[t][(k + 1) % 3];
        if (seen.insert(EdgeKey(a, b)).second)
        {
          edges.push_back({ { a, b } });
        }
      }
    }
    return edges;
  }
};
} // namespace

//------------------------------------------------------------------------------
vtkRemeshStatus vtkRemeshLocalRemesher::Execute(vtkRemeshHostLocator& locator,
  const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const vtkRemeshLinePoints& linePoints,
  const vtkRemeshSizingField& size,
  const std::vector<std::array<vtkIdType, 2>>& front,
  vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  Counts& counts) const
{
  const double h = size.LargestSize();
  LocalMesh mesh(locator, h);

  // The host faces of the patch.
  std::unordered_map<vtkIdType, int> local;
  const vtkIdType* faces = patches.PatchFaces.GetRow(this->Patch);
  const vtkIdType numberOfFaces = patches.PatchFaces.GetRowSize(this->Patch);
  for (vtkIdType i = 0; i < numberOfFaces; ++i)
  {
    const vtkIdType face = faces[i];
    int ids[3];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType vertex = host.Triangles[3 * face + k];
      auto it = local.find(vertex);
      if (it == local.end())
      {
        vtkRemeshHostPoint at;
        at.Face = face;
        at.Bary[k] = 1.0;
        std::copy(host.GetPoint(vertex), host.GetPoint(vertex) + 3, at.X);
        it = local.emplace(vertex, mesh.AddVertex(at)).first;
        // (A corner merged into another by a short line's collapse goes into
        // that one along the line, as other host vertices on lines do.)
        const vtkIdType corner = linePoints.CornerPoint[vertex];
        if (corner >= 0 && points.Owner[corner] == vertex)
        {
          // A corner (also one on no line of this patch) stays where it is.
          mesh.V[it->second].Global = linePoints.CornerPoint[vertex];
          mesh.V[it->second].OnLine = true;
        }
      }
      ids[k] = it->second;
    }
    mesh.AddTriangle(ids[0], ids[1], ids[2]);
  }

  for (const vtkIdType vertex : linePoints.PinchCorners)
  {
    const auto it = local.find(vertex);
    if (it != local.end())
    {
      mesh.V[it->second].Pinch = true;
    }
  }

  // 1. The boundary: line points inserted on the host edges of the lines.
  std::vector<char> done(features.Lines.size(), 0);
  for (const auto& loop : patches.Loops[this->Patch])
  {
    for (const auto& use : loop)
    {
      if (done[use.Line])
      {
        continue;
      }
      done[use.Line] = 1;
      const auto& line = features.Lines[use.Line];
      const auto& ids = linePoints.Points[use.Line];
      const std::size_t n = line.Vertices.size();
      auto at = [&](std::size_t i) { return local.at(line.Vertices[i]); };
      for (std::size_t i = 0; i < n; ++i)
      {
        mesh.V[at(i)].OnLine = true;
        if (i + 1 < n)
        {
          mesh.Constrained.insert(EdgeKey(at(i), at(i + 1)));
        }
      }
      for (const std::size_t end : { std::size_t{ 0 }, n - 1 })
      {
        const vtkIdType id = end == 0 ? ids.front() : ids.back();
        if (points.Owner[id] == line.Vertices[end])
        {
          mesh.V[at(end)].Global = id;
        }
      }
      std::size_t segment = 0;
      int from = at(0);
      for (std::size_t k = 1; k + 1 < ids.size(); ++k)
      {
        const Vec x(points.GetPoint(ids[k]));
        double along;
        const std::size_t best =
          vtkRemeshLineDiscretization::FindSegment(host, line, &x.x, segment, 1e-9 * h, along);
        if (best != segment)
        {
          segment = best;
          from = at(segment);
        }
        const int to = at(segment + 1);
        int p = -1;
        if ((x - mesh.V[from].X).Norm() < 1e-9 * h)
        {
          p = from;
        }
        else if ((x - mesh.V[to].X).Norm() < 1e-9 * h)
        {
          p = to;
          ++segment;
        }
        else
        {
          const vtkRemeshHostPoint onPatch = locator.Project(&x.x, mesh.V[from].Face);
          vtkRemeshHostPoint exact = onPatch;
          std::copy(&x.x, &x.x + 3, exact.X);
          p = mesh.Split(from, to, exact, -1.0);
          if (p < 0)
          {
            return { false, "a line point could not be inserted into its host edge" };
          }
          ++counts.Splits;
        }
        if (mesh.V[p].Global >= 0 && mesh.V[p].Global != ids[k])
        {
          return { false, "two line points fall on one host vertex" };
        }
        mesh.V[p].Global = ids[k];
        mesh.V[p].OnLine = true;
        from = p;
      }
    }
  }

  // Host vertices on the lines that are not line points go into a neighbour
  // along their line; swaps in between free those that a fold blocks.
  std::vector<int> neighbours;
  auto swapRound = [&](double minimumCosine)
  {
    for (const auto& edge : mesh.Edges())
    {
      if (mesh.V[edge[0]].Alive && mesh.V[edge[1]].Alive && mesh.Swap(edge[0], edge[1], minimumCosine))
      {
        ++counts.Swaps;
      }
    }
  };
  for (int pass = 0; pass < 12; ++pass)
  {
    // First no triangle may come to face the smooth normal worse than the
    // worst it replaces (turns that add up to a fold are refused); in the
    // later passes only folds count: the boundary must conform whatever the
    // shape; in the last ones what blocks a collapse is swapped away first.
    const double facing = pass < 4 ? 0.0 : -1.0;
    const bool unblock = pass >= 8;
    int left = 0;
    for (std::size_t v = 0; v < mesh.V.size(); ++v)
    {
      const Vertex& vertex = mesh.V[v];
      if (!vertex.Alive || !vertex.OnLine || vertex.Global >= 0)
      {
        continue;
      }
      mesh.Neighbours(static_cast<int>(v), neighbours);
      std::vector<std::pair<double, int>> along;
      for (int u : neighbours)
      {
        if (mesh.IsConstrained(static_cast<int>(v), u))
        {
          along.emplace_back((mesh.V[u].X - vertex.X).Norm(), u);
        }
      }
      std::sort(along.begin(), along.end());
      // Unblocking: what blocks a collapse is swapped away first: a
      // neighbour common to v and its line neighbour w but on no triangle
      // of v-w (the link condition: an inner edge joins the two line points
      // on either side of v) by swapping one of its edges, a triangle of v
      // that would turn over by swapping its far edge.
      auto into = [&]()
      {
        for (const auto& candidate : along)
        {
          const int w = candidate.second;
          for (int attempt = 0; attempt < 6; ++attempt)
          {
            if (mesh.Collapse(static_cast<int>(v), w, facing, VTK_DOUBLE_MAX))
            {
              ++counts.Collapses;
              return true;
            }
            if (!unblock)
            {
              break;
            }
            const int u = mesh.OutsideLink(static_cast<int>(v), w);
            if (u >= 0)
            {
              if (!(mesh.Swap(static_cast<int>(v), u, facing, true) || mesh.Swap(u, w, facing, true)))
              {
                break;
              }
            }
            else
            {
              // A triangle of v that would flip with v at w: its far edge
              // is swapped (v's star grows round what blocks w).
              const std::array<int, 2> far = mesh.FlippedBy(static_cast<int>(v), w);
              if (far[0] < 0 || !mesh.Swap(far[0], far[1], facing, true))
              {
                break;
              }
            }
            ++counts.Swaps;
          }
        }
        return false;
      };
      bool collapsed = into();
      if (!collapsed)
      {
        // Inner neighbours that crowd it go first (into it), then it goes.
        for (int u : neighbours)
        {
          if (mesh.V[u].Alive && !mesh.V[u].OnLine &&
            mesh.Collapse(u, static_cast<int>(v), facing, VTK_DOUBLE_MAX))
          {
            ++counts.Collapses;
          }
        }
        collapsed = into();
      }
      left += collapsed ? 0 : 1;
    }
    if (left == 0)
    {
      break;
    }
    swapRound(facing);
    for (std::size_t v = 0; v < mesh.V.size(); ++v)
    {
      if (mesh.V[v].Alive && mesh.Smooth(static_cast<int>(v), facing))
      {
        ++counts.Moves;
      }
    }
  }
  for (const Vertex& vertex : mesh.V)
  {
    if (vertex.Alive && vertex.OnLine && vertex.Global < 0)
    {
      return { false, "a host vertex on one of its lines could not be merged into a line point" };
    }
  }

  // 2. Isotropic remeshing of the inside.
  mesh.CheckSides = true;
  const double quality = 0.3; // smallest cosine to the smooth normal for a new triangle
  auto splitLong = [&]()
  {
    for (const auto& edge : mesh.Edges())
    {
      const int a = edge[0], b = edge[1];
      if (!mesh.V[a].Alive || !mesh.V[b].Alive || mesh.IsConstrained(a, b))
      {
        continue;
      }
      const Vec mid = (mesh.V[a].X + mesh.V[b].X) * 0.5;
      if ((mesh.V[a].X - mesh.V[b].X).Norm() > (4.0 / 3.0) * size.Size(&mid.x))
      {
        // A split point near the chord leaves the surface as it is: only
        // folds are checked then (a sliver's halves may face no better).
        const vtkRemeshHostPoint at = locator.Project(&mid.x, mesh.V[a].Face);
        const bool onChord = at.Distance < 0.02 * (mesh.V[a].X - mesh.V[b].X).Norm();
        if (at.Face >= 0 && mesh.Split(a, b, at, onChord ? -2.0 : quality) >= 0)
        {
          ++counts.Splits;
        }
      }
    }
  };
  auto collapseShort = [&]()
  {
    for (const auto& edge : mesh.Edges())
    {
      int a = edge[0], b = edge[1];
      if (!mesh.V[a].Alive || !mesh.V[b].Alive || mesh.IsConstrained(a, b))
      {
        continue;
      }
      const Vec mid = (mesh.V[a].X + mesh.V[b].X) * 0.5;
      const double desired = size.Size(&mid.x);
      const double length = (mesh.V[a].X - mesh.V[b].X).Norm();
      if (!(length < 0.8 * desired))
      {
        continue;
      }
      // A very short edge (a needle's) goes at almost any price; a short
      // one only if the triangles stay good.
      const bool needle = length < 0.3 * desired;
      const double longest = (needle ? 2.5 : 4.0 / 3.0) * desired;
      if (mesh.V[a].OnLine)
      {
        std::swap(a, b);
      }
      if (!mesh.V[a].OnLine &&
        (mesh.Collapse(a, b, quality, longest) ||
          (!mesh.V[b].OnLine && mesh.Collapse(b, a, quality, longest))))
      {
        ++counts.Collapses;
      }
    }
  };
  // A cap (an angle near 180 degrees) whose long side a swap cannot change,
  // as a line segment: its apex goes into the nearer end of that side.
  auto removeCaps = [&]()
  {
    const double cosCap = std::cos(150.0 * vtkMath::Pi() / 180.0);
    for (std::size_t t = 0; t < mesh.T.size(); ++t)
    {
      if (!mesh.Alive[t])
      {
        continue;
      }
      const auto tri = mesh.T[t];
      for (int k = 0; k < 3; ++k)
      {
        const int apex = tri[k], p = tri[(k + 1) % 3], q = tri[(k + 2) % 3];
        const Vec u = mesh.V[p].X - mesh.V[apex].X, w = mesh.V[q].X - mesh.V[apex].X;
        if (mesh.V[apex].OnLine || !(u.Dot(w) < cosCap * u.Norm() * w.Norm()))
        {
          continue;
        }
        const Vec mid = (mesh.V[p].X + mesh.V[q].X) * 0.5;
        const double longest = 2.5 * size.Size(&mid.x);
        const int nearer = u.Norm() < w.Norm() ? p : q;
        if (mesh.Collapse(apex, nearer, quality, longest) ||
          mesh.Collapse(apex, nearer == p ? q : p, quality, longest))
        {
          ++counts.Collapses;
        }
        break;
      }
    }
  };
  auto smoothAll = [&]()
  {
    for (std::size_t v = 0; v < mesh.V.size(); ++v)
    {
      if (mesh.V[v].Alive && mesh.Smooth(static_cast<int>(v), quality))
      {
        ++counts.Moves;
      }
    }
  };
  // The most triangles it may make: ten times what the patch's area asks
  // for at the smallest size or twice its host faces (a fine scan starts
  // with more, which the collapses then thin out), and the boundary's fans.
  // Splitting the long edges of host slivers far thinner than the size (the
  // pinched end of a parametric surface) can multiply them without end, and
  // every check of such a mesh costs the square of its crowding.
  double area = 0.0;
  for (vtkIdType i = 0; i < numberOfFaces; ++i)
  {
    area += host.FaceAreas[faces[i]];
  }
  const double smallest = std::max(size.MinimumSize, 0.5 * size.SmallestSize());
  const double most =
    1000.0 + 4.0 * static_cast<double>(front.size()) +
    std::max(10.0 * area / (0.433 * smallest * smallest), 2.0 * static_cast<double>(numberOfFaces));
  auto tooMany = [&]()
  {
    return static_cast<double>(
             std::count(mesh.Alive.begin(), mesh.Alive.end(), static_cast<char>(1))) > most;
  };
  // Host slivers first swap into fatter triangles: a long edge across
  // slivers often has no acceptable split point on the host.
  swapRound(quality);
  for (int round = 0; round < this->Rounds; ++round)
  {
    splitLong();
    if (tooMany())
    {
      return { false,
        "its mesh from its host faces grew past " + std::to_string(static_cast<long long>(most)) +
          " triangles (host slivers far thinner than the size)" };
    }
    collapseShort();
    removeCaps();
    swapRound(quality);
    smoothAll();
    smoothAll();
  }
  splitLong();
  swapRound(quality);
  smoothAll();

  // Output: new points for the inner vertices, triangles in global ids.
  const std::size_t first = triangles.size() / 3;
  for (Vertex& vertex : mesh.V)
  {
    if (vertex.Alive && !vertex.Triangles.empty() && vertex.Global < 0)
    {
      vertex.Global =
        points.Add(&vertex.X.x, vertex.Face, vertex.Bary, vtkRemeshPointKind::Interior, this->Patch);
    }
  }
  for (std::size_t t = 0; t < mesh.T.size(); ++t)
  {
    if (mesh.Alive[t])
    {
      for (int v : mesh.T[t])
      {
        triangles.push_back(mesh.V[v].Global);
      }
    }
  }
  ++counts.Patches;
  return vtkRemeshAdvancingFront::CheckPatchMesh(
    front, {}, triangles, first, this->ExpectedEulerCharacteristic);
}
