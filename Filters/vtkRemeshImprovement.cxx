// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshImprovement.h"

#include "vtkMath.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshVector.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>

namespace
{
constexpr auto EdgeKey = &vtkRemeshEdgeSet::UndirectedKey;

//------------------------------------------------------------------------------
void Normal(const double* a, const double* b, const double* c, double n[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  vtkMath::Cross(u, v, n);
  vtkMath::Normalize(n);
}

//------------------------------------------------------------------------------
// 4 sqrt(3) A / (l1^2 + l2^2 + l3^2), signed by the orientation against `up`;
// with `facing`, also the cosine between the unit normal and `up` (from the
// same cross product: a second one for the normal alone cost as much again).
double Quality(const double* a,
  const double* b,
  const double* c,
  const double* up,
  double* facing = nullptr)
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double w[3] = { c[0] - b[0], c[1] - b[1], c[2] - b[2] };
  double n[3];
  vtkMath::Cross(u, v, n);
  const double length = vtkMath::Norm(n);
  if (facing)
  {
    double unit[3] = { n[0], n[1], n[2] };
    for (int k = 0; k < 3 && length != 0.0; ++k)
    {
      unit[k] /= length;
    }
    *facing = vtkMath::Dot(unit, up);
  }
  const double area = 0.5 * length;
  const double sum = vtkMath::Dot(u, u) + vtkMath::Dot(v, v) + vtkMath::Dot(w, w);
  if (!(sum > 0.0))
  {
    return -1.0;
  }
  const double q = 4.0 * std::sqrt(3.0) * area / sum;
  return vtkMath::Dot(n, up) > 0.0 ? q : -q;
}

//------------------------------------------------------------------------------
// The pair of triangles that swapping the edge of half-edge h1 would change:
// false unless h1 is the first of two half-edges (opposite h2) in one patch
// that wind the edge the other way; quad is p, q (the edge, as h1 runs),
// r (h1's far corner) and s (h2's), r != s.
bool SwapQuad(const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>& opposite,
  const std::vector<vtkIdType>& trianglePatch,
  vtkIdType h1,
  vtkIdType& h2,
  vtkIdType quad[4])
{
  h2 = opposite[h1];
  if (h2 < h1)
  {
    return false; // each inner edge once; boundaries, lines and junctions never
  }
  const vtkIdType t1 = h1 / 3, t2 = h2 / 3;
  if (trianglePatch[t1] != trianglePatch[t2])
  {
    return false;
  }
  const int k1 = static_cast<int>(h1 % 3), k2 = static_cast<int>(h2 % 3);
  quad[0] = triangles[3 * t1 + k1];
  quad[1] = triangles[3 * t1 + (k1 + 1) % 3];
  quad[2] = triangles[3 * t1 + (k1 + 2) % 3];
  quad[3] = triangles[3 * t2 + (k2 + 2) % 3];
  // The two triangles must wind the edge opposite ways.
  return triangles[3 * t2 + k2] == quad[1] && triangles[3 * t2 + (k2 + 1) % 3] == quad[0] &&
         quad[2] != quad[3];
}

//------------------------------------------------------------------------------
// Swaps the edge p - q of half-edges h1 (in t1 = (p, q, r)) and h2 (in
// t2 = (q, p, s)): t1 becomes (r, p, s) and t2 (s, q, r), the outer
// half-edges re-linked and the edge set updated.
void SwapEdge(vtkRemeshImprovement::Adjacency& adjacency,
  std::vector<vtkIdType>& triangles,
  vtkIdType h1,
  vtkIdType h2)
{
  auto& opposite = adjacency.Opposite;
  const vtkIdType t1 = h1 / 3, t2 = h2 / 3;
  const int k1 = static_cast<int>(h1 % 3), k2 = static_cast<int>(h2 % 3);
  const vtkIdType p = triangles[3 * t1 + k1];
  const vtkIdType q = triangles[3 * t1 + (k1 + 1) % 3];
  const vtkIdType r = triangles[3 * t1 + (k1 + 2) % 3];
  const vtkIdType s = triangles[3 * t2 + (k2 + 2) % 3];
  const vtkIdType qr = opposite[3 * t1 + (k1 + 1) % 3];
  const vtkIdType rp = opposite[3 * t1 + (k1 + 2) % 3];
  const vtkIdType ps = opposite[3 * t2 + (k2 + 1) % 3];
  const vtkIdType sq = opposite[3 * t2 + (k2 + 2) % 3];
  triangles[3 * t1] = r;
  triangles[3 * t1 + 1] = p;
  triangles[3 * t1 + 2] = s;
  triangles[3 * t2] = s;
  triangles[3 * t2 + 1] = q;
  triangles[3 * t2 + 2] = r;
  const vtkIdType outer[4] = { rp, ps, sq, qr };
  const vtkIdType inner[4] = { 3 * t1, 3 * t1 + 1, 3 * t2, 3 * t2 + 1 };
  for (int k = 0; k < 4; ++k)
  {
    opposite[inner[k]] = outer[k];
    if (outer[k] >= 0)
    {
      opposite[outer[k]] = inner[k];
    }
  }
  opposite[3 * t1 + 2] = 3 * t2 + 2;
  opposite[3 * t2 + 2] = 3 * t1 + 2;
  adjacency.Edges.Erase(EdgeKey(p, q));
  adjacency.Edges.Insert(EdgeKey(r, s));
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshImprovement::Adjacency vtkRemeshImprovement::BuildAdjacency(
  const vtkRemeshLinePoints& lines,
  const std::vector<vtkIdType>& triangles)
{
  vtkRemeshEdgeSet fixed;
  for (const auto& line : lines.Points)
  {
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      fixed.Insert(EdgeKey(line[i], line[i + 1]));
    }
  }
  const vtkIdType halves = static_cast<vtkIdType>(triangles.size());
  auto from = [&](vtkIdType h) { return triangles[h]; };
  auto to = [&](vtkIdType h) { return triangles[h - h % 3 + (h % 3 + 1) % 3]; };
  // Half-edges grouped by their smaller point (a counting sort: a few per
  // point), then by the larger one within each group: linear, where sorting
  // all half-edges by edge cost most of this function.
  vtkIdType points = 0;
  for (vtkIdType id : triangles)
  {
    points = std::max(points, id + 1);
  }
  std::vector<vtkIdType> offsets(static_cast<std::size_t>(points + 1), 0);
  for (vtkIdType h = 0; h < halves; ++h)
  {
    ++offsets[std::min(from(h), to(h)) + 1];
  }
  for (vtkIdType p = 0; p < points; ++p)
  {
    offsets[p + 1] += offsets[p];
  }
  std::vector<std::pair<vtkIdType, vtkIdType>> order(static_cast<std::size_t>(halves));
  {
    std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
    for (vtkIdType h = 0; h < halves; ++h)
    {
      const vtkIdType a = from(h), b = to(h);
      order[fill[std::min(a, b)]++] = { std::max(a, b), h };
    }
  }
  Adjacency adjacency;
  auto& opposite = adjacency.Opposite;
  opposite.assign(static_cast<std::size_t>(halves), -1);
  adjacency.Edges.Reserve(static_cast<std::size_t>(halves / 2 + 1));
  for (vtkIdType p = 0; p < points; ++p)
  {
    const auto first = order.begin() + offsets[p], last = order.begin() + offsets[p + 1];
    std::sort(first, last);
    for (auto i = first; i != last;)
    {
      auto j = i;
      while (j != last && j->first == i->first)
      {
        ++j;
      }
      const std::uint64_t key = EdgeKey(p, i->first);
      adjacency.Edges.Insert(key);
      const bool onLine = fixed.Contains(key);
      if (j - i == 2 && !onLine)
      {
        opposite[i->second] = (i + 1)->second;
        opposite[(i + 1)->second] = i->second;
      }
      else if (j - i >= 2 || onLine)
      {
        for (auto k = i; k != j; ++k)
        {
          opposite[k->second] = -2;
        }
      }
      i = j;
    }
  }
  return adjacency;
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshImprovement::Swap(Adjacency& adjacency,
  const std::vector<vtkIdType>& trianglePatch,
  const vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  int passes) const
{
  const double cosDihedral = std::cos(vtkMath::RadiansFromDegrees(this->MaximumDihedral));
  const double sliverSine = std::sin(vtkMath::RadiansFromDegrees(this->SliverAngle));
  const double cosHost = std::cos(vtkMath::RadiansFromDegrees(30.0));
  const vtkIdType halves = static_cast<vtkIdType>(triangles.size());
  auto& opposite = adjacency.Opposite;
  auto& edges = adjacency.Edges;
  vtkIdType swaps = 0;
  // Points do not move here, so an edge tried in one pass gives the same
  // answer in the next unless one of its two triangles changed since (a swap
  // there, or of a neighbour, which also re-links its opposite half-edge) or
  // it was refused only because its new edge existed elsewhere. Later passes
  // try those edges only (the rest of a pass is most of the swap time).
  const std::size_t count = triangles.size() / 3;
  std::vector<char> changed(count, 1), changedNext(count, 0);
  // Each triangle's smallest sine, computed when first asked and again after
  // a swap changes it (an edge asked for both of its triangles').
  std::vector<double> sine(count, -1.0);
  auto sineOf = [&](vtkIdType t)
  {
    if (sine[t] < 0.0)
    {
      const vtkIdType* ids = triangles.data() + 3 * t;
      sine[t] =
        vtkRemeshSmallestSine(points.GetPoint(ids[0]), points.GetPoint(ids[1]), points.GetPoint(ids[2]));
    }
    return sine[t];
  };
  for (int pass = 0; pass < passes; ++pass)
  {
    vtkIdType done = 0;
    for (vtkIdType h1 = 0; h1 < halves; ++h1)
    {
      vtkIdType h2, quad[4];
      if (!SwapQuad(triangles, opposite, trianglePatch, h1, h2, quad))
      {
        continue;
      }
      const vtkIdType t1 = h1 / 3, t2 = h2 / 3;
      if (!changed[t1] && !changed[t2])
      {
        continue;
      }
      const vtkIdType p = quad[0], q = quad[1], r = quad[2], s = quad[3];
      const double* xp = points.GetPoint(p);
      const double* xq = points.GetPoint(q);
      const double* xr = points.GetPoint(r);
      const double* xs = points.GetPoint(s);
      // The gain first: most edges of a fresh front mesh have none, and it
      // costs less than the four normals of the shape tests.
      const double before = std::min(sineOf(t1), sineOf(t2));
      if (!(vtkRemeshSmallestSine(xr, xp, xs) > before + 0.005) ||
          !(vtkRemeshSmallestSine(xs, xq, xr) > before + 0.005))
      {
        continue; // no gain
      }
      double n1[3], n2[3], m1[3], m2[3];
      Normal(xr, xp, xs, m1);
      Normal(xs, xq, xr, m2);
      if (this->Host && before < sliverSine)
      {
        // A sliver's own normal says little (its height is of the order of
        // its points' noise): the pair is judged against the host normals
        // under its four points instead.
        double up[3] = { 0, 0, 0 };
        for (vtkIdType v : { p, q, r, s })
        {
          const double* n = this->Host->GetFaceNormal(points.HostFace[v]);
          for (int c = 0; c < 3; ++c)
          {
            up[c] += n[c];
          }
        }
        vtkMath::Normalize(up);
        if (vtkMath::Dot(m1, m2) < cosDihedral || vtkMath::Dot(m1, up) < cosHost ||
            vtkMath::Dot(m2, up) < cosHost)
        {
          continue;
        }
      }
      else
      {
        Normal(xp, xq, xr, n1);
        Normal(xq, xp, xs, n2);
        if (vtkMath::Dot(n1, n2) < cosDihedral)
        {
          continue; // a bend: swapping would cut through the surface
        }
        const double up[3] = { n1[0] + n2[0], n1[1] + n2[1], n1[2] + n2[2] };
        if (vtkMath::Dot(m1, m2) < cosDihedral || vtkMath::Dot(m1, up) <= 0.0 ||
            vtkMath::Dot(m2, up) <= 0.0)
        {
          continue;
        }
      }
      if (edges.Contains(EdgeKey(r, s)))
      {
        changedNext[t1] = 1; // the other edge r - s may be swapped away meanwhile
        continue;
      }
      SwapEdge(adjacency, triangles, h1, h2);
      // Their other edges are tried again, later in this pass and in the next.
      changed[t1] = changed[t2] = 1;
      changedNext[t1] = changedNext[t2] = 1;
      sine[t1] = sine[t2] = -1.0;
      ++done;
    }
    swaps += done;
    if (done == 0)
    {
      break;
    }
    changed.swap(changedNext);
    std::fill(changedNext.begin(), changedNext.end(), 0);
  }
  return swaps;
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshImprovement::SwapForValence(Adjacency& adjacency,
  const std::vector<vtkIdType>& trianglePatch,
  const vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  int passes) const
{
  const double cosDihedral = std::cos(vtkMath::RadiansFromDegrees(this->MaximumDihedral));
  const vtkIdType halves = static_cast<vtkIdType>(triangles.size());
  const std::size_t count = triangles.size() / 3;
  auto& opposite = adjacency.Opposite;
  // Per point and patch, the triangles there and the angle that they fill,
  // whose sixth is the ideal count: 6 inside a flat patch, 3 along a
  // straight line, fewer at an acute corner. Swaps leave each point's angle
  // as it is. Inner points have one patch; line points, a fan per patch
  // (made as the triangles are counted: the swaps, within a patch, make no
  // new one, so the references below stay valid).
  struct Fan
  {
    int Count = 0;
    double Angle = 0.0;
  };
  std::vector<Fan> inner(static_cast<std::size_t>(points.GetNumberOfPoints()));
  // A line point's fans, one per patch round it (a few: a vector each).
  struct PatchFan
  {
    vtkIdType Patch;
    Fan Of;
  };
  std::vector<std::vector<PatchFan>> onLines(static_cast<std::size_t>(points.GetNumberOfPoints()));
  auto fanOf = [&](vtkIdType v, vtkIdType t) -> Fan&
  {
    if (points.Kind[v] == vtkRemeshPointKind::Interior)
    {
      return inner[v];
    }
    std::vector<PatchFan>& fans = onLines[v];
    const vtkIdType patch = trianglePatch[t];
    for (PatchFan& fan : fans)
    {
      if (fan.Patch == patch)
      {
        return fan.Of;
      }
    }
    fans.push_back({ patch, Fan() });
    return fans.back().Of;
  };
  for (std::size_t t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType v = triangles[3 * t + k];
      const double* x = points.GetPoint(v);
      const double* a = points.GetPoint(triangles[3 * t + (k + 1) % 3]);
      const double* b = points.GetPoint(triangles[3 * t + (k + 2) % 3]);
      const double u[3] = { a[0] - x[0], a[1] - x[1], a[2] - x[2] };
      const double w[3] = { b[0] - x[0], b[1] - x[1], b[2] - x[2] };
      Fan& fan = fanOf(v, static_cast<vtkIdType>(t));
      ++fan.Count;
      fan.Angle += vtkMath::AngleBetweenVectors(u, w);
    }
  }
  const double sixth = vtkMath::Pi() / 3.0;
  vtkIdType swaps = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    vtkIdType done = 0;
    for (vtkIdType h1 = 0; h1 < halves; ++h1)
    {
      vtkIdType h2, quad[4];
      if (!SwapQuad(triangles, opposite, trianglePatch, h1, h2, quad))
      {
        continue;
      }
      const vtkIdType t1 = h1 / 3;
      const vtkIdType p = quad[0], q = quad[1], r = quad[2], s = quad[3];
      // The sum of the squared excesses over the ideal counts falls by
      // 2 (e_p + e_q - e_r - e_s) - 4 when p - q becomes r - s.
      Fan& fp = fanOf(p, t1);
      Fan& fq = fanOf(q, t1);
      Fan& fr = fanOf(r, t1);
      Fan& fs = fanOf(s, t1);
      auto excess = [sixth](const Fan& fan) { return fan.Count - fan.Angle / sixth; };
      if (!(excess(fp) + excess(fq) - excess(fr) - excess(fs) > 2.0))
      {
        continue;
      }
      // The shape may lose a quarter of its smallest sine (the smoothing
      // that follows opens it again), not turn, nor cut through a bend.
      const double* xp = points.GetPoint(p);
      const double* xq = points.GetPoint(q);
      const double* xr = points.GetPoint(r);
      const double* xs = points.GetPoint(s);
      const double before =
        std::min(vtkRemeshSmallestSine(xp, xq, xr), vtkRemeshSmallestSine(xq, xp, xs));
      if (!(std::min(vtkRemeshSmallestSine(xr, xp, xs), vtkRemeshSmallestSine(xs, xq, xr)) >=
            0.75 * before))
      {
        continue;
      }
      double n1[3], n2[3], m1[3], m2[3];
      Normal(xr, xp, xs, m1);
      Normal(xs, xq, xr, m2);
      Normal(xp, xq, xr, n1);
      Normal(xq, xp, xs, n2);
      const double up[3] = { n1[0] + n2[0], n1[1] + n2[1], n1[2] + n2[2] };
      if (vtkMath::Dot(n1, n2) < cosDihedral || vtkMath::Dot(m1, m2) < cosDihedral ||
          vtkMath::Dot(m1, up) <= 0.0 || vtkMath::Dot(m2, up) <= 0.0 ||
          adjacency.Edges.Contains(EdgeKey(r, s)))
      {
        continue;
      }
      SwapEdge(adjacency, triangles, h1, h2);
      --fp.Count;
      --fq.Count;
      ++fr.Count;
      ++fs.Count;
      ++done;
    }
    swaps += done;
    if (done == 0)
    {
      break;
    }
  }
  return swaps;
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshImprovement::CollapseNeedles(
  const std::vector<vtkRemeshHostLocator*>& locators,
  std::vector<vtkIdType>& trianglePatch,
  const vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  double angle) const
{
  const vtkIdType n = points.GetNumberOfPoints();
  const vtkIdType count = static_cast<vtkIdType>(triangles.size() / 3);
  const double sineLimit = std::sin(vtkMath::RadiansFromDegrees(angle));
  auto sine = [&](vtkIdType t)
  {
    const vtkIdType* ids = triangles.data() + 3 * t;
    return vtkRemeshSmallestSine(points.GetPoint(ids[0]), points.GetPoint(ids[1]), points.GetPoint(ids[2]));
  };
  auto isNeedle = [&](vtkIdType t)
  {
    const vtkIdType* ids = triangles.data() + 3 * t;
    return points.Kind[ids[0]] != vtkRemeshPointKind::Corner &&
      points.Kind[ids[1]] != vtkRemeshPointKind::Corner &&
      points.Kind[ids[2]] != vtkRemeshPointKind::Corner && sine(t) < sineLimit;
  };
  std::vector<vtkIdType> needles;
  for (vtkIdType t = 0; t < count; ++t)
  {
    if (isNeedle(t))
    {
      needles.push_back(t);
    }
  }
  if (needles.empty())
  {
    return 0; // the usual case: no adjacency to build
  }
  std::vector<std::vector<vtkIdType>> around(static_cast<std::size_t>(n));
  for (vtkIdType t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      around[triangles[3 * t + k]].push_back(t);
    }
  }
  std::vector<char> dead(static_cast<std::size_t>(count), 0);
  auto has = [&](vtkIdType t, vtkIdType v)
  { return triangles[3 * t] == v || triangles[3 * t + 1] == v || triangles[3 * t + 2] == v; };
  std::vector<vtkIdType> shared, neighboursV, neighboursW;
  auto neighbours = [&](vtkIdType v, std::vector<vtkIdType>& out)
  {
    out.clear();
    for (vtkIdType t : around[v])
    {
      for (int k = 0; k < 3; ++k)
      {
        if (triangles[3 * t + k] != v)
        {
          out.push_back(triangles[3 * t + k]);
        }
      }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  };
  // Point v into w, if that is allowed and improves the angles around v.
  auto collapse = [&](vtkIdType v, vtkIdType w)
  {
    shared.clear();
    double worstBefore = 1.0, longestBefore = 0.0;
    for (vtkIdType t : around[v])
    {
      if (has(t, w))
      {
        shared.push_back(t);
      }
      worstBefore = std::min(worstBefore, sine(t));
      for (int k = 0; k < 3; ++k)
      {
        longestBefore = std::max(longestBefore,
          std::sqrt(vtkMath::Distance2BetweenPoints(
            points.GetPoint(triangles[3 * t + k]), points.GetPoint(triangles[3 * t + (k + 1) % 3]))));
      }
    }
    if (shared.size() != 2)
    {
      return false; // a boundary or a junction edge
    }
    // Link condition: the common neighbours are the two far corners only.
    neighbours(v, neighboursV);
    neighbours(w, neighboursW);
    std::vector<vtkIdType> common;
    std::set_intersection(neighboursV.begin(), neighboursV.end(), neighboursW.begin(),
      neighboursW.end(), std::back_inserter(common));
    if (common.size() != 2)
    {
      return false;
    }
    double up[3];
    locators[points.Owner[v]]->Normal(points.HostFace[v], points.Bary.data() + 3 * v, up);
    const double* xw = points.GetPoint(w);
    double worstAfter = 1.0;
    for (vtkIdType t : around[v])
    {
      if (has(t, w))
      {
        continue;
      }
      const double* x[3];
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType id = triangles[3 * t + k];
        x[k] = id == v ? xw : points.GetPoint(id);
        if (id != v && id != w &&
          std::sqrt(vtkMath::Distance2BetweenPoints(points.GetPoint(id), xw)) > longestBefore)
        {
          return false;
        }
      }
      double normal[3];
      Normal(x[0], x[1], x[2], normal);
      if (vtkMath::Dot(normal, up) < 0.5)
      {
        return false;
      }
      worstAfter = std::min(worstAfter, vtkRemeshSmallestSine(x[0], x[1], x[2]));
    }
    if (!(worstAfter > worstBefore + 1e-3))
    {
      return false;
    }
    for (vtkIdType t : shared)
    {
      dead[t] = 1;
      for (int k = 0; k < 3; ++k)
      {
        auto& list = around[triangles[3 * t + k]];
        list.erase(std::remove(list.begin(), list.end(), t), list.end());
      }
    }
    for (vtkIdType t : around[v])
    {
      for (int k = 0; k < 3; ++k)
      {
        triangles[3 * t + k] = triangles[3 * t + k] == v ? w : triangles[3 * t + k];
      }
      around[w].push_back(t);
    }
    around[v].clear();
    return true;
  };
  vtkIdType collapses = 0;
  for (const vtkIdType t : needles)
  {
    const vtkIdType* ids = triangles.data() + 3 * t;
    if (dead[t] || !isNeedle(t))
    {
      continue;
    }
    // Its edges, shortest first; an inner end goes into the other end.
    std::array<std::pair<double, int>, 3> edges;
    for (int k = 0; k < 3; ++k)
    {
      edges[k] = { vtkMath::Distance2BetweenPoints(
                     points.GetPoint(ids[k]), points.GetPoint(ids[(k + 1) % 3])),
        k };
    }
    std::sort(edges.begin(), edges.end());
    bool done = false;
    for (const auto& edge : edges)
    {
      const vtkIdType a = ids[edge.second], b = ids[(edge.second + 1) % 3];
      for (const auto& ends : { std::make_pair(a, b), std::make_pair(b, a) })
      {
        if (!done && points.Kind[ends.first] == vtkRemeshPointKind::Interior &&
          collapse(ends.first, ends.second))
        {
          done = true;
          ++collapses;
        }
      }
      if (done)
      {
        break;
      }
    }
  }
  if (collapses > 0)
  {
    std::size_t kept = 0;
    for (vtkIdType t = 0; t < count; ++t)
    {
      if (!dead[t])
      {
        std::copy(triangles.begin() + 3 * t, triangles.begin() + 3 * t + 3,
          triangles.begin() + 3 * kept);
        trianglePatch[kept] = trianglePatch[t];
        ++kept;
      }
    }
    triangles.resize(3 * kept);
    trianglePatch.resize(kept);
  }
  return collapses;
}

//------------------------------------------------------------------------------
vtkRemeshImprovement::Counts vtkRemeshImprovement::Execute(
  const std::vector<vtkRemeshHostLocator*>& locators,
  const vtkRemeshLinePoints& lines,
  std::vector<vtkIdType>& trianglePatch,
  vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles) const
{
  Counts counts;
  // With Active set, a round of moves only (after line points slid).
  const bool full = this->Active == nullptr;
  Adjacency adjacency;
  if (full)
  {
    adjacency = BuildAdjacency(lines, triangles);
    counts.Swaps += this->Swap(adjacency, trianglePatch, points, triangles);
  }
  const vtkIdType n = points.GetNumberOfPoints();
  std::vector<vtkIdType> offsets, incident;
  struct
  {
    std::vector<vtkIdType> Offsets, Values;
  } patchPoints;
  auto smoothAndSwap = [&]()
  {
    const vtkIdType count = static_cast<vtkIdType>(triangles.size() / 3);
    // Triangles of each point (rebuilt: swaps change them).
    offsets.assign(static_cast<std::size_t>(n + 1), 0);
    for (vtkIdType id : triangles)
    {
      ++offsets[id + 1];
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      offsets[i + 1] += offsets[i];
    }
    incident.resize(triangles.size());
    std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
    for (vtkIdType t = 0; t < count; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        incident[fill[triangles[3 * t + k]]++] = t;
      }
    }
    // The interior points of each patch in ascending order, the patches
    // side by side: a point's ring is its own patch's triangles, whose
    // other points are its patch's or line points (which stay), so each
    // patch moves as it would alone and the result is the same as one pass
    // over all points in order, for any number of threads.
    const auto moves = [&](vtkIdType v)
    {
      return points.Kind[v] == vtkRemeshPointKind::Interior && offsets[v + 1] > offsets[v] &&
        (!this->Active || (*this->Active)[v]);
    };
    patchPoints.Offsets.assign(locators.size() + 1, 0);
    for (vtkIdType v = 0; v < n; ++v)
    {
      if (moves(v))
      {
        ++patchPoints.Offsets[points.Owner[v] + 1];
      }
    }
    for (std::size_t patch = 0; patch < locators.size(); ++patch)
    {
      patchPoints.Offsets[patch + 1] += patchPoints.Offsets[patch];
    }
    patchPoints.Values.resize(static_cast<std::size_t>(patchPoints.Offsets.back()));
    std::vector<vtkIdType> next(patchPoints.Offsets.begin(), patchPoints.Offsets.end() - 1);
    for (vtkIdType v = 0; v < n; ++v)
    {
      if (moves(v))
      {
        patchPoints.Values[next[points.Owner[v]]++] = v;
      }
    }
    vtkSMPThreadLocal<Counts> movedPerThread;
    vtkSMPThreadLocal<std::vector<vtkIdType>> rings;
    vtkSMPTools::For(0,
      static_cast<vtkIdType>(locators.size()),
      1,
      [&](vtkIdType firstPatch, vtkIdType lastPatch)
      {
        Counts& tally = movedPerThread.Local();
        std::vector<vtkIdType>& ring = rings.Local();
        for (vtkIdType patch = firstPatch; patch < lastPatch; ++patch)
        {
          for (vtkIdType k = patchPoints.Offsets[patch]; k < patchPoints.Offsets[patch + 1]; ++k)
          {
            const vtkIdType v = patchPoints.Values[k];
            vtkRemeshHostLocator* locator = locators[points.Owner[v]];
            // The centre of the neighbours, and the worst triangle now.
            ring.clear();
            double hostNormal[3];
            locator->Normal(points.HostFace[v], points.Bary.data() + 3 * v, hostNormal);
            double worst = 1.0, sum = 0.0;
            for (vtkIdType i = offsets[v]; i < offsets[v + 1]; ++i)
            {
              const vtkIdType* t = triangles.data() + 3 * incident[i];
              const double q = Quality(
                points.GetPoint(t[0]), points.GetPoint(t[1]), points.GetPoint(t[2]), hostNormal);
              worst = std::min(worst, q);
              sum += q;
              for (int k = 0; k < 3; ++k)
              {
                if (t[k] != v)
                {
                  ring.push_back(t[k]);
                }
              }
            }
            std::sort(ring.begin(), ring.end());
            ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
            double centre[3] = { 0, 0, 0 };
            for (vtkIdType w : ring)
            {
              const double* x = points.GetPoint(w);
              for (int c = 0; c < 3; ++c)
              {
                centre[c] += x[c] / static_cast<double>(ring.size());
              }
            }
            // A second target: the mean of the positions that would make each
            // triangle around equilateral on its far edge (better angles than the
            // plain centre next to lines). Half-way moves gave nothing more.
            double apex[3] = { 0, 0, 0 };
            for (vtkIdType i = offsets[v]; i < offsets[v + 1]; ++i)
            {
              const vtkIdType* t = triangles.data() + 3 * incident[i];
              const int k = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
              const double* a = points.GetPoint(t[(k + 1) % 3]);
              const double* b = points.GetPoint(t[(k + 2) % 3]);
              const double e[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
              double left[3];
              // In the triangle's own plane where it faces the host (on a
              // curved patch the host's tangent plane at the point tilts
              // away from the triangles round it).
              double up[3] = { hostNormal[0], hostNormal[1], hostNormal[2] };
              double own[3];
              Normal(points.GetPoint(v), a, b, own);
              if (vtkMath::Dot(own, hostNormal) > 0.5)
              {
                std::copy(own, own + 3, up);
              }
              vtkMath::Cross(up, e, left);
              vtkMath::Normalize(left);
              const double height = 0.5 * std::sqrt(3.0) * vtkMath::Norm(e);
              for (int c = 0; c < 3; ++c)
              {
                apex[c] += (0.5 * (a[c] + b[c]) + height * left[c]) /
                           static_cast<double>(offsets[v + 1] - offsets[v]);
              }
            }
            double old[3];
            std::copy(points.X.begin() + 3 * v, points.X.begin() + 3 * v + 3, old);
            double targets[2][3];
            for (int c = 0; c < 3; ++c)
            {
              targets[0][c] = apex[c];
              targets[1][c] = centre[c];
            }
            // Each target projected onto the patch; kept if the worst triangle
            // around gets better (the better the more), else if the triangles
            // around get better on the whole while the worst loses at most
            // WorstSlack and stays above SlackFloor; never if one turns
            // against the host.
            double bestWorst = worst, bestSum = sum;
            bool raisesWorst = false;
            vtkRemeshHostPoint best;
            for (const auto& target : targets)
            {
              const vtkRemeshHostPoint moved = locator->Project(target, points.HostFace[v]);
              if (moved.Face < 0)
              {
                continue;
              }
              double movedNormal[3];
              locator->Normal(moved.Face, moved.Bary, movedNormal);
              std::copy(moved.X, moved.X + 3, points.X.begin() + 3 * v);
              double worstAfter = 1.0, sumAfter = 0.0;
              bool facing = true;
              for (vtkIdType i = offsets[v]; i < offsets[v + 1] && facing; ++i)
              {
                const vtkIdType* t = triangles.data() + 3 * incident[i];
                const double* a = points.GetPoint(t[0]);
                const double* b = points.GetPoint(t[1]);
                const double* c = points.GetPoint(t[2]);
                double cosine = 0.0;
                const double q = Quality(a, b, c, movedNormal, &cosine);
                worstAfter = std::min(worstAfter, q);
                sumAfter += q;
                facing = cosine > 0.5;
              }
              if (!facing)
              {
                continue;
              }
              if (worstAfter > bestWorst)
              {
                bestWorst = worstAfter;
                raisesWorst = true;
                best = moved;
              }
              else if (!raisesWorst && sumAfter > bestSum + 1e-6 &&
                       worstAfter >= worst - this->WorstSlack && worstAfter >= this->SlackFloor)
              {
                bestSum = sumAfter;
                best = moved;
              }
            }
            if (best.Face >= 0)
            {
              std::copy(best.X, best.X + 3, points.X.begin() + 3 * v);
              points.HostFace[v] = best.Face;
              std::copy(best.Bary, best.Bary + 3, points.Bary.begin() + 3 * v);
              ++tally.Moves;
            }
            else
            {
              std::copy(old, old + 3, points.X.begin() + 3 * v);
              ++tally.RejectedMoves;
            }
          }
        }
      });
    for (const Counts& tally : movedPerThread)
    {
      counts.Moves += tally.Moves;
      counts.RejectedMoves += tally.RejectedMoves;
    }
    if (full)
    {
      counts.Swaps += this->Swap(adjacency, trianglePatch, points, triangles);
    }
  };
  for (int iteration = 0; iteration < this->Iterations; ++iteration)
  {
    if (full)
    {
      // Valences towards the ideal first; the smoothing then opens the
      // triangles those swaps leave skewed.
      counts.Swaps += this->SwapForValence(adjacency, trianglePatch, points, triangles);
    }
    smoothAndSwap();
  }
  // Needles that swaps and moves could not open: one short edge collapsed
  // each, then the neighbourhood swapped and smoothed once more.
  counts.Collapses = full ? this->CollapseNeedles(locators, trianglePatch, points, triangles) : 0;
  if (counts.Collapses > 0)
  {
    adjacency = BuildAdjacency(lines, triangles);
    counts.Swaps += this->Swap(adjacency, trianglePatch, points, triangles);
    if (this->Iterations > 0)
    {
      smoothAndSwap();
    }
  }
  return counts;
}
