// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
// Terms. Points with identical coordinates are one vertex (an STL file has no
// shared points of its own). All tolerances are distances of Tolerance (1e-9)
// times the longest edge of the triangle, or of the larger of the two
// triangles of a pair. A triangle is degenerate when it repeats a vertex or
// when its third corner lies within the tolerance of its longest edge's line;
// degenerate triangles are counted apart and take no part in the pair test.
// Two non-degenerate triangles intersect when the closed triangles have a
// common point other than what they share by construction:
// - no common vertex: any common point (touching within the tolerance counts);
// - one common vertex v: a common point other than v, i.e. the edge opposite
//   v in one triangle meets the other triangle (both are convex and contain v,
//   so any overlap reaches such an edge);
// - one common edge: only when they fold onto each other, i.e. coplanar with
//   the third corners on the same side of the edge (two planes through one
//   line meet only along it);
// - three common vertices: always (a duplicated face).
//
// Predicates. A pair is coplanar when all corners of one triangle lie within
// the tolerance of the other's plane; it is then decided in 2D, in the
// projection that drops the largest component of that plane's normal (edge
// crossings, corners inside, the side of a shared edge). Otherwise, as in
// Moller's test, a triangle entirely on one side of the other's plane is
// rejected, and two closed triangles meet iff an edge of one meets the other
// (the ends of their common segment lie on edges). An edge meets a triangle
// where it crosses the plane: the crossing point is computed from the signed
// distances of its ends and tested in 2D, rather than decided by the signs of
// orientations of the edge against the triangle's edges (Guigue-Devillers'
// predicates): under a tolerance those signs are noise for an edge nearly in
// the plane, and a flat region far from the origin (UTM coordinates) then
// reports false crossings. An edge within the tolerance of the plane is
// tested in 2D as a segment.
//
// Search. Triangles go into the cells of a uniform grid that their bounding
// box overlaps and their plane crosses (cell size about the mean triangle
// extent, grown until the grid has at most 4 cells per triangle); each
// triangle is then tested against the higher-numbered triangles that share a
// cell with it and whose boxes overlap, in parallel (vtkSMPTools), with the
// same count for any number of threads.
//
// References: T. Moller, A fast triangle-triangle intersection test, J.
// Graphics Tools 2 (1997); P. Guigue, O. Devillers, Fast and robust
// triangle-triangle overlap test using orientation predicates, J. Graphics
// Tools 8 (2003) (the exact-arithmetic form of the latter needs no tolerance
// but then misses folds that rounding has lifted off the plane).
#include "vtkRemeshSelfIntersection.h"

#include "vtkRemeshTriangleGrid.h"

#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <utility>
#include <vector>

namespace
{
using Point = std::array<double, 3>;
using Triangle = std::array<vtkIdType, 3>;

constexpr double Tolerance = vtkRemeshSelfIntersection::Tolerance;

struct Surface
{
  std::vector<Point> Points;
  std::vector<Triangle> Triangles;
};

Point Subtract(const Point& a, const Point& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

Point Cross(const Point& a, const Point& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double Dot(const Point& a, const Point& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Length(const Point& a)
{
  return std::sqrt(Dot(a, a));
}

/// -1, 0 or 1: the sign of a distance, 0 within the tolerance.
int Side(double distance, double tolerance)
{
  if (std::abs(distance) <= tolerance)
  {
    return 0;
  }
  return distance > 0 ? 1 : -1;
}

/// One triangle's corners, unit normal and longest edge.
struct Face
{
  Point P[3];
  Point Normal;
  double Size;

  double Distance(const Point& x) const { return Dot(this->Normal, Subtract(x, this->P[0])); }
};

/// 2D tests in the projection that drops the largest component of a normal; distances
/// below the tolerance count as zero (touching).
struct Projection
{
  int X, Y;
  double Tolerance;

  Projection(const Point& normal, double tolerance)
    : Tolerance(tolerance)
  {
    const double n[3] = { std::abs(normal[0]), std::abs(normal[1]), std::abs(normal[2]) };
    const int axis = n[0] >= n[1] ? (n[0] >= n[2] ? 0 : 2) : (n[1] >= n[2] ? 1 : 2);
    this->X = (axis + 1) % 3;
    this->Y = (axis + 2) % 3;
  }

  /// Side of c with respect to the line ab.
  int Orient(const Point& a, const Point& b, const Point& c) const
  {
    const double ux = b[this->X] - a[this->X], uy = b[this->Y] - a[this->Y];
    const double vx = c[this->X] - a[this->X], vy = c[this->Y] - a[this->Y];
    return Side(ux * vy - uy * vx, this->Tolerance * std::sqrt(ux * ux + uy * uy));
  }

  /// c, on the line ab, lies on the closed segment ab.
  bool Between(const Point& a, const Point& b, const Point& c) const
  {
    const double ux = b[this->X] - a[this->X], uy = b[this->Y] - a[this->Y];
    const double t = ux * (c[this->X] - a[this->X]) + uy * (c[this->Y] - a[this->Y]);
    const double length = std::sqrt(ux * ux + uy * uy);
    return t >= -this->Tolerance * length && t <= length * (length + this->Tolerance);
  }

  bool SegmentsMeet(const Point& a, const Point& b, const Point& c, const Point& d) const
  {
    const int abc = this->Orient(a, b, c), abd = this->Orient(a, b, d);
    const int cda = this->Orient(c, d, a), cdb = this->Orient(c, d, b);
    if (abc * abd < 0 && cda * cdb < 0)
    {
      return true;
    }
    return (abc == 0 && this->Between(a, b, c)) || (abd == 0 && this->Between(a, b, d)) ||
           (cda == 0 && this->Between(c, d, a)) || (cdb == 0 && this->Between(c, d, b));
  }

  bool InTriangle(const Point& p, const Point* t) const
  {
    const int s0 = this->Orient(t[0], t[1], p), s1 = this->Orient(t[1], t[2], p),
              s2 = this->Orient(t[2], t[0], p);
    return !((s0 > 0 || s1 > 0 || s2 > 0) && (s0 < 0 || s1 < 0 || s2 < 0));
  }

  bool SegmentMeetsTriangle(const Point& p, const Point& q, const Point* t) const
  {
    return this->InTriangle(p, t) || this->InTriangle(q, t) ||
           this->SegmentsMeet(p, q, t[0], t[1]) || this->SegmentsMeet(p, q, t[1], t[2]) ||
           this->SegmentsMeet(p, q, t[2], t[0]);
  }

  bool TrianglesMeet(const Point* a, const Point* b) const
  {
    for (int k = 0; k < 3; ++k)
    {
      for (int m = 0; m < 3; ++m)
      {
        if (this->SegmentsMeet(a[k], a[(k + 1) % 3], b[m], b[(m + 1) % 3]))
        {
          return true;
        }
      }
    }
    return this->InTriangle(a[0], b) || this->InTriangle(b[0], a);
  }
};

/// The closed segment pq, its ends at signed distances dp and dq from the face's plane,
/// meets the closed face. The crossing point is computed, not decided by signs of
/// orientations, so that a segment nearly in the plane cannot pass by noise.
bool SegmentMeetsFace(const Point& p,
  const Point& q,
  double dp,
  double dq,
  const Face& face,
  double tolerance)
{
  const int sp = Side(dp, tolerance), sq = Side(dq, tolerance);
  if (sp == sq && sp != 0)
  {
    return false;
  }
  const Projection plane(face.Normal, tolerance);
  if (sp == 0 && sq == 0)
  {
    return plane.SegmentMeetsTriangle(p, q, face.P);
  }
  Point crossing = sp == 0 ? p : q;
  if (sp != 0 && sq != 0)
  {
    const double t = dp / (dp - dq);
    crossing = { p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]), p[2] + t * (q[2] - p[2]) };
  }
  return plane.InTriangle(crossing, face.P);
}

bool IsDegenerate(const Surface& surface, const Triangle& t)
{
  if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
  {
    return true;
  }
  const Point& a = surface.Points[t[0]];
  const Point& b = surface.Points[t[1]];
  const Point& c = surface.Points[t[2]];
  const Point ab = Subtract(b, a), bc = Subtract(c, b), ca = Subtract(a, c);
  const double longest2 = std::max({ Dot(ab, ab), Dot(bc, bc), Dot(ca, ca) });
  return Length(Cross(ab, Subtract(c, a))) <= Tolerance * longest2;
}

using Box = vtkRemeshTriangleGrid::Box;

bool BoxesOverlap(const Box& a, const Box& b)
{
  return a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] && a[4] <= b[5] &&
         b[4] <= a[5];
}

Face FaceOf(const Surface& surface, const Triangle& t)
{
  Face face;
  for (int k = 0; k < 3; ++k)
  {
    face.P[k] = surface.Points[t[k]];
  }
  const Point normal = Cross(Subtract(face.P[1], face.P[0]), Subtract(face.P[2], face.P[0]));
  const double length = Length(normal);
  face.Normal = { normal[0] / length, normal[1] / length, normal[2] / length };
  face.Size =
    std::sqrt(std::max({ Dot(Subtract(face.P[1], face.P[0]), Subtract(face.P[1], face.P[0])),
      Dot(Subtract(face.P[2], face.P[1]), Subtract(face.P[2], face.P[1])),
      Dot(Subtract(face.P[0], face.P[2]), Subtract(face.P[0], face.P[2])) }));
  return face;
}

/// Whether two non-degenerate triangles intersect beyond what they share (see the top).
bool PairIntersects(const Face& a, const Triangle& s, const Face& b, const Triangle& t)
{
  int common = 0;
  int sharedInS[3], sharedInT[3];
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (s[i] == t[j])
      {
        sharedInS[common] = i;
        sharedInT[common] = j;
        ++common;
      }
    }
  }
  if (common == 3)
  {
    return true; // the same three vertices: a duplicated face
  }
  // Distances of a's corners to b's plane and of b's corners to a's plane (shared: 0).
  const double tolerance = Tolerance * std::max(a.Size, b.Size);
  double toB[3], toA[3];
  for (int k = 0; k < 3; ++k)
  {
    toB[k] = b.Distance(a.P[k]);
    toA[k] = a.Distance(b.P[k]);
  }
  for (int k = 0; k < common; ++k)
  {
    toB[sharedInS[k]] = toA[sharedInT[k]] = 0;
  }
  const auto inPlane = [tolerance](const double* d)
  {
    return std::abs(d[0]) <= tolerance && std::abs(d[1]) <= tolerance &&
           std::abs(d[2]) <= tolerance;
  };
  const bool bInPlaneOfA = inPlane(toA), aInPlaneOfB = inPlane(toB);
  // With one vertex in common, rotate both so that it comes first: the opposite edges are 1-2.
  const int i = common == 1 ? sharedInS[0] : 0, j = common == 1 ? sharedInT[0] : 0;
  const int a1 = (i + 1) % 3, a2 = (i + 2) % 3, b1 = (j + 1) % 3, b2 = (j + 2) % 3;

  if (bInPlaneOfA || aInPlaneOfB)
  {
    const Projection plane(bInPlaneOfA ? a.Normal : b.Normal, tolerance);
    if (common == 0)
    {
      return plane.TrianglesMeet(a.P, b.P);
    }
    if (common == 1)
    {
      return plane.SegmentMeetsTriangle(a.P[a1], a.P[a2], b.P) ||
             plane.SegmentMeetsTriangle(b.P[b1], b.P[b2], a.P);
    }
    // One common edge uw: a fold when the third corners lie on the same side of it.
    const Point& u = a.P[sharedInS[0]];
    const Point edge = Subtract(a.P[sharedInS[1]], u);
    const Point& thirdOfA = a.P[3 - sharedInS[0] - sharedInS[1]];
    const Point& thirdOfB = b.P[3 - sharedInT[0] - sharedInT[1]];
    return Dot(Cross(edge, Subtract(thirdOfA, u)), Cross(edge, Subtract(thirdOfB, u))) > 0;
  }
  if (common == 2)
  {
    return false; // two planes through one line meet along it only
  }
  const auto oneSide = [tolerance](std::initializer_list<double> distances)
  {
    const int side = Side(*distances.begin(), tolerance);
    return side != 0 && std::all_of(distances.begin(),
                          distances.end(),
                          [&](double d) { return Side(d, tolerance) == side; });
  };
  if (common == 1)
  {
    // The common vertex is in both planes: the rest must reach the other plane.
    if (oneSide({ toA[b1], toA[b2] }) || oneSide({ toB[a1], toB[a2] }))
    {
      return false;
    }
    return SegmentMeetsFace(a.P[a1], a.P[a2], toB[a1], toB[a2], b, tolerance) ||
           SegmentMeetsFace(b.P[b1], b.P[b2], toA[b1], toA[b2], a, tolerance);
  }
  if (oneSide({ toA[0], toA[1], toA[2] }) || oneSide({ toB[0], toB[1], toB[2] }))
  {
    return false;
  }
  for (int k = 0; k < 3; ++k)
  {
    const int next = (k + 1) % 3;
    if (SegmentMeetsFace(a.P[k], a.P[next], toB[k], toB[next], b, tolerance) ||
        SegmentMeetsFace(b.P[k], b.P[next], toA[k], toA[next], a, tolerance))
    {
      return true;
    }
  }
  return false;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshSelfIntersection::Result vtkRemeshSelfIntersection::Execute(
  const std::vector<double>& points,
  const std::vector<vtkIdType>& triangles) const
{
  Surface surface;
  surface.Points.resize(points.size() / 3);
  for (std::size_t i = 0; i < surface.Points.size(); ++i)
  {
    surface.Points[i] = { points[3 * i], points[3 * i + 1], points[3 * i + 2] };
  }
  surface.Triangles.resize(triangles.size() / 3);
  for (std::size_t t = 0; t < surface.Triangles.size(); ++t)
  {
    surface.Triangles[t] = { triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2] };
  }
  Result result;
  const vtkIdType numberOfTriangles = static_cast<vtkIdType>(surface.Triangles.size());
  result.Triangles = numberOfTriangles;
  std::vector<char> degenerate(numberOfTriangles);
  vtkRemeshTriangleGrid::For(this->Serial,
    numberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        degenerate[t] = IsDegenerate(surface, surface.Triangles[t]);
      }
    });
  result.Degenerate = std::count(degenerate.begin(), degenerate.end(), 1);

  // Boxes grow by a hair of the whole size so that touching triangles stay candidates.
  double size = 0;
  if (!surface.Points.empty())
  {
    Point low = surface.Points[0], high = surface.Points[0];
    for (const Point& x : surface.Points)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        low[axis] = std::min(low[axis], x[axis]);
        high[axis] = std::max(high[axis], x[axis]);
      }
    }
    size = Length(Subtract(high, low));
  }
  const double slack = 1e-9 * size;
  vtkRemeshTriangleGrid grid;
  grid.Serial = this->Serial;
  grid.Build(points, triangles, degenerate, slack);
  const std::vector<Box>& boxes = grid.Boxes;
  result.GridCells = static_cast<vtkIdType>(grid.CellOffsets.size()) - 1;
  result.CellEntries = static_cast<vtkIdType>(grid.CellTriangles.size());

  struct Found
  {
    vtkIdType Pairs = 0;
    std::vector<std::pair<vtkIdType, vtkIdType>> Examples;
    std::vector<vtkIdType> Candidates;
  };
  auto scan = [&](Found& local, vtkIdType begin, vtkIdType end)
  {
    for (vtkIdType s = begin; s < end; ++s)
    {
      local.Candidates.clear();
      for (vtkIdType k = grid.TriangleCellOffsets[s]; k < grid.TriangleCellOffsets[s + 1]; ++k)
      {
        const vtkIdType cell = grid.TriangleCells[k];
        const auto first = grid.CellTriangles.begin() + grid.CellOffsets[cell];
        const auto last = grid.CellTriangles.begin() + grid.CellOffsets[cell + 1];
        local.Candidates.insert(local.Candidates.end(), std::upper_bound(first, last, s), last);
      }
      std::sort(local.Candidates.begin(), local.Candidates.end());
      local.Candidates.erase(
        std::unique(local.Candidates.begin(), local.Candidates.end()), local.Candidates.end());
      if (local.Candidates.empty())
      {
        continue;
      }
      const Face faceOfS = FaceOf(surface, surface.Triangles[s]);
      for (vtkIdType t : local.Candidates)
      {
        if (BoxesOverlap(boxes[s], boxes[t]) && PairIntersects(faceOfS,
                                                  surface.Triangles[s],
                                                  FaceOf(surface, surface.Triangles[t]),
                                                  surface.Triangles[t]))
        {
          ++local.Pairs;
          // Keep the smallest pairs (threads take chunks in any order).
          const std::pair<vtkIdType, vtkIdType> pair(s, t);
          if (this->KeepAllPairs)
          {
            local.Examples.push_back(pair);
            continue;
          }
          local.Examples.insert(
            std::upper_bound(local.Examples.begin(), local.Examples.end(), pair), pair);
          if (local.Examples.size() > this->MaximumExamples)
          {
            local.Examples.pop_back();
          }
        }
      }
    }
  };
  auto add = [&](const Found& local)
  {
    result.Pairs += local.Pairs;
    result.Examples.insert(result.Examples.end(), local.Examples.begin(), local.Examples.end());
  };
  if (this->Serial)
  {
    Found all;
    scan(all, 0, numberOfTriangles);
    add(all);
  }
  else
  {
    vtkSMPThreadLocal<Found> found;
    vtkSMPTools::For(0,
      numberOfTriangles,
      [&](vtkIdType begin, vtkIdType end) { scan(found.Local(), begin, end); });
    for (const Found& local : found)
    {
      add(local);
    }
  }
  std::sort(result.Examples.begin(), result.Examples.end());
  if (!this->KeepAllPairs && result.Examples.size() > this->MaximumExamples)
  {
    result.Examples.resize(this->MaximumExamples);
  }
  return result;
}
