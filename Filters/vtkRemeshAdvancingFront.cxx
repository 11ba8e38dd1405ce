// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * The advancing front on a discrete surface (Löhner 1996, §3-4; steps F4-F14).
 *
 * Terms: a side is a directed front edge (a, b) with the region still to mesh
 * on its left, seen from the side the host normal points to; front points are
 * the points of live sides. Sides live in a min-heap on their length plus a
 * penalty per failure, so failed sides wait until the rest has advanced.
 *
 * One step (side a -> b, length L, midpoint m):
 *   F5  host face of m on the patch (walk from a's host face) and its normal n;
 *       frame t = (b - a) / L, d = n x t, so the new point goes along +d;
 *   F6  desired size h(m), radius r = clamp(h, 0.55 L, 2 L), ideal point
 *       p = m + d sqrt(r^2 - L^2 / 4), projected onto the patch;
 *   F7  candidates: front points within 1.5-3 r of p that lie on the left of
 *       the side, whose normal is within the angle of visibility of n (§4.3,
 *       vtkRemeshVisibility: 70 degrees, up to 75 where the surface curves
 *       by more over the search's reach, 85 on the relaxed tries; a line
 *       point, with a normal per side: unless every host face touching it
 *       turns more than 120 degrees from n, as across a thin part's sharp
 *       edge) and that are near the tangent plane; the close ones before
 *       the new point;
 *   F8  a candidate c is accepted if the triangle (a, b, c) faces along n, has
 *       angles within the current bounds (the new point on a line side
 *       shorter than 0.57 r, whose ideal apex is below 33 degrees, down
 *       to 0.9 of that apex), its new sides cross no front side and
 *       it holds no front point, and no new side passes within 2% of its
 *       length of a front point joined to both its ends (a chord past the
 *       middle of a short stretch of front), all in 2D in the frame (t, d);
 *       a new point must also keep 0.5 r from front points and 0.3 r
 *       from front sides; the triangle must lie near the host and face
 *       along its normal at its centroid, and overlap no triangle already
 *       made (a front that slipped past an unseen one round a tight bend
 *       must not mesh a region twice),
 *       nor use an edge that a patch meshed before has inside it;
 *       a side on a line takes the host face on its left (§4.4, eq. 1);
 *   F9  update: a new side that is the reverse of a live one closes both.
 * Failing sides retry with wider bounds (angles 30, 20, 12, 6, 2 degrees and a
 * larger search). What is left when the heap is empty is split into loops;
 * loops of up to 12 sides are closed by ear clipping in their own tangent
 * plane (best ear first), the triangles around the others are removed and the
 * front advances again, over a wider region each round (6 rounds; the region
 * of round k at ReopenScales[k] times the size, graded back); the last
 * round clips every loop, and a loop that no clean set of ears closes is
 * split at the points it passes twice, each part closed as a fan round a
 * new point at its centre where every triangle faces along the surface
 * (FanFromCentre). A front gives up when it has made ten times the
 * triangles its area asks for, or when its checks have looked at 200 front
 * points and sides per triangle it may make (fewer than 7 on the hardest
 * patches of the shared data; lines crowded far below the size, as at a
 * parametric surface's pinched end, would take hours).
 */
#include "vtkRemeshAdvancingFront.h"

#include "vtkMath.h"
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshSizingField.h"
#include "vtkRemeshVector.h"
#include "vtkRemeshVisibility.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <queue>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace
{
constexpr int Levels = 5;
const double LevelAngle[Levels] = { 1.0, 0.66, 0.4, 0.2, 0.066 }; // x MinimumAngle
const double LevelMaxAngle[Levels] = { 120.0, 140.0, 155.0, 168.0, 176.0 };
const double LevelSearch[Levels] = { 1.5, 2.0, 2.5, 3.0, 3.5 };
const double LevelMaxSide[Levels] = { 1.5, 1.8, 2.2, 2.6, 3.0 }; // x max(r, L)
// Degrees: the smallest angle of a fan that closes a last hole, the first
// try's last-level bound at the default MinimumAngle (with the retries'
// lower bounds, a noisy sphere kept 1.7 degree slivers from fans).
constexpr double FanSmallestAngle = 2.0;

using Vec = vtkRemeshVector;

struct P2
{
  double x, y;
};

//------------------------------------------------------------------------------
double Orient(const P2& a, const P2& b, const P2& c)
{
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

//------------------------------------------------------------------------------
// Proper intersection of segments pq and rs (shared endpoints do not count).
bool SegmentsCross(const P2& p, const P2& q, const P2& r, const P2& s, double eps)
{
  const double d1 = Orient(p, q, r), d2 = Orient(p, q, s);
  const double d3 = Orient(r, s, p), d4 = Orient(r, s, q);
  return ((d1 > eps && d2 < -eps) || (d1 < -eps && d2 > eps)) &&
         ((d3 > eps && d4 < -eps) || (d3 < -eps && d4 > eps));
}

//------------------------------------------------------------------------------
double SegmentDistance(const P2& p, const P2& a, const P2& b)
{
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

//------------------------------------------------------------------------------
// Smallest and largest angle (degrees) of a 3D triangle.
void Angles(const Vec& a, const Vec& b, const Vec& c, double& smallest, double& largest)
{
  const Vec corners[3] = { a, b, c };
  smallest = 180.0;
  largest = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    const Vec u = corners[(k + 1) % 3] - corners[k];
    const Vec v = corners[(k + 2) % 3] - corners[k];
    const double nu = u.Norm(), nv = v.Norm();
    double angle = 0.0;
    if (nu > 0.0 && nv > 0.0)
    {
      angle = vtkMath::DegreesFromRadians(std::atan2(u.Cross(v).Norm(), u.Dot(v)));
    }
    smallest = std::min(smallest, angle);
    largest = std::max(largest, angle);
  }
}

//------------------------------------------------------------------------------
class Front
{
public:
  Front(vtkRemeshHostLocator& locator,
    const vtkRemeshSizingField& size,
    vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    vtkRemeshAdvancingFront::Counts& counts,
    const vtkRemeshAdvancingFront& options)
    : Locator(locator)
    , Size(size)
    , Points(points)
    , Triangles(triangles)
    , Stats(counts)
    , Options(options)
    , FirstTriangle(triangles.size() / 3)
    , FirstNewPoint(points.GetNumberOfPoints())
  {
    // Cells of two sizes: a search box of a few sizes visits a few cells.
    this->Cell = std::max(2.0 * size.LargestSize(), 1e-300);
    for (int level = 0; level < Levels; ++level)
    {
      this->CosSmallest[level] =
        std::cos(vtkMath::RadiansFromDegrees(options.MinimumAngle * LevelAngle[level]));
      this->CosLargest[level] = std::cos(vtkMath::RadiansFromDegrees(LevelMaxAngle[level]));
    }
  }

  /// The patch's bounding box and about how many triangles it will take:
  /// the grid is dense over the box when that is not much larger.
  void SetBounds(const double low[3], const double high[3], double triangles)
  {
    this->ExpectedTriangles = triangles;
    std::int64_t lo[3], hi[3];
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = this->CellIndex(low[c]) - 1; // a cell of slack for rounding
      hi[c] = this->CellIndex(high[c]) + 1;
    }
    this->Grid.SetDenseRange(
      lo, hi, static_cast<std::size_t>(std::min(4.0e6, 4096.0 + 8.0 * triangles)));
  }
  bool Seed();
  void AddSide(vtkIdType a, vtkIdType b, bool initial = false);
  void MeshEdge(vtkIdType p, vtkIdType q);
  void UnmeshEdge(vtkIdType p, vtkIdType q);
  bool Advance(vtkIdType maximumTriangles);
  bool Reopen(double radius, double scale, const std::vector<int>* centres = nullptr);
  std::string CloseHoles(std::size_t largest);
  /// Writes the patch's triangles and the live sides (legacy VTK, ASCII).
  void Dump(const std::string& path) const;
  std::size_t FirstTriangle; ///< where this patch's triangles start
  double ExpectedTriangles = 0.0; ///< from the patch's area, for Options.Progress
  /// Front points and sides looked at by the candidate checks so far, and
  /// how many the front may look at before it gives up (a patch whose lines
  /// crowd together far below the size would take hours, not fail).
  double Work = 0.0;
  double WorkLimit = VTK_DOUBLE_MAX;
  bool OutOfWork = false;
  bool Aborted = false;           ///< Options.Progress asked to stop
  /// Initial sides given up with a dangling line (global point ids).
  std::vector<std::array<vtkIdType, 2>> Dropped;
  std::size_t LiveSides() const { return this->LiveCount; }
  /// Triangles of this patch turned over: facing against the host under
  /// their centroid and against the smooth normal at each of their points
  /// that is not on a line (a line point's normal may be the other side's).
  /// The front checks every triangle it makes; a hole closed round a fold of
  /// the front gives ears turned over. (The centroid alone is not enough:
  /// near a thin part's sharp edge it may project onto the other side.)
  vtkIdType CountTurnedTriangles(std::vector<int>* corners = nullptr)
  {
    vtkIdType turned = 0;
    for (std::size_t t = this->FirstTriangle; t < this->Triangles.size() / 3; ++t)
    {
      const vtkIdType* ids = this->Triangles.data() + 3 * t;
      const Vec x0(this->Points.GetPoint(ids[0])), x1(this->Points.GetPoint(ids[1])),
        x2(this->Points.GetPoint(ids[2]));
      const Vec normal = (x1 - x0).Cross(x2 - x0).Unit();
      // Where to start the walk: an off-line point's face if there is one.
      bool against = true;
      int hint = -1;
      for (int k = 0; k < 3 && against; ++k)
      {
        const int local = this->FindLocal(ids[k]);
        if (local < 0)
        {
          continue;
        }
        if (!this->Locals[local].OnLine)
        {
          against = this->Locals[local].Normal.Dot(normal) < -0.5;
          hint = local;
        }
        else if (hint < 0)
        {
          hint = local;
        }
      }
      if (!against || hint < 0)
      {
        continue;
      }
      const Vec centroid = (x0 + x1 + x2) * (1.0 / 3.0);
      const vtkRemeshHostPoint under = this->Locator.Project(&centroid.x, this->Locals[hint].Face);
      Vec hostNormal;
      this->Locator.Normal(under.Face, under.Bary, &hostNormal.x);
      if (normal.Dot(hostNormal) < -0.5)
      {
        ++turned;
        for (int k = 0; k < 3 && corners; ++k)
        {
          const int local = this->FindLocal(ids[k]);
          if (local >= 0)
          {
            corners->push_back(local);
          }
        }
      }
    }
    return turned;
  }
  /// The points (local ids) of the loops closed as fans (FanFromCentre):
  /// where a closed front then fails its check, the front was stuck there.
  std::vector<int> FannedPoints;
  /// Appends the line points among `locals` (local ids), as global ids.
  void AppendLinePoints(const std::vector<int>& locals, std::vector<vtkIdType>& out) const
  {
    for (int p : locals)
    {
      if (p >= 0 && this->Locals[p].OnLine)
      {
        out.push_back(this->Locals[p].Global);
      }
    }
  }
  /// Appends the points of the live sides that are not interior points.
  void AppendStuckLinePoints(std::vector<vtkIdType>& out) const
  {
    std::vector<int> ends;
    for (int id : this->LiveSideIds())
    {
      ends.push_back(this->Sides[id].A);
      ends.push_back(this->Sides[id].B);
    }
    this->AppendLinePoints(ends, out);
  }

private:
  struct Side
  {
    int A, B; // local point ids
    bool Alive;
    int Failures;
    double Priority;
    int NextOut; // the next live side out of A, or -1
  };
  struct Local
  {
    vtkIdType Global;
    Vec X;
    Vec Normal;
    vtkIdType Face; // host face on this patch
    int Degree;     // live sides at this point
    bool OnLine;    // a corner or line point (its normal is ambiguous)
    int FirstOut;   // a live side (this, b), or -1; the others follow by NextOut
  };
  struct Candidate
  {
    int Point; // local id, or -1 for the new point
    double Distance;
  };

  int LocalOf(vtkIdType global, const vtkRemeshHostPoint* where = nullptr);
  int FindLocal(vtkIdType global) const
  {
    if (global >= this->FirstNewPoint)
    {
      const std::size_t slot = static_cast<std::size_t>(global - this->FirstNewPoint);
      return slot < this->NewLocals.size() ? this->NewLocals[slot] : -1;
    }
    auto it = this->BoundaryLocals.find(global);
    return it != this->BoundaryLocals.end() ? it->second : -1;
  }
  /// The live side (a, b), or -1.
  int FindSide(int a, int b) const
  {
    for (int id = this->Locals[a].FirstOut; id >= 0; id = this->Sides[id].NextOut)
    {
      if (this->Sides[id].B == b)
      {
        return id;
      }
    }
    return -1;
  }
  /// True if a live side joins local points a and b, either way.
  bool Joined(int a, int b) const { return this->FindSide(a, b) >= 0 || this->FindSide(b, a) >= 0; }
  /// The live sides in the order they were made.
  std::vector<int> LiveSideIds() const
  {
    std::vector<int> ids;
    ids.reserve(this->LiveCount);
    for (std::size_t id = 0; id < this->Sides.size(); ++id)
    {
      if (this->Sides[id].Alive)
      {
        ids.push_back(static_cast<int>(id));
      }
    }
    return ids;
  }
  bool IsLinePoint(vtkIdType global) const
  {
    return this->Points.Kind[global] != vtkRemeshPointKind::Interior;
  }
  int NewPoint(const vtkRemeshHostPoint& where);
  std::int64_t CellIndex(double coordinate) const
  {
    return static_cast<std::int64_t>(std::floor(coordinate / this->Cell));
  }
  void GatherPoints(const Vec& ideal, double pad, double search);
  template<typename Visit>
  void VisitNear(const Vec& low, const Vec& high, double margin, Visit&& visit);
  bool TrySide(int side);
  /// False for a triangle of three line points that lies along another
  /// patch rather than its own: the projection of its centroid onto this
  /// patch ends on the patch's boundary, next to a face of another patch
  /// less than half as far (a chord across a strip of another patch between
  /// two of this patch's lines, as across the edge of a thin wall); and,
  /// with Options.RejectTurnedLineTriangles, for one whose normal turns by
  /// more than 78 degrees from the host's there (turned over: a fold).
  bool OnOwnSurface(int a, int b, int c, vtkIdType hint);
  bool Valid(int a,
    int b,
    int c,
    const Vec& cx,
    const Vec& n,
    const Vec& t,
    const Vec& d,
    const Vec& m,
    double r,
    int level,
    int side);
  void Accept(int side, int c);
  void Push(int side);
  void KillSide(int side);
  std::uint64_t Key(int a, int b) const
  {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
           static_cast<std::uint32_t>(b);
  }

  vtkRemeshHostLocator& Locator;
  const vtkRemeshSizingField& Size;
  vtkRemeshMeshPoints& Points;
  std::vector<vtkIdType>& Triangles;
  vtkRemeshAdvancingFront::Counts& Stats;
  const vtkRemeshAdvancingFront& Options;
  double Cell;
  double CosSmallest[Levels]; ///< cosine of the smallest angle allowed per level
  double CosLargest[Levels];  ///< cosine of the largest angle allowed per level
  double LongestSide = 0.0;   ///< of all sides ever filed (sides are filed by midpoint)
  double CosVisible = 0.0;    ///< of the current side's angle of visibility (TrySide)
  /// A region a reopening remeshes at another size: Scale times the
  /// field's within Inner of one of Centres, graded back to the field's at
  /// Outer.
  struct Rescaled
  {
    std::vector<Vec> Centres;
    double Inner = 0.0;
    double Outer = 0.0;
    double Scale = 1.0;
  };
  std::vector<Rescaled> RescaledRegions; ///< the last that holds a point wins
  /// The desired size at x: the field's, unless a reopening rescaled it there.
  double SizeAt(const Vec& x) const
  {
    const double size = this->Size.Size(&x.x);
    for (auto region = this->RescaledRegions.rbegin(); region != this->RescaledRegions.rend();
         ++region)
    {
      double nearest2 = VTK_DOUBLE_MAX;
      for (const Vec& c : region->Centres)
      {
        nearest2 = std::min(nearest2, (x - c).Dot(x - c));
      }
      if (nearest2 < region->Outer * region->Outer)
      {
        const double d = std::sqrt(nearest2);
        const double w =
          d <= region->Inner ? 1.0 : (region->Outer - d) / (region->Outer - region->Inner);
        // Within the field's bounds, as the whole-patch retries' sizes are.
        return std::min(this->Size.MaximumSize,
          std::max(this->Size.MinimumSize, size * (1.0 + (region->Scale - 1.0) * w)));
      }
    }
    return size;
  }

  std::vector<Local> Locals;
  // Global -> local point: the points this front makes are numbered on from
  // FirstNewPoint, so a vector finds them; the boundary points, a few per
  // patch, go through a map. (Looked up twice per side the front touches.)
  vtkIdType FirstNewPoint;
  std::vector<int> NewLocals;
  std::unordered_map<vtkIdType, int> BoundaryLocals;
  // Live sides are listed per point (FirstOut, NextOut): a point has one or
  // two of them, so finding (a, b) is a short walk instead of a hash lookup.
  std::vector<Side> Sides;
  std::size_t LiveCount = 0;
  struct GridCell
  {
    std::vector<int> Sides;           // by midpoint
    std::vector<int> Points;          // by position
    std::vector<vtkIdType> Triangles; // by centroid (this patch's triangles)
  };
  /// Cells by index (i, j, k). Inside the patch's bounding box, when that
  /// holds few enough cells, a dense array finds them: a gather visits a box
  /// of about a hundred cells per side, most of them empty, and a hash probe
  /// per cell was a fifth of the front. Elsewhere (or for a box too large),
  /// open addressing with linear probing on a packed key.
  class CellTable
  {
  public:
    std::vector<GridCell> Cells;
    /// Dense cells for indices low..high (inclusive) if there are at most `limit`.
    void SetDenseRange(const std::int64_t low[3], const std::int64_t high[3], std::size_t limit)
    {
      double cells = 1.0;
      for (int c = 0; c < 3; ++c)
      {
        cells *= static_cast<double>(high[c] - low[c] + 1);
      }
      if (!(cells <= static_cast<double>(limit)) || !this->Cells.empty())
      {
        return;
      }
      for (int c = 0; c < 3; ++c)
      {
        this->Low[c] = low[c];
        this->Size[c] = high[c] - low[c] + 1;
      }
      this->Dense.assign(static_cast<std::size_t>(cells), -1);
    }
    GridCell& At(std::int64_t i, std::int64_t j, std::int64_t k)
    {
      int* index = this->DenseSlot(i, j, k);
      if (!index)
      {
        index = &this->HashSlot(Key(i, j, k));
      }
      if (*index < 0)
      {
        *index = static_cast<int>(this->Cells.size());
        this->Cells.emplace_back();
      }
      return this->Cells[*index];
    }
    GridCell* Find(std::int64_t i, std::int64_t j, std::int64_t k)
    {
      if (const int* index = this->DenseSlot(i, j, k))
      {
        return *index >= 0 ? &this->Cells[*index] : nullptr;
      }
      if (this->HashCount == 0)
      {
        return nullptr;
      }
      const std::uint64_t key = Key(i, j, k);
      for (std::size_t slot = this->Slot(key); this->Index[slot] >= 0;
           slot = (slot + 1) & (this->Keys.size() - 1))
      {
        if (this->Keys[slot] == key)
        {
          return &this->Cells[this->Index[slot]];
        }
      }
      return nullptr;
    }

    /// Calls visit(cell) for each cell that exists in the box of indices
    /// low..high, in (i, j, k) order.
    template<typename Visit>
    void ForEach(const std::int64_t low[3], const std::int64_t high[3], Visit&& visit)
    {
      if (this->HashCount > 0 || this->Dense.empty())
      {
        for (std::int64_t i = low[0]; i <= high[0]; ++i)
        {
          for (std::int64_t j = low[1]; j <= high[1]; ++j)
          {
            for (std::int64_t k = low[2]; k <= high[2]; ++k)
            {
              if (GridCell* cell = this->Find(i, j, k))
              {
                visit(*cell);
              }
            }
          }
        }
        return;
      }
      // Every cell is in the dense part: the box clipped to it, row by row.
      std::int64_t lo[3], hi[3];
      for (int c = 0; c < 3; ++c)
      {
        lo[c] = std::max(low[c], this->Low[c]) - this->Low[c];
        hi[c] = std::min(high[c], this->Low[c] + this->Size[c] - 1) - this->Low[c];
        if (lo[c] > hi[c])
        {
          return;
        }
      }
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      {
        for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
        {
          const int* row =
            this->Dense.data() + static_cast<std::size_t>((i * this->Size[1] + j) * this->Size[2]);
          for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
          {
            if (row[k] >= 0)
            {
              visit(this->Cells[row[k]]);
            }
          }
        }
      }
    }

  private:
    std::vector<int> Dense; // into Cells, -1 for an empty cell
    std::int64_t Low[3] = { 0, 0, 0 };
    std::int64_t Size[3] = { 0, 0, 0 };
    std::vector<std::uint64_t> Keys;
    std::vector<int> Index; // into Cells, -1 for an empty slot
    std::size_t HashCount = 0;
    int Shift = 64;
    static std::uint64_t Key(std::int64_t i, std::int64_t j, std::int64_t k)
    {
      const std::uint64_t mask = (1u << 21) - 1;
      return ((static_cast<std::uint64_t>(i) & mask) << 42) |
             ((static_cast<std::uint64_t>(j) & mask) << 21) |
             (static_cast<std::uint64_t>(k) & mask);
    }
    int* DenseSlot(std::int64_t i, std::int64_t j, std::int64_t k)
    {
      i -= this->Low[0];
      j -= this->Low[1];
      k -= this->Low[2];
      if (i < 0 || j < 0 || k < 0 || i >= this->Size[0] || j >= this->Size[1] || k >= this->Size[2])
      {
        return nullptr;
      }
      return &this->Dense[static_cast<std::size_t>((i * this->Size[1] + j) * this->Size[2] + k)];
    }
    /// The slot of `key` in the hash part, made (holding -1) if it is new.
    int& HashSlot(std::uint64_t key)
    {
      if (2 * (this->HashCount + 1) > this->Keys.size())
      {
        this->Grow();
      }
      std::size_t slot = this->Slot(key);
      while (this->Index[slot] >= 0)
      {
        if (this->Keys[slot] == key)
        {
          return this->Index[slot];
        }
        slot = (slot + 1) & (this->Keys.size() - 1);
      }
      // Index[slot] stays -1 until the caller stores the new cell there; it
      // does so before the next call.
      this->Keys[slot] = key;
      ++this->HashCount;
      return this->Index[slot];
    }
    std::size_t Slot(std::uint64_t key) const
    {
      return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> this->Shift);
    }
    void Grow()
    {
      const std::size_t size = std::max<std::size_t>(64, 2 * this->Keys.size());
      std::vector<std::uint64_t> keys(this->Keys);
      std::vector<int> index(this->Index);
      this->Keys.assign(size, 0);
      this->Index.assign(size, -1);
      this->Shift = 64;
      for (std::size_t n = size; n > 1; n >>= 1)
      {
        --this->Shift;
      }
      for (std::size_t i = 0; i < keys.size(); ++i)
      {
        if (index[i] >= 0)
        {
          std::size_t slot = this->Slot(keys[i]);
          while (this->Index[slot] >= 0)
          {
            slot = (slot + 1) & (size - 1);
          }
          this->Keys[slot] = keys[i];
          this->Index[slot] = index[i];
        }
      }
    }
  };
  CellTable Grid;
  GridCell& CellAt(const Vec& x)
  {
    return this->Grid.At(this->CellIndex(x.x), this->CellIndex(x.y), this->CellIndex(x.z));
  }
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> Heap;
  std::vector<int> ScratchSides, ScratchPoints;
  std::vector<Candidate> Candidates;
  // Front items and triangles around the side being tried (one gather per
  // side; each candidate picks from these what is near its triangle).
  std::vector<int> NearPoints;
  // The cells around the side being tried (or all of them): its candidate
  // triangles are checked against what lies there, each asking the grid for
  // its own smaller box (a flat list of everything near the side made each
  // candidate scan several times more items than its box holds).
  bool NearAll = false;
  std::int64_t NearFirst[3], NearLast[3];
  /// Largest distance, along an axis, from a triangle's centroid (its grid
  /// position) to a corner: how far to look for triangles that reach a box.
  double TriangleReach = 0.0;
  /// Directed edges of this patch's triangles: a new triangle may not repeat
  /// one (that would stack two triangles on one side of an edge).
  vtkRemeshEdgeSet UsedEdges;
  /// Undirected edges of the patch's lines (its initial sides).
  vtkRemeshEdgeSet LineEdges;
  bool IsLineEdge(vtkIdType p, vtkIdType q) const
  {
    return this->LineEdges.Contains(vtkRemeshEdgeSet::UndirectedKey(p, q));
  }
  /// The initial sides (directed): a triangle of this patch runs along a
  /// line edge only the way one of them does (with the patch on its left).
  vtkRemeshEdgeSet LineSides;
  /// True if a triangle with the edge p -> q would lie across its line, on
  /// the side where this patch is not (a line that bounds the patch once).
  bool AcrossLine(vtkIdType p, vtkIdType q) const
  {
    return this->IsLineEdge(p, q) && !this->LineSides.Contains(EdgeKey(p, q));
  }

public:
  static std::uint64_t EdgeKey(vtkIdType a, vtkIdType b)
  {
    return (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint64_t>(b);
  }
  void AddTriangle(vtkIdType a, vtkIdType b, vtkIdType c)
  {
    this->FileTriangle(static_cast<vtkIdType>(this->Triangles.size() / 3), a, b, c);
    this->Triangles.insert(this->Triangles.end(), { a, b, c });
    this->UsedEdges.Insert(EdgeKey(a, b));
    this->UsedEdges.Insert(EdgeKey(b, c));
    this->UsedEdges.Insert(EdgeKey(c, a));
    ++this->Stats.Triangles;
  }
  bool Used(vtkIdType a, vtkIdType b) const { return this->UsedEdges.Contains(EdgeKey(a, b)); }
  /// True if edge b-c or c-a (local ids) is an inner edge of a patch meshed
  /// before (Options.TakenEdges).
  bool Taken(int b, int c, int a) const
  {
    const vtkIdType gb = this->Locals[b].Global, gc = this->Locals[c].Global,
                    ga = this->Locals[a].Global;
    return this->TakenEdge(gb, gc) || this->TakenEdge(gc, ga);
  }
  /// True if the edge of global points p, q is an inner edge of a patch
  /// meshed before, or an edge of a line that does not bound this patch.
  bool TakenEdge(vtkIdType p, vtkIdType q) const
  {
    const std::uint64_t key = vtkRemeshEdgeSet::UndirectedKey(p, q);
    const vtkRemeshEdgeSet* taken = this->Options.TakenEdges;
    const vtkRemeshEdgeSet* lines = this->Options.LineEdges;
    const vtkRemeshEdgeSet* own = this->Options.PatchLineEdges;
    return (taken && taken->Contains(key)) ||
      (lines && own && lines->Contains(key) && !own->Contains(key));
  }
  void FileTriangle(vtkIdType t, vtkIdType a, vtkIdType b, vtkIdType c)
  {
    this->SetShape(t, a, b, c);
    this->CellAt(this->Shapes[t - this->FirstTriangle].Centroid).Triangles.push_back(t);
  }
  /// What OverlapsMesh() asks of a triangle made here before it looks at its
  /// points, kept per triangle (points do not move during the front): it was
  /// recomputed for every near triangle of every candidate.
  struct Shape
  {
    Vec Low, High; // bounding box
    Vec Normal;    // unit
    Vec Centroid;
  };
  std::vector<Shape> Shapes; ///< per triangle of this patch, from FirstTriangle
  void SetShape(vtkIdType t, vtkIdType a, vtkIdType b, vtkIdType c)
  {
    const std::size_t slot = static_cast<std::size_t>(t) - this->FirstTriangle;
    if (slot >= this->Shapes.size())
    {
      this->Shapes.resize(slot + 1);
    }
    const Vec p(this->Points.GetPoint(a)), q(this->Points.GetPoint(b)), w(this->Points.GetPoint(c));
    Shape& shape = this->Shapes[slot];
    shape.Low =
      Vec(std::min({ p.x, q.x, w.x }), std::min({ p.y, q.y, w.y }), std::min({ p.z, q.z, w.z }));
    shape.High =
      Vec(std::max({ p.x, q.x, w.x }), std::max({ p.y, q.y, w.y }), std::max({ p.z, q.z, w.z }));
    shape.Normal = (q - p).Cross(w - p).Unit();
    shape.Centroid = (p + q + w) * (1.0 / 3.0);
    this->TriangleReach = std::max({ this->TriangleReach,
      shape.High.x - shape.Centroid.x,
      shape.High.y - shape.Centroid.y,
      shape.High.z - shape.Centroid.z,
      shape.Centroid.x - shape.Low.x,
      shape.Centroid.y - shape.Low.y,
      shape.Centroid.z - shape.Low.z });
  }
  bool OverlapsMesh(const Vec& ax, const Vec& bx, const Vec& cx, double r);
  bool InsertNeedle(int p, int q);
  bool FanFromCentre(const std::vector<int>& loop, const std::vector<Vec>& normals);
  bool EnclosesNothing(const std::vector<int>& loopSides) const
  {
    // Every side of the loop has its reverse in the loop too.
    std::unordered_set<std::uint64_t> directed;
    for (int side : loopSides)
    {
      directed.insert(this->Key(this->Sides[side].A, this->Sides[side].B));
    }
    for (int side : loopSides)
    {
      if (!directed.count(this->Key(this->Sides[side].B, this->Sides[side].A)))
      {
        return false;
      }
    }
    return !loopSides.empty();
  }
  void DropStaleSides();
  /// Removes from a closed loop (points, and the sides that leave them) every
  /// spike: a side x -> b followed by b -> x where b has no other live side.
  /// The removed sides go to `spikes`.
  void PruneSpikes(std::vector<int>& loop,
    std::vector<int>& loopSides,
    std::vector<int>& spikes) const
  {
    bool found = true;
    while (found && loopSides.size() > 3)
    {
      found = false;
      const std::size_t count = loopSides.size();
      for (std::size_t i = 0; i < count; ++i)
      {
        const std::size_t j = (i + 1) % count;
        const Side& out = this->Sides[loopSides[i]];
        const Side& back = this->Sides[loopSides[j]];
        if (out.A != back.B || out.B != back.A || this->Locals[out.B].Degree != 2)
        {
          continue;
        }
        spikes.push_back(loopSides[i]);
        spikes.push_back(loopSides[j]);
        // loop[k] is where loopSides[k] starts: x at i, the tip b at j (x
        // goes on at j + 1).
        for (const std::size_t k : { std::max(i, j), std::min(i, j) })
        {
          loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(k));
          loopSides.erase(loopSides.begin() + static_cast<std::ptrdiff_t>(k));
        }
        found = true;
        break;
      }
    }
  }
  /// The smooth normal of the host under the midpoint of a side (F5's).
  Vec SideNormal(int side)
  {
    const Local& pa = this->Locals[this->Sides[side].A];
    const Local& pb = this->Locals[this->Sides[side].B];
    const vtkRemeshHostPoint mid =
      this->SideHost(pa, pb, (pa.X + pb.X) * 0.5, (pb.X - pa.X).Unit());
    Vec n;
    this->Locator.Normal(mid.Face, mid.Bary, &n.x);
    return n;
  }
  /// F5: the host point under the midpoint m of side pa -> pb (unit
  /// direction t), on this patch. A side along a line takes the host face on
  /// its left (§4.4); any other walks from the host face of its end inside
  /// the patch: a line point's face may lie on the other side of its line
  /// (of a thin part's sharp edge), where the walk would stay.
  vtkRemeshHostPoint SideHost(const Local& pa, const Local& pb, const Vec& m, const Vec& t)
  {
    return pa.OnLine && pb.OnLine ? this->Locator.ProjectOnLeft(&m.x, pa.Face, &t.x)
                                  : this->Locator.Project(&m.x, pa.OnLine ? pb.Face : pa.Face);
  }
};

//------------------------------------------------------------------------------
void Front::Dump(const std::string& path) const
{
  std::ofstream out(path);
  out.precision(17);
  out << "# vtk DataFile Version 3.0\nadvancing front\nASCII\nDATASET POLYDATA\nPOINTS "
      << this->Points.GetNumberOfPoints() << " double\n";
  for (vtkIdType i = 0; i < this->Points.GetNumberOfPoints(); ++i)
  {
    const double* x = this->Points.GetPoint(i);
    out << x[0] << " " << x[1] << " " << x[2] << "\n";
  }
  // DSR_FRONT_DUMP_NEAR=k: only the triangles with a corner within k grid
  // cells (2 h each) of a live side's point (a large patch's dump stays small).
  const char* nearText = std::getenv("DSR_FRONT_DUMP_NEAR");
  const double reach = nearText ? std::atof(nearText) * this->Cell : VTK_DOUBLE_MAX;
  std::vector<Vec> live;
  for (int id : this->LiveSideIds())
  {
    live.push_back(this->Locals[this->Sides[id].A].X);
  }
  auto near = [&](std::size_t t)
  {
    if (!nearText)
    {
      return true;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Vec x(this->Points.GetPoint(this->Triangles[3 * t + k]));
      for (const Vec& y : live)
      {
        if ((x - y).Norm() <= reach)
        {
          return true;
        }
      }
    }
    return false;
  };
  std::vector<std::size_t> written;
  for (std::size_t t = this->FirstTriangle; t < this->Triangles.size() / 3; ++t)
  {
    if (near(t))
    {
      written.push_back(t);
    }
  }
  out << "POLYGONS " << written.size() << " " << 4 * written.size() << "\n";
  for (std::size_t t : written)
  {
    out << "3 " << this->Triangles[3 * t] << " " << this->Triangles[3 * t + 1] << " "
        << this->Triangles[3 * t + 2] << "\n";
  }
  out << "LINES " << this->LiveCount << " " << 3 * this->LiveCount << "\n";
  for (int id : this->LiveSideIds())
  {
    out << "2 " << this->Locals[this->Sides[id].A].Global << " "
        << this->Locals[this->Sides[id].B].Global << "\n";
  }
}

//------------------------------------------------------------------------------
void Front::GatherPoints(const Vec& ideal, double pad, double search)
{
  // Everything a candidate's checks may look at lies within `pad` of the
  // ideal point, widened by the longest side (sides are filed by midpoint,
  // triangles by centroid): those cells are noted for VisitNear(). The
  // candidates themselves are the live points within `search`.
  this->NearPoints.clear();
  const Vec low = ideal - Vec(pad, pad, pad), high = ideal + Vec(pad, pad, pad);
  const double margin = this->LongestSide;
  const double span = std::max({ high.x - low.x, high.y - low.y, high.z - low.z }) + 2 * margin;
  this->NearAll = !(span < 24.0 * this->Cell);
  if (this->NearAll)
  {
    // A box of more cells than the grid holds: visit what there is.
    for (std::size_t id = 0; id < this->Locals.size(); ++id)
    {
      if (this->Locals[id].Degree > 0)
      {
        this->NearPoints.push_back(static_cast<int>(id));
      }
    }
    return;
  }
  this->NearFirst[0] = this->CellIndex(low.x - margin);
  this->NearFirst[1] = this->CellIndex(low.y - margin);
  this->NearFirst[2] = this->CellIndex(low.z - margin);
  this->NearLast[0] = this->CellIndex(high.x + margin);
  this->NearLast[1] = this->CellIndex(high.y + margin);
  this->NearLast[2] = this->CellIndex(high.z + margin);
  const double reach = search * (1.0 + 1e-9);
  this->VisitNear(ideal - Vec(reach, reach, reach),
    ideal + Vec(reach, reach, reach),
    0.0,
    [&](GridCell& cell)
    {
      for (int id : cell.Points)
      {
        if (this->Locals[id].Degree > 0)
        {
          this->NearPoints.push_back(id);
        }
      }
    });
}

//------------------------------------------------------------------------------
template<typename Visit>
void Front::VisitNear(const Vec& low, const Vec& high, double margin, Visit&& visit)
{
  if (this->NearAll)
  {
    for (auto& cell : this->Grid.Cells)
    {
      visit(cell);
    }
    return;
  }
  const std::int64_t first[3] = { std::max(this->CellIndex(low.x - margin), this->NearFirst[0]),
    std::max(this->CellIndex(low.y - margin), this->NearFirst[1]),
    std::max(this->CellIndex(low.z - margin), this->NearFirst[2]) };
  const std::int64_t last[3] = { std::min(this->CellIndex(high.x + margin), this->NearLast[0]),
    std::min(this->CellIndex(high.y + margin), this->NearLast[1]),
    std::min(this->CellIndex(high.z + margin), this->NearLast[2]) };
  if (first[0] <= last[0] && first[1] <= last[1] && first[2] <= last[2])
  {
    this->Grid.ForEach(first, last, visit);
  }
}

//------------------------------------------------------------------------------
int Front::LocalOf(vtkIdType global, const vtkRemeshHostPoint* where)
{
  const int known = this->FindLocal(global);
  if (known >= 0)
  {
    return known;
  }
  // A boundary point: its host face and normal on this patch's side. A new
  // point comes with its projection onto the patch (no second one).
  const Vec x(this->Points.GetPoint(global));
  const vtkRemeshHostPoint host =
    where ? *where : this->Locator.Project(&x.x, this->Points.HostFace[global]);
  Vec normal;
  this->Locator.Normal(host.Face, host.Bary, &normal.x);
  Local local{ global, x, normal, host.Face, 0, this->IsLinePoint(global), -1 };
  const int id = static_cast<int>(this->Locals.size());
  this->Locals.push_back(local);
  if (global >= this->FirstNewPoint)
  {
    const std::size_t slot = static_cast<std::size_t>(global - this->FirstNewPoint);
    if (slot >= this->NewLocals.size())
    {
      this->NewLocals.resize(slot + 1, -1);
    }
    this->NewLocals[slot] = id;
  }
  else
  {
    this->BoundaryLocals[global] = id;
  }
  this->CellAt(x).Points.push_back(id);
  return id;
}

//------------------------------------------------------------------------------
int Front::NewPoint(const vtkRemeshHostPoint& where)
{
  const vtkIdType global = this->Points.Add(
    where.X, where.Face, where.Bary, vtkRemeshPointKind::Interior, this->Options.Patch);
  ++this->Stats.NewPoints;
  return this->LocalOf(global, &where);
}

//------------------------------------------------------------------------------
void Front::Push(int side)
{
  const Side& s = this->Sides[side];
  this->Heap.emplace(s.Priority, side);
}

//------------------------------------------------------------------------------
void Front::AddSide(vtkIdType ga, vtkIdType gb, bool initial)
{
  const int a = this->LocalOf(ga), b = this->LocalOf(gb);
  if (a == b)
  {
    return;
  }
  if (initial)
  {
    this->LineEdges.Insert(vtkRemeshEdgeSet::UndirectedKey(ga, gb));
    this->LineSides.Insert(EdgeKey(ga, gb));
  }
  if (this->FindSide(a, b) >= 0)
  {
    return; // the same side twice: keep one
  }
  const double length = (this->Locals[b].X - this->Locals[a].X).Norm();
  const int id = static_cast<int>(this->Sides.size());
  this->Sides.push_back({ a, b, true, 0, length, this->Locals[a].FirstOut });
  this->Locals[a].FirstOut = id;
  ++this->LiveCount;
  ++this->Locals[a].Degree;
  ++this->Locals[b].Degree;
  this->LongestSide = std::max(this->LongestSide, length);
  this->CellAt((this->Locals[a].X + this->Locals[b].X) * 0.5).Sides.push_back(id);
  this->Push(id);
}

//------------------------------------------------------------------------------
void Front::MeshEdge(vtkIdType p, vtkIdType q)
{
  // A new triangle has the edge p -> q with itself on the left: a live side
  // (p, q) is filled; otherwise the region across the edge is unmeshed and the
  // edge becomes the side (q, p).
  const int live = this->FindSide(this->LocalOf(p), this->LocalOf(q));
  if (live >= 0)
  {
    this->KillSide(live);
  }
  else
  {
    this->AddSide(q, p);
  }
}

//------------------------------------------------------------------------------
void Front::UnmeshEdge(vtkIdType p, vtkIdType q)
{
  // A removed triangle had the edge p -> q with itself on the left: its region
  // merges with an unmeshed region across the edge (a live side (q, p)),
  // except across a line, which always separates.
  const int across = this->FindSide(this->LocalOf(q), this->LocalOf(p));
  if (across >= 0 && !this->IsLineEdge(p, q))
  {
    this->KillSide(across);
  }
  else
  {
    this->AddSide(p, q);
  }
}

//------------------------------------------------------------------------------
void Front::KillSide(int side)
{
  Side& s = this->Sides[side];
  if (!s.Alive)
  {
    return;
  }
  s.Alive = false;
  // Unlink it from the live sides out of A.
  for (int* link = &this->Locals[s.A].FirstOut; *link >= 0; link = &this->Sides[*link].NextOut)
  {
    if (*link == side)
    {
      *link = s.NextOut;
      break;
    }
  }
  --this->LiveCount;
  --this->Locals[s.A].Degree;
  --this->Locals[s.B].Degree;
}

//------------------------------------------------------------------------------
bool Front::Seed()
{
  // A closed patch: one triangle of the desired size on its largest face.
  const auto& faces = this->Locator.GetFaces();
  if (faces.empty())
  {
    return false;
  }
  vtkIdType best = faces[0];
  double bestArea = -1.0;
  for (vtkIdType f : faces)
  {
    double corner[3][3];
    for (int k = 0; k < 3; ++k)
    {
      double bary[3] = { 0, 0, 0 };
      bary[k] = 1.0;
      this->Locator.Evaluate(f, bary, corner[k]);
    }
    const Vec u = Vec(corner[1]) - Vec(corner[0]), v = Vec(corner[2]) - Vec(corner[0]);
    const double area = u.Cross(v).Norm();
    if (area > bestArea)
    {
      bestArea = area;
      best = f;
    }
  }
  const double third[3] = { 1.0 / 3, 1.0 / 3, 1.0 / 3 };
  double centre[3];
  this->Locator.Evaluate(best, third, centre);
  const Vec n(this->Locator.FaceNormal(best));
  Vec u = (std::fabs(n.x) < 0.9 ? Vec(1, 0, 0) : Vec(0, 1, 0)).Cross(n).Unit();
  const Vec v = n.Cross(u);
  const double radius = this->Size.Size(centre) / std::sqrt(3.0);
  vtkIdType ids[3];
  for (int k = 0; k < 3; ++k)
  {
    const double angle = 2.0 * vtkMath::Pi() * k / 3.0;
    const Vec x = Vec(centre) + (u * std::cos(angle) + v * std::sin(angle)) * radius;
    const vtkRemeshHostPoint where = this->Locator.Project(&x.x, best);
    ids[k] = this->Locals[this->NewPoint(where)].Global;
  }
  this->AddTriangle(ids[0], ids[1], ids[2]);
  // The rest of the patch lies outside: the sides run the other way round.
  this->MeshEdge(ids[0], ids[1]);
  this->MeshEdge(ids[1], ids[2]);
  this->MeshEdge(ids[2], ids[0]);
  return true;
}

//------------------------------------------------------------------------------
bool Front::OnOwnSurface(int a, int b, int c, vtkIdType hint)
{
  const Local& pa = this->Locals[a];
  const Local& pb = this->Locals[b];
  const Local& pc = this->Locals[c];
  if (!(pa.OnLine && pb.OnLine && pc.OnLine) || !this->Options.RejectTurnedTriangles)
  {
    // An inner point is on this patch (the crossing checks see it); the last
    // resort (no check against turned triangles) does not look either.
    return true;
  }
  const Vec centroid = (pa.X + pb.X + pc.X) * (1.0 / 3.0);
  const vtkRemeshHostPoint at = this->Locator.Project(&centroid.x, hint);
  if (at.Face < 0 || this->Locator.NearerOtherPatch(&centroid.x, at))
  {
    return false;
  }
  if (!this->Options.RejectTurnedLineTriangles)
  {
    return true;
  }
  Vec normal;
  this->Locator.Normal(at.Face, at.Bary, &normal.x);
  if ((pb.X - pa.X).Cross(pc.X - pa.X).Unit().Dot(normal) > 0.2)
  {
    return true;
  }
  ++this->Stats.TurnedLineTriangles;
  return false;
}

//------------------------------------------------------------------------------
bool Front::Valid(int a,
  int b,
  int c,
  const Vec& cx,
  const Vec& n,
  const Vec& t,
  const Vec& d,
  const Vec& m,
  double r,
  int level,
  int side)
{
  const Vec& ax = this->Locals[a].X;
  const Vec& bx = this->Locals[b].X;
  if (c >= 0 && (this->Used(this->Locals[b].Global, this->Locals[c].Global) ||
                  this->Used(this->Locals[c].Global, this->Locals[a].Global)))
  {
    return false; // an edge already meshed on this side
  }
  if (c >= 0 && (this->AcrossLine(this->Locals[b].Global, this->Locals[c].Global) ||
                  this->AcrossLine(this->Locals[c].Global, this->Locals[a].Global)))
  {
    return false; // across a line that bounds the patch, outside it
  }
  if (c >= 0 && this->Taken(b, c, a))
  {
    return false; // an inner edge of a patch meshed before
  }
  // Faces along n, with angles within the bounds of this level.
  if ((bx - ax).Cross(cx - ax).Dot(n) <= 0.0)
  {
    return false;
  }
  // Angle bounds compared as cosines (no inverse trigonometry per candidate).
  double largestCos = -1.0, smallestCos = 1.0;
  {
    const Vec corners[3] = { ax, bx, cx };
    for (int k = 0; k < 3; ++k)
    {
      const Vec u = corners[(k + 1) % 3] - corners[k];
      const Vec v = corners[(k + 2) % 3] - corners[k];
      const double norms = u.Norm() * v.Norm();
      const double cosine = norms > 0.0 ? u.Dot(v) / norms : 1.0;
      largestCos = std::max(largestCos, cosine);
      smallestCos = std::min(smallestCos, cosine);
    }
  }
  // The new point on a side much shorter than the size sits 2 L away
  // (F6), where the ideal triangle's apex is 2 asin(1/4) = 29 degrees: the
  // bound admits a little less than the ideal triangle's smallest angle, or
  // a short side would take an existing point at a worse angle first.
  double cosSmallest = this->CosSmallest[level];
  if (c < 0 && this->IsLineEdge(this->Locals[a].Global, this->Locals[b].Global))
  {
    const double half = std::min(1.0, 0.5 * (bx - ax).Norm() / r);
    cosSmallest = std::max(cosSmallest, std::cos(0.9 * 2.0 * std::asin(half)));
  }
  if (largestCos > cosSmallest || smallestCos < this->CosLargest[level])
  {
    return false;
  }
  // New sides no longer than the level allows (no growth from side to side).
  const double longest = std::max((cx - ax).Norm(), (cx - bx).Norm());
  if (longest > LevelMaxSide[level] * std::max(r, (bx - ax).Norm()))
  {
    return false;
  }
  auto to2D = [&](const Vec& x)
  {
    const Vec e = x - m;
    return P2{ e.Dot(t), e.Dot(d) };
  };
  const P2 a2 = to2D(ax), b2 = to2D(bx), c2 = to2D(cx);
  const double scale = (bx - ax).Norm();
  const double eps = 1e-12 * scale * scale;
  // Front items near the triangle, in its tangent plane and facing its way.
  Vec low(
    std::min({ ax.x, bx.x, cx.x }), std::min({ ax.y, bx.y, cx.y }), std::min({ ax.z, bx.z, cx.z }));
  Vec high(
    std::max({ ax.x, bx.x, cx.x }), std::max({ ax.y, bx.y, cx.y }), std::max({ ax.z, bx.z, cx.z }));
  const Vec pad(0.5 * r, 0.5 * r, 0.5 * r);
  {
    const Vec lo = low - pad, hi = high + pad;
    auto inBox = [&](const Vec& x) {
      return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
    };
    this->ScratchPoints.clear();
    this->VisitNear(lo,
      hi,
      0.0,
      [&](GridCell& cell)
      {
        for (int p : cell.Points)
        {
          if (this->Locals[p].Degree > 0 && inBox(this->Locals[p].X))
          {
            this->ScratchPoints.push_back(p);
          }
        }
      });
    // A side reaches the box only if its midpoint lies within half a side of it.
    this->ScratchSides.clear();
    this->VisitNear(lo,
      hi,
      0.5 * this->LongestSide * (1.0 + 1e-9),
      [&](GridCell& cell)
      {
        auto& list = cell.Sides;
        // Drop dead sides while passing by.
        list.erase(
          std::remove_if(list.begin(), list.end(), [&](int id) { return !this->Sides[id].Alive; }),
          list.end());
        for (int id : list)
        {
          const Side& other = this->Sides[id];
          const Vec& u = this->Locals[other.A].X;
          const Vec& v = this->Locals[other.B].X;
          if (std::max(u.x, v.x) < lo.x || std::min(u.x, v.x) > hi.x || std::max(u.y, v.y) < lo.y ||
              std::min(u.y, v.y) > hi.y || std::max(u.z, v.z) < lo.z || std::min(u.z, v.z) > hi.z)
          {
            continue;
          }
          this->ScratchSides.push_back(id);
        }
      });
  }
  this->Work += static_cast<double>(this->ScratchPoints.size() + this->ScratchSides.size());
  const double cosVisible = this->CosVisible;
  auto visible = [&](int p)
  {
    const Local& q = this->Locals[p];
    // A line point has a normal per side: only its distance from the plane counts.
    return (q.OnLine || q.Normal.Dot(n) > cosVisible) && std::fabs((q.X - m).Dot(n)) < 1.5 * r;
  };
  const bool isNew = c < 0;
  for (int p : this->ScratchPoints)
  {
    if (p == a || p == b || p == c || !visible(p))
    {
      continue;
    }
    const P2 q = to2D(this->Locals[p].X);
    // A front point inside the new triangle.
    if (Orient(a2, b2, q) > eps && Orient(b2, c2, q) > eps && Orient(c2, a2, q) > eps)
    {
      return false;
    }
    // A front point on a new side (a slit's middle point under a chord
    // between its ends): the side would pass through it. Where the point
    // is joined by live sides to both ends of the new side, as the middle
    // point of a short line segment, nearly on the new side is enough: the
    // chord would pass it by, and the fronts on both sides of it then
    // leave the line's sides open (a scan at h = d/400).
    auto passes = [&](const P2& from, const P2& to, int end0, int end1)
    {
      const double distance = SegmentDistance(q, from, to);
      return distance < 1e-3 * scale ||
             (distance < 0.02 * scale && this->Joined(p, end0) && this->Joined(p, end1));
    };
    if (!isNew && (passes(a2, c2, a, c) || passes(c2, b2, c, b)))
    {
      return false;
    }
    if (isNew)
    {
      const double dx = q.x - c2.x, dy = q.y - c2.y;
      if (dx * dx + dy * dy < 0.25 * r * r)
      {
        return false; // too close to a front point: that point is a candidate
      }
    }
  }
  // The corner of the triangle at each of its points, as a cone of two rays
  // (counter-clockwise): a side from that point into the cone enters the
  // triangle, i.e. the meshed region there.
  auto intoCorner = [&](const P2& at, const P2& first, const P2& second, const P2& w)
  { return Orient(at, first, w) > eps && Orient(at, w, second) > eps; };
  for (int s : this->ScratchSides)
  {
    if (s == side)
    {
      continue;
    }
    const Side& other = this->Sides[s];
    if (!isNew && ((other.A == a && other.B == c) || (other.A == c && other.B == b)))
    {
      return false; // the triangle would lie on the meshed side of a live side
    }
    if (!visible(other.A) && !visible(other.B))
    {
      continue;
    }
    const P2 u = to2D(this->Locals[other.A].X), v = to2D(this->Locals[other.B].X);
    const bool touchesA = other.A == a || other.B == a;
    const bool touchesB = other.A == b || other.B == b;
    const bool touchesC = !isNew && (other.A == c || other.B == c);
    const int shared = (touchesA ? 1 : 0) + (touchesB ? 1 : 0) + (touchesC ? 1 : 0);
    if (shared == 1)
    {
      const bool fromA = other.A == a || other.A == b || other.A == c;
      const P2 w = fromA ? v : u;
      if ((touchesA && intoCorner(a2, b2, c2, w)) || (touchesB && intoCorner(b2, c2, a2, w)) ||
          (touchesC && intoCorner(c2, a2, b2, w)))
      {
        return false;
      }
    }
    if (!(touchesA || touchesC) && SegmentsCross(a2, c2, u, v, eps))
    {
      return false;
    }
    if (!(touchesB || touchesC) && SegmentsCross(c2, b2, u, v, eps))
    {
      return false;
    }
    if (isNew && SegmentDistance(c2, u, v) < 0.3 * r)
    {
      return false;
    }
    // A side whose ends are both inside (possible when it touches a or b).
    const P2 mid{ 0.5 * (u.x + v.x), 0.5 * (u.y + v.y) };
    if (Orient(a2, b2, mid) > eps && Orient(b2, c2, mid) > eps && Orient(c2, a2, mid) > eps)
    {
      return false;
    }
  }
  // The triangle must lie on the surface: near the host at its centroid and
  // facing along the host normal there (no chord across a bend or a fold).
  const Vec centroid = (ax + bx + cx) * (1.0 / 3.0);
  const vtkRemeshHostPoint under = this->Locator.Project(&centroid.x, this->Locals[a].Face);
  Vec hostNormal;
  this->Locator.Normal(under.Face, under.Bary, &hostNormal.x);
  const Vec triangleNormal = (bx - ax).Cross(cx - ax).Unit();
  if (under.Distance > (level < 3 ? 0.25 : 0.5) * r ||
      triangleNormal.Dot(hostNormal) < (level < 3 ? 0.5 : 0.2))
  {
    return false;
  }
  return !this->OverlapsMesh(ax, bx, cx, r);
}

//------------------------------------------------------------------------------
bool Front::OverlapsMesh(const Vec& ax, const Vec& bx, const Vec& cx, double r)
{
  // The front checks see only live sides; a front that slipped past another
  // one where they could not see each other (opposite normals round a tight
  // bend) would go on to mesh a region again. So a new triangle must also
  // not overlap a triangle already made here, compared in its own plane.
  const Vec normal = (bx - ax).Cross(cx - ax).Unit();
  const Vec u = (bx - ax).Unit();
  const Vec v = normal.Cross(u);
  const double eps3 = 0.5 * r; // as far off the plane as a triangle is compared
  const Vec low = Vec(std::min({ ax.x, bx.x, cx.x }),
                    std::min({ ax.y, bx.y, cx.y }),
                    std::min({ ax.z, bx.z, cx.z })) -
                  Vec(eps3, eps3, eps3);
  const Vec high = Vec(std::max({ ax.x, bx.x, cx.x }),
                     std::max({ ax.y, bx.y, cx.y }),
                     std::max({ ax.z, bx.z, cx.z })) +
                   Vec(eps3, eps3, eps3);
  auto to2D = [&](const Vec& x)
  {
    const Vec e = x - ax;
    return P2{ e.Dot(u), e.Dot(v) };
  };
  const P2 mine[3] = { to2D(ax), to2D(bx), to2D(cx) };
  const double scale = std::max({ (bx - ax).Norm(), (cx - bx).Norm(), (ax - cx).Norm() });
  const double eps = 1e-6 * scale;
  // Separating axes: the edge normals of both triangles (both counter-clockwise).
  auto separated = [eps](const P2* p, const P2* q)
  {
    for (int k = 0; k < 3; ++k)
    {
      const P2& e0 = p[k];
      const P2& e1 = p[(k + 1) % 3];
      const double nx = e1.y - e0.y, ny = e0.x - e1.x; // outward for counter-clockwise
      const double length = std::sqrt(nx * nx + ny * ny);
      if (!(length > 0.0))
      {
        continue;
      }
      double smallest = VTK_DOUBLE_MAX;
      for (int j = 0; j < 3; ++j)
      {
        smallest = std::min(smallest, ((q[j].x - e0.x) * nx + (q[j].y - e0.y) * ny) / length);
      }
      if (smallest >= -eps)
      {
        return true;
      }
    }
    return false;
  };
  bool overlaps = false;
  this->VisitNear(low,
    high,
    this->TriangleReach * (1.0 + 1e-9),
    [&](GridCell& cell)
    {
      for (vtkIdType t : cell.Triangles)
      {
        if (overlaps)
        {
          return;
        }
        const Shape& shape = this->Shapes[static_cast<std::size_t>(t) - this->FirstTriangle];
        if (shape.High.x < low.x || shape.Low.x > high.x || shape.High.y < low.y ||
            shape.Low.y > high.y || shape.High.z < low.z || shape.Low.z > high.z)
        {
          continue; // boxes apart
        }
        if (shape.Normal.Dot(normal) < 0.5 ||
            std::fabs((shape.Centroid - ax).Dot(normal)) > 0.5 * r)
        {
          continue; // another layer or a part turned away: the front checks see to those
        }
        const vtkIdType* ids = this->Triangles.data() + 3 * t;
        const P2 theirs[3] = { to2D(Vec(this->Points.GetPoint(ids[0]))),
          to2D(Vec(this->Points.GetPoint(ids[1]))),
          to2D(Vec(this->Points.GetPoint(ids[2]))) };
        overlaps = !separated(mine, theirs) && !separated(theirs, mine);
      }
    });
  return overlaps;
}

//------------------------------------------------------------------------------
bool Front::InsertNeedle(int p, int q)
{
  // Both sides of one line edge a -> b are left, and b, the free end of a
  // dangling line, lies inside a triangle (a, x, y) the front made round a.
  // Split that triangle at b: (a, x, b), (x, y, b), (y, a, b) use the edge
  // a - b once each way, which closes both sides.
  const vtkIdType gp = this->Locals[p].Global, gq = this->Locals[q].Global;
  std::array<std::vector<std::size_t>, 2> around;
  for (std::size_t t = this->FirstTriangle; t < this->Triangles.size() / 3; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType id = this->Triangles[3 * t + k];
      if (id == gp || id == gq)
      {
        around[id == gp ? 0 : 1].push_back(t);
      }
    }
  }
  if (around[0].empty() == around[1].empty())
  {
    return false; // no free end (or both ends free): not a needle
  }
  const int which = around[0].empty() ? 1 : 0;
  const vtkIdType a = which == 0 ? gp : gq;
  const vtkIdType b = which == 0 ? gq : gp;
  const Vec xb(this->Points.GetPoint(b));
  std::size_t best = static_cast<std::size_t>(-1);
  double bestInside = 1e-3; // strictly inside: no flat triangle from the split
  int corner = 0;
  for (std::size_t t : around[which])
  {
    const vtkIdType* ids = this->Triangles.data() + 3 * t;
    const Vec x0(this->Points.GetPoint(ids[0])), x1(this->Points.GetPoint(ids[1])),
      x2(this->Points.GetPoint(ids[2]));
    const Vec n = (x1 - x0).Cross(x2 - x0);
    const double twice = n.Dot(n);
    if (!(twice > 0.0))
    {
      continue;
    }
    // Barycentric coordinates of b projected onto the triangle's plane.
    const double w0 = (x2 - x1).Cross(xb - x1).Dot(n) / twice;
    const double w1 = (x0 - x2).Cross(xb - x2).Dot(n) / twice;
    const double w2 = 1.0 - w0 - w1;
    const double inside = std::min({ w0, w1, w2 });
    const double height = std::fabs((xb - x0).Dot(n)) / std::sqrt(twice);
    if (inside > bestInside && height < 0.5 * std::sqrt(std::sqrt(twice)))
    {
      bestInside = inside;
      best = t;
      corner = ids[0] == a ? 0 : (ids[1] == a ? 1 : 2);
    }
  }
  if (best == static_cast<std::size_t>(-1))
  {
    return false;
  }
  vtkIdType* ids = this->Triangles.data() + 3 * best;
  const vtkIdType x = ids[(corner + 1) % 3], y = ids[(corner + 2) % 3];
  ids[0] = a;
  ids[1] = x;
  ids[2] = b;
  this->SetShape(static_cast<vtkIdType>(best), a, x, b); // it stays filed where it was
  for (const std::uint64_t e : { EdgeKey(x, b), EdgeKey(b, a) })
  {
    this->UsedEdges.Insert(e);
  }
  this->AddTriangle(x, y, b);
  this->AddTriangle(y, a, b);
  this->Stats.EarClipped += 2;
  return true;
}

//------------------------------------------------------------------------------
void Front::Accept(int side, int c)
{
  const int a = this->Sides[side].A, b = this->Sides[side].B;
  this->AddTriangle(this->Locals[a].Global, this->Locals[b].Global, this->Locals[c].Global);
  this->KillSide(side);
  this->MeshEdge(this->Locals[b].Global, this->Locals[c].Global);
  this->MeshEdge(this->Locals[c].Global, this->Locals[a].Global);
}

//------------------------------------------------------------------------------
bool Front::TrySide(int side)
{
  const Side s = this->Sides[side];
  const Local& pa = this->Locals[s.A];
  const Local& pb = this->Locals[s.B];
  const double length = (pb.X - pa.X).Norm();
  if (!(length > 0.0))
  {
    return false;
  }
  const Vec m = (pa.X + pb.X) * 0.5;
  const Vec t = (pb.X - pa.X) * (1.0 / length);
  // F5: host face and normal at the midpoint, on this patch (SideHost).
  // Where the patch lies on both sides of a line the side runs along (an
  // internal line, a sharp trailing edge) the smooth normal there mixes
  // both sides, and the face's own normal is used.
  const bool onLine = pa.OnLine && pb.OnLine;
  const vtkRemeshHostPoint mid = this->SideHost(pa, pb, m, t);
  Vec n;
  this->Locator.Normal(mid.Face, mid.Bary, &n.x);
  if (onLine)
  {
    const Vec face(this->Locator.FaceNormal(mid.Face));
    if (face.Dot(n) < std::cos(vtkMath::RadiansFromDegrees(30.0)))
    {
      n = face;
    }
  }
  Vec d = n.Cross(t).Unit();
  if (d.Norm() == 0.0)
  {
    n = (pa.Normal + pb.Normal).Unit();
    d = n.Cross(t).Unit();
  }
  n = t.Cross(d); // orthonormal frame (t, d, n)
  // F6: the ideal point at the desired size.
  const double h = this->SizeAt(m);
  const double r = std::min(2.0 * length, std::max(0.55 * length, h));
  const double height = std::sqrt(std::max(r * r - 0.25 * length * length, 0.01 * length * length));
  const Vec ideal = m + d * height;
  const int level = std::min(s.Failures, Levels - 1);

  // F7: candidates among the front points.
  const double search = LevelSearch[level] * r;
  // F7: the angle of visibility (§4.3): candidates, and the front points
  // and sides the checks of a candidate's triangle see, face within the
  // angle that the surface's curvature there allows over the search's
  // reach, never below the level's floor (a tighter angle would hide sides
  // the triangle might cross). Without Options.Visibility, an unbuilt one:
  // the floor everywhere.
  static const vtkRemeshVisibility flat;
  const vtkRemeshVisibility& visibility =
    this->Options.Visibility ? *this->Options.Visibility : flat;
  this->CosVisible =
    std::cos(vtkMath::RadiansFromDegrees(visibility.Angle(mid.Face, search + r, level >= 3)));
  // Everything a candidate's checks may look at: the points within the
  // search, and what lies within half a size of any candidate triangle.
  this->GatherPoints(ideal, search + 0.5 * r, search);
  std::vector<Candidate>& candidates = this->Candidates;
  candidates.clear();
  const double cosVisible = this->CosVisible;
  const double cosAway = std::cos(vtkMath::RadiansFromDegrees(120.0));
  for (int p : this->NearPoints)
  {
    if (p == s.A || p == s.B)
    {
      continue;
    }
    const Local& q = this->Locals[p];
    const double distance = (q.X - ideal).Norm();
    if (distance > search || (!q.OnLine && q.Normal.Dot(n) <= cosVisible) ||
        (q.X - m).Dot(d) <= 0.0)
    {
      continue;
    }
    // A line point has a normal per side: it is a candidate unless every
    // host face that touches it faces away from this side (a point of a
    // boundary loop across a thin part, beyond its sharp edge).
    if (q.OnLine && this->Locator.Facing(this->Points.HostFace[q.Global],
                      this->Points.Bary.data() + 3 * q.Global,
                      &n.x) <= cosAway)
    {
      continue;
    }
    candidates.push_back({ p, distance });
  }
  std::sort(candidates.begin(),
    candidates.end(),
    [](const Candidate& x, const Candidate& y) { return x.Distance < y.Distance; });
  // The new point goes after the existing points close to the ideal one.
  std::size_t at = 0;
  while (at < candidates.size() && candidates[at].Distance < 0.6 * r)
  {
    ++at;
  }
  candidates.insert(candidates.begin() + static_cast<std::ptrdiff_t>(at), { -1, 0.0 });

  // F8: the first valid candidate.
  vtkRemeshHostPoint projected;
  bool projectedValid = false;
  for (const Candidate& candidate : candidates)
  {
    if (candidate.Point >= 0)
    {
      if (this->Valid(
            s.A, s.B, candidate.Point, this->Locals[candidate.Point].X, n, t, d, m, r, level, side) &&
        this->OnOwnSurface(s.A, s.B, candidate.Point, mid.Face))
      {
        ++this->Stats.ExistingPoints;
        this->Accept(side, candidate.Point);
        return true;
      }
      continue;
    }
    projected = this->Locator.Project(&ideal.x, mid.Face);
    const Vec x(projected.X);
    // The projection must stay on the left of the side and near the ideal point.
    projectedValid = (x - m).Dot(d) > 0.0 && (x - ideal).Norm() < (level < 2 ? 0.75 : 1.0) * r;
    if (projectedValid)
    {
      // A projection that jumped to the other side of a thin part or a
      // fold faces away from the side: not a point of this front's surface.
      Vec normal;
      this->Locator.Normal(projected.Face, projected.Bary, &normal.x);
      projectedValid = normal.Dot(n) > cosVisible;
    }
    if (projectedValid && this->Valid(s.A, s.B, -1, x, n, t, d, m, r, level, side))
    {
      this->Accept(side, this->NewPoint(projected));
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
bool Front::Advance(vtkIdType maximumTriangles)
{
  const double penalty = 1e6 * this->Cell;
  while (!this->Heap.empty())
  {
    if (this->Stats.Triangles > maximumTriangles)
    {
      return false; // the front escaped its patch or cycles: never run forever
    }
    if (this->Work > this->WorkLimit)
    {
      this->OutOfWork = true;
      return false;
    }
    const Entry top = this->Heap.top();
    this->Heap.pop();
    Side& s = this->Sides[top.second];
    if (!s.Alive || s.Priority != top.first)
    {
      continue; // dead or re-queued
    }
    if (this->Used(this->Locals[s.A].Global, this->Locals[s.B].Global))
    {
      this->KillSide(top.second); // stale: a triangle already lies on its left
      continue;
    }
    if (this->TrySide(top.second))
    {
      const std::size_t made = this->Triangles.size() / 3 - this->FirstTriangle;
      if (this->Options.Progress && made % 1024 == 0 &&
        this->Options.Progress(std::min(0.99,
          static_cast<double>(made) / std::max(1.0, this->ExpectedTriangles))))
      {
        this->Aborted = true;
        return false;
      }
      continue;
    }
    Side& failed = this->Sides[top.second];
    ++failed.Failures;
    ++this->Stats.Retries;
    if (failed.Failures < Levels)
    {
      failed.Priority += penalty;
      this->Push(top.second);
    }
  }
  return true;
}

//------------------------------------------------------------------------------
bool Front::Reopen(double radius, double scale, const std::vector<int>* centres)
{
  // Remove the triangles of this patch with a corner near a stuck side, give
  // their sides back to the front (where two removed triangles meet, or a
  // removed triangle meets a live side, the sides close each other), and let
  // the stuck sides start again from the first level, at `scale` times the
  // size there.
  // (Or round `centres`: the corners of triangles a closed front turned over.)
  std::vector<char> near(this->Locals.size(), 0);
  std::vector<int> stuck;
  if (centres)
  {
    stuck = *centres;
  }
  for (int id : this->LiveSideIds())
  {
    stuck.push_back(this->Sides[id].A);
    stuck.push_back(this->Sides[id].B);
  }
  if (stuck.empty())
  {
    return false;
  }
  if (scale != 1.0)
  {
    // The triangles removed reach about a size beyond the radius; the size
    // grades back over one more.
    Rescaled region;
    region.Scale = scale;
    region.Inner = radius;
    region.Outer = radius + this->Cell;
    for (int p : stuck)
    {
      region.Centres.push_back(this->Locals[p].X);
    }
    this->RescaledRegions.push_back(std::move(region));
  }
  for (int p : stuck)
  {
    const Vec& x = this->Locals[p].X;
    const std::int64_t reach = static_cast<std::int64_t>(std::ceil(radius / this->Cell));
    const std::int64_t ci = static_cast<std::int64_t>(std::floor(x.x / this->Cell));
    const std::int64_t cj = static_cast<std::int64_t>(std::floor(x.y / this->Cell));
    const std::int64_t ck = static_cast<std::int64_t>(std::floor(x.z / this->Cell));
    for (std::int64_t i = ci - reach; i <= ci + reach; ++i)
    {
      for (std::int64_t j = cj - reach; j <= cj + reach; ++j)
      {
        for (std::int64_t k = ck - reach; k <= ck + reach; ++k)
        {
          GridCell* cell = this->Grid.Find(i, j, k);
          if (!cell)
          {
            continue;
          }
          for (int q : cell->Points)
          {
            near[q] = near[q] || (this->Locals[q].X - x).Norm() <= radius;
          }
        }
      }
    }
  }
  std::vector<std::array<vtkIdType, 3>> removed;
  std::size_t kept = this->FirstTriangle;
  for (std::size_t t = this->FirstTriangle; t < this->Triangles.size() / 3; ++t)
  {
    const vtkIdType* ids = this->Triangles.data() + 3 * t;
    bool remove = false;
    for (int k = 0; k < 3 && !remove; ++k)
    {
      const int local = this->FindLocal(ids[k]);
      remove = local >= 0 && near[local];
    }
    if (remove)
    {
      removed.push_back({ { ids[0], ids[1], ids[2] } });
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      this->Triangles[3 * kept + k] = ids[k];
    }
    ++kept;
  }
  this->Triangles.resize(3 * kept);
  for (auto& cell : this->Grid.Cells)
  {
    cell.Triangles.clear();
  }
  for (std::size_t t = this->FirstTriangle; t < kept; ++t)
  {
    const vtkIdType* ids = this->Triangles.data() + 3 * t;
    this->FileTriangle(static_cast<vtkIdType>(t), ids[0], ids[1], ids[2]);
  }
  this->Stats.Triangles -= static_cast<vtkIdType>(removed.size());
  for (const auto& t : removed)
  {
    for (int k = 0; k < 3; ++k)
    {
      this->UsedEdges.Erase(EdgeKey(t[k], t[(k + 1) % 3]));
    }
  }
  for (const auto& t : removed)
  {
    this->UnmeshEdge(t[0], t[1]);
    this->UnmeshEdge(t[1], t[2]);
    this->UnmeshEdge(t[2], t[0]);
  }
  for (int id : this->LiveSideIds())
  {
    Side& side = this->Sides[id];
    side.Failures = 0;
    side.Priority = (this->Locals[side.B].X - this->Locals[side.A].X).Norm();
    this->Push(id);
  }
  return !removed.empty();
}

//------------------------------------------------------------------------------
std::string Front::CloseHoles(std::size_t largest)
{
  this->DropStaleSides();
  // Chain the live sides into loops (each point has one outgoing side when
  // the front is clean; otherwise take the first).
  std::unordered_map<int, std::vector<int>> outgoing;
  const std::vector<int> order = this->LiveSideIds();
  for (int id : order)
  {
    outgoing[this->Sides[id].A].push_back(id);
  }
  std::vector<char> used(this->Sides.size(), 0);
  vtkIdType open = 0;
  for (int start : order)
  {
    if (used[start])
    {
      continue;
    }
    std::vector<int> loop; // local points
    std::vector<int> loopSides;
    int side = start;
    bool closed = false;
    while (!used[side])
    {
      used[side] = 1;
      loop.push_back(this->Sides[side].A);
      loopSides.push_back(side);
      const int next = this->Sides[side].B;
      if (next == this->Sides[start].A)
      {
        closed = true;
        break;
      }
      auto it = outgoing.find(next);
      if (it == outgoing.end())
      {
        break;
      }
      // At a point where the front touches itself, follow the side that
      // turns least clockwise from the way back: the hole stays on the left.
      // At a line point the turns are seen along the normal of the surface
      // the incoming side runs on: the point's own normal may be that of the
      // other side of its line (of a thin part's sharp edge), where the turns
      // would lead the loop into the other side's hole.
      int chosen = -1;
      double bestTurn = 10.0;
      const Local& at = this->Locals[next];
      const bool crowded = it->second.size() > 1 && at.OnLine;
      const Vec normal = crowded ? this->SideNormal(side) : at.Normal;
      const Vec back = this->Locals[this->Sides[side].A].X - at.X;
      const Vec u = (back - normal * back.Dot(normal)).Unit();
      const Vec v = normal.Cross(u);
      for (int candidate : it->second)
      {
        if (used[candidate])
        {
          continue;
        }
        const Vec w = this->Locals[this->Sides[candidate].B].X - at.X;
        double turn = -std::atan2(w.Dot(v), w.Dot(u)); // clockwise angle from `back`
        turn = turn <= 0.0 ? turn + 2.0 * vtkMath::Pi() : turn;
        if (turn < bestTurn)
        {
          bestTurn = turn;
          chosen = candidate;
        }
      }
      if (chosen < 0)
      {
        break;
      }
      side = chosen;
    }
    if (closed && loop.size() == 2 &&
        !this->IsLineEdge(this->Locals[loop[0]].Global, this->Locals[loop[1]].Global))
    {
      // Two sides along one edge, facing each other: nothing between them.
      this->KillSide(loopSides[0]);
      this->KillSide(loopSides[1]);
      continue;
    }
    if (closed && loop.size() == 2 && this->InsertNeedle(loop[0], loop[1]))
    {
      // A dangling line (a ridge that fades out) the mesh closed over.
      this->KillSide(loopSides[0]);
      this->KillSide(loopSides[1]);
      continue;
    }
    if (closed && largest == static_cast<std::size_t>(-1) && this->EnclosesNothing(loopSides))
    {
      // At the end, out along a dangling line and back with the mesh already
      // all round it: the line is given up here (its free points stay unused).
      for (int loopSide : loopSides)
      {
        this->Dropped.push_back({ { this->Locals[this->Sides[loopSide].A].Global,
          this->Locals[this->Sides[loopSide].B].Global } });
        this->KillSide(loopSide);
      }
      ++this->Stats.DroppedDanglingLines;
      continue;
    }
    // At the end, a dangling line the mesh closed over may still stick into
    // a larger hole as a spike: out along an edge and back, with nothing
    // else at its tip. The hole is closed without it (the line's end is given
    // up there, as above).
    std::vector<int> spikes;
    if (closed && largest == static_cast<std::size_t>(-1))
    {
      this->PruneSpikes(loop, loopSides, spikes);
    }
    bool stale = false;
    for (int loopSide : loopSides)
    {
      stale = stale || this->Used(this->Locals[this->Sides[loopSide].A].Global,
                         this->Locals[this->Sides[loopSide].B].Global);
    }
    static const bool debugLoops = std::getenv("DSR_FRONT_DUMP") != nullptr;
    auto sayOpen = [&](const char* why)
    {
      if (debugLoops)
      {
        std::cerr << "DSR_FRONT_DUMP: patch " << this->Options.Patch << " loop of "
                  << loopSides.size() << " side(s) stays open (" << why
                  << (largest == static_cast<std::size_t>(-1) ? ", last call" : "") << "):";
        for (int p : loop)
        {
          std::cerr << " " << this->Locals[p].Global;
        }
        std::cerr << "\n";
      }
    };
    if (!closed || stale || loop.size() < 3 || loop.size() > largest)
    {
      sayOpen(
        !closed ? "not closed" : (stale ? "stale" : (loop.size() < 3 ? "under 3" : "too long")));
      open += static_cast<vtkIdType>(loopSides.size());
      continue;
    }
    // Ear clipping in the loop's tangent plane (average point normal); the
    // triangles are kept only if the whole loop closes.
    std::vector<std::array<vtkIdType, 3>> pending;
    // The loop's normal from its points' normals; a line point's own may be
    // that of the other side of its line, so it takes the host normal under
    // the loop's side that leaves it.
    std::vector<Vec> normals(loop.size());
    Vec n(0, 0, 0), centre(0, 0, 0);
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const int p = loop[i];
      normals[i] = this->Locals[p].OnLine ? this->SideNormal(loopSides[i]) : this->Locals[p].Normal;
      n = n + normals[i];
      centre = centre + this->Locals[p].X;
    }
    n = n.Unit();
    const std::vector<int> original = loop;
    auto pointNormal = [&](int p)
    {
      const auto at = std::find(original.begin(), original.end(), p);
      return at == original.end() ? this->Locals[p].Normal : normals[at - original.begin()];
    };
    centre = centre * (1.0 / static_cast<double>(loop.size()));
    Vec u = (std::fabs(n.x) < 0.9 ? Vec(1, 0, 0) : Vec(0, 1, 0)).Cross(n).Unit();
    const Vec v = n.Cross(u);
    auto to2D = [&](int p)
    {
      const Vec e = this->Locals[p].X - centre;
      return P2{ e.Dot(u), e.Dot(v) };
    };
    while (loop.size() > 3)
    {
      std::size_t bestEar = loop.size();
      double bestAngle = 1e-3; // degrees: a flat ear has zero area
      for (std::size_t i = 0; i < loop.size(); ++i)
      {
        const int p = loop[(i + loop.size() - 1) % loop.size()], q = loop[i],
                  w = loop[(i + 1) % loop.size()];
        const P2 p2 = to2D(p), q2 = to2D(q), w2 = to2D(w);
        if (Orient(p2, q2, w2) <= 0.0 || this->Used(this->Locals[w].Global, this->Locals[p].Global))
        {
          continue; // reflex or flat
        }
        bool empty = true;
        for (int o : loop)
        {
          if (o == p || o == q || o == w)
          {
            continue;
          }
          const P2 o2 = to2D(o);
          empty = empty && !(Orient(p2, q2, o2) > 0.0 && Orient(q2, w2, o2) > 0.0 &&
                             Orient(w2, p2, o2) > 0.0);
        }
        if (!empty)
        {
          continue;
        }
        double smallest, largest;
        Angles(this->Locals[p].X, this->Locals[q].X, this->Locals[w].X, smallest, largest);
        if (smallest > bestAngle)
        {
          bestAngle = smallest;
          bestEar = i;
        }
      }
      if (bestEar == loop.size())
      {
        // No clean ear in the loop's plane (a curved or folded hole): the
        // ear of best shape that faces along its points' normals.
        for (std::size_t i = 0; i < loop.size(); ++i)
        {
          const int p = loop[(i + loop.size() - 1) % loop.size()], q = loop[i],
                    w = loop[(i + 1) % loop.size()];
          const Vec& px = this->Locals[p].X;
          const Vec normal = (this->Locals[q].X - px).Cross(this->Locals[w].X - px);
          const Vec pointNormals = pointNormal(p) + pointNormal(q) + pointNormal(w);
          if (normal.Dot(pointNormals) <= 0.0 ||
              this->Used(this->Locals[w].Global, this->Locals[p].Global))
          {
            continue;
          }
          double smallest, largest;
          Angles(px, this->Locals[q].X, this->Locals[w].X, smallest, largest);
          if (smallest > bestAngle)
          {
            bestAngle = smallest;
            bestEar = i;
          }
        }
      }
      if (bestEar == loop.size())
      {
        break;
      }
      const std::size_t i = bestEar;
      const int p = loop[(i + loop.size() - 1) % loop.size()], q = loop[i],
                w = loop[(i + 1) % loop.size()];
      // The loop runs with the hole on its left: (p, q, w) keeps that orientation.
      pending.push_back(
        { { this->Locals[p].Global, this->Locals[q].Global, this->Locals[w].Global } });
      loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(i));
    }
    bool complete = false; // the loop's last triangle is pending too
    double lastSmallest = 0.0, lastLargest = 0.0;
    if (loop.size() == 3)
    {
      Angles(this->Locals[loop[0]].X,
        this->Locals[loop[1]].X,
        this->Locals[loop[2]].X,
        lastSmallest,
        lastLargest);
    }
    if (loop.size() == 3 && lastSmallest > (loopSides.size() == 3 ? 0.0 : 1e-3) &&
        !this->Used(this->Locals[loop[2]].Global, this->Locals[loop[0]].Global))
    {
      pending.push_back({ { this->Locals[loop[0]].Global,
        this->Locals[loop[1]].Global,
        this->Locals[loop[2]].Global } });
      complete = true;
    }
    // A pinched loop (a point on it twice) can give two ears one directed
    // edge, or an ear an edge already meshed: then the loop stays open.
    bool clean = complete;
    {
      std::unordered_set<std::uint64_t> edges;
      for (const auto& t : pending)
      {
        for (int k = 0; k < 3 && clean; ++k)
        {
          const std::uint64_t key = EdgeKey(t[k], t[(k + 1) % 3]);
          clean = edges.insert(key).second && !this->UsedEdges.Contains(key) &&
                  !this->TakenEdge(t[k], t[(k + 1) % 3]) && !this->AcrossLine(t[k], t[(k + 1) % 3]);
        }
        clean = clean &&
          this->OnOwnSurface(this->FindLocal(t[0]), this->FindLocal(t[1]), this->FindLocal(t[2]),
            this->Points.HostFace[t[0]]);
      }
    }
    if (!clean && largest == static_cast<std::size_t>(-1))
    {
      // The last call: a small hole that no clean set of ears closes (a
      // chord already meshed elsewhere round a pinched or folded spot)
      // may still close as a fan round a new point at its centre.
      pending.clear();
      clean = this->FanFromCentre(original, normals);
    }
    if (clean)
    {
      for (const auto& t : pending)
      {
        this->AddTriangle(t[0], t[1], t[2]);
        ++this->Stats.EarClipped;
      }
      for (int closedSide : loopSides)
      {
        this->KillSide(closedSide);
      }
      for (int spike : spikes)
      {
        const vtkIdType a = this->Locals[this->Sides[spike].A].Global;
        const vtkIdType b = this->Locals[this->Sides[spike].B].Global;
        if (this->IsLineEdge(a, b))
        {
          this->Dropped.push_back({ { a, b } });
        }
        this->KillSide(spike);
      }
      this->Stats.DroppedDanglingLines += spikes.empty() ? 0 : 1;
    }
    else
    {
      sayOpen(complete ? "an ear's edge used twice or already meshed or taken, or off its surface"
                       : "no ear or a flat last triangle");
      open += static_cast<vtkIdType>(loopSides.size());
    }
  }
  // Clipping one loop may have meshed along the sides of another (two loops
  // that touched, both sides of a line edge): those are closed now.
  this->DropStaleSides();
  open = static_cast<vtkIdType>(this->LiveCount);
  return open > 0 ? std::to_string(open) + " front side(s) could not be closed" : std::string();
}

//------------------------------------------------------------------------------
bool Front::FanFromCentre(const std::vector<int>& loop, const std::vector<Vec>& normals)
{
  // A loop that passes a point twice (a pinch) is split there into simple
  // loops first. Each becomes the triangles (p[i], p[i + 1], c) round a new
  // point c at its centre on the patch; made only if every loop has 3 to 16
  // sides (or 2 along an edge that is no line: nothing between them) and
  // every triangle faces along both the host normal at its c and its
  // points' normals, with no angle below FanSmallestAngle.
  std::vector<std::vector<int>> loops;
  std::vector<std::vector<Vec>> loopNormals;
  {
    std::vector<int> stack;
    std::vector<Vec> stackNormals;
    std::unordered_map<int, std::size_t> at;
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const int p = loop[i];
      const auto found = at.find(p);
      if (found == at.end())
      {
        at[p] = stack.size();
        stack.push_back(p);
        stackNormals.push_back(normals[i]);
        continue;
      }
      // The stretch from p's first visit to here closes on its own.
      const std::size_t j = found->second;
      loops.emplace_back(stack.begin() + static_cast<std::ptrdiff_t>(j), stack.end());
      loopNormals.emplace_back(
        stackNormals.begin() + static_cast<std::ptrdiff_t>(j), stackNormals.end());
      for (std::size_t k = j + 1; k < stack.size(); ++k)
      {
        at.erase(stack[k]);
      }
      stack.resize(j + 1);
      stackNormals.resize(j + 1);
      stackNormals[j] = normals[i]; // p now leaves along this visit's side
    }
    loops.push_back(stack);
    loopNormals.push_back(stackNormals);
  }
  std::vector<vtkRemeshHostPoint> centres(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const std::vector<int>& simple = loops[l];
    const std::size_t n = simple.size();
    if (n == 2 && !this->IsLineEdge(this->Locals[simple[0]].Global, this->Locals[simple[1]].Global))
    {
      continue; // two sides along one edge, facing each other
    }
    if (n < 3 || n > 16)
    {
      return false;
    }
    Vec centre(0, 0, 0);
    for (int p : simple)
    {
      centre = centre + this->Locals[p].X;
    }
    centre = centre * (1.0 / static_cast<double>(n));
    double reach = 0.0;
    for (int p : simple)
    {
      reach = std::max(reach, (this->Locals[p].X - centre).Norm());
    }
    centres[l] = this->Locator.Project(&centre.x, this->Locals[simple[0]].Face);
    if (centres[l].Face < 0 || (Vec(centres[l].X) - centre).Norm() > reach)
    {
      return false; // no point of the patch near the hole's centre (a thin part's other sheet)
    }
    Vec up;
    this->Locator.Normal(centres[l].Face, centres[l].Bary, &up.x);
    const Vec c(centres[l].X);
    for (std::size_t i = 0; i < n; ++i)
    {
      const Vec& ax = this->Locals[simple[i]].X;
      const Vec& bx = this->Locals[simple[(i + 1) % n]].X;
      const Vec normal = (bx - ax).Cross(c - ax);
      double smallest, largest;
      Angles(ax, bx, c, smallest, largest);
      if (normal.Dot(up) <= 0.0 ||
          normal.Dot(loopNormals[l][i] + loopNormals[l][(i + 1) % n]) <= 0.0 ||
          smallest < FanSmallestAngle)
      {
        return false;
      }
    }
  }
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const std::vector<int>& simple = loops[l];
    const std::size_t n = simple.size();
    if (n < 3)
    {
      continue;
    }
    this->FannedPoints.insert(this->FannedPoints.end(), simple.begin(), simple.end());
    const vtkIdType global = this->Locals[this->NewPoint(centres[l])].Global;
    ++this->Stats.FannedHoles;
    for (std::size_t i = 0; i < n; ++i)
    {
      this->AddTriangle(
        this->Locals[simple[i]].Global, this->Locals[simple[(i + 1) % n]].Global, global);
      ++this->Stats.EarClipped;
    }
  }
  return true;
}

//------------------------------------------------------------------------------
void Front::DropStaleSides()
{
  // A live side (a, b) says the region on the left of a -> b is unmeshed; if
  // a triangle already runs along a -> b, the side is stale.
  std::vector<int> stale;
  for (int id : this->LiveSideIds())
  {
    const Side& side = this->Sides[id];
    if (this->Used(this->Locals[side.A].Global, this->Locals[side.B].Global))
    {
      stale.push_back(id);
    }
  }
  for (int side : stale)
  {
    this->KillSide(side);
  }
}
} // namespace

//------------------------------------------------------------------------------
// The closed front's triangles of one patch must form a surface with the
// patch's boundary and topology: every edge on two triangles that run along
// it in opposite directions, except the initial sides, each on exactly one
// triangle that runs along it; and V - E + F as on the input.
vtkRemeshStatus vtkRemeshAdvancingFront::CheckPatchMesh(
  const std::vector<std::array<vtkIdType, 2>>& front,
  const std::vector<std::array<vtkIdType, 2>>& dropped,
  const std::vector<vtkIdType>& triangles,
  std::size_t first,
  long expected)
{
  // Flat sets (vtkRemeshEdgeSet): node-based maps here cost as much as a
  // tenth of the front on patches of many small triangles.
  const std::size_t count = triangles.size() / 3 - first;
  vtkRemeshEdgeSet directed;
  directed.Reserve(3 * count);
  const auto key = &Front::EdgeKey;
  for (std::size_t t = first; t < triangles.size() / 3; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (!directed.Insert(key(triangles[3 * t + k], triangles[3 * t + (k + 1) % 3])))
      {
        return { false, "its closed front leaves a fold or a hole" }; // a directed edge twice
      }
    }
  }
  vtkRemeshEdgeSet boundary;
  for (const auto& side : front)
  {
    if (side[0] != side[1])
    {
      boundary.Insert(key(side[0], side[1]));
    }
  }
  for (const auto& side : dropped)
  {
    boundary.Erase(key(side[0], side[1]));
  }
  long edges = 0;
  for (std::size_t t = first; t < triangles.size() / 3; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      const bool across = directed.Contains(key(b, a));
      if (!across && !boundary.Contains(key(a, b)))
      {
        return { false, "its closed front leaves a fold or a hole" };
      }
      edges += across ? (a < b ? 1 : 0) : 1;
    }
  }
  for (const auto& side : front)
  {
    if (side[0] != side[1] && boundary.Contains(key(side[0], side[1])) &&
        !directed.Contains(key(side[0], side[1])))
    {
      return { false, "its closed front misses part of its boundary" };
    }
  }
  std::vector<vtkIdType> vertices(triangles.begin() + 3 * first, triangles.end());
  std::sort(vertices.begin(), vertices.end());
  const long points =
    static_cast<long>(std::unique(vertices.begin(), vertices.end()) - vertices.begin());
  const long euler = points - edges + static_cast<long>(count);
  if (expected != VTK_LONG_MAX && euler != expected)
  {
    return { false,
      "its mesh has Euler characteristic " + std::to_string(euler) + " where the input patch has " +
        std::to_string(expected) };
  }
  return {};
}

//------------------------------------------------------------------------------
vtkRemeshStatus vtkRemeshAdvancingFront::Execute(vtkRemeshHostLocator& locator,
  const vtkRemeshSizingField& size,
  const std::vector<std::array<vtkIdType, 2>>& front,
  vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  Counts& counts) const
{
  Front state(locator, size, points, triangles, counts, *this);
  const std::size_t first = triangles.size() / 3;
  // The patch's area bounds the number of triangles the front can make.
  double area = 0.0;
  double low[3] = { VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, VTK_DOUBLE_MAX };
  double high[3] = { -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType f : locator.GetFaces())
  {
    double corner[3][3];
    for (int k = 0; k < 3; ++k)
    {
      double bary[3] = { 0, 0, 0 };
      bary[k] = 1.0;
      locator.Evaluate(f, bary, corner[k]);
      for (int c = 0; c < 3; ++c)
      {
        low[c] = std::min(low[c], corner[k][c]);
        high[c] = std::max(high[c], corner[k][c]);
      }
    }
    const Vec u = Vec(corner[1]) - Vec(corner[0]), v = Vec(corner[2]) - Vec(corner[0]);
    area += 0.5 * u.Cross(v).Norm();
  }
  if (!locator.GetFaces().empty())
  {
    state.SetBounds(low, high, area / (0.433 * size.LargestSize() * size.LargestSize()));
  }
  if (front.empty())
  {
    if (!state.Seed())
    {
      return { false, "the patch has no faces" };
    }
  }
  for (const auto& side : front)
  {
    state.AddSide(side[0], side[1], true);
  }
  const double h = size.LargestSize();
  const double smallest = std::max(size.MinimumSize, 0.5 * size.SmallestSize());
  const vtkIdType limit = counts.Triangles + 1000 + static_cast<vtkIdType>(front.size()) * 4 +
                          static_cast<vtkIdType>(10.0 * area / (0.433 * smallest * smallest));
  // The candidate checks of an ordinary patch look at fewer than 7 front
  // points and sides per triangle it may make (measured on the hardest
  // patches of the shared data); 200 is the most before it gives up.
  state.WorkLimit = 200.0 * static_cast<double>(limit - counts.Triangles);
  // Advance, close what is left by ear clipping; where the front is still
  // stuck, remove the triangles around it and advance again, over a wider
  // region each round.
  std::string problem;
  // Developer aid: DSR_FRONT_DUMP=prefix writes each stuck front (triangles
  // and live sides) as prefix<patch>_<stage>.vtk (legacy VTK, ASCII), and
  // says on stderr why a closed one was refused and why each loop the hole
  // closing leaves stays open; DSR_FRONT_DUMP_NEAR=k keeps
  // only the triangles within k grid cells of a live side (large patches).
  const char* dumpPrefix = std::getenv("DSR_FRONT_DUMP");
  auto dump = [&](const std::string& stage)
  {
    if (dumpPrefix && state.LiveSides() > 0)
    {
      state.Dump(std::string(dumpPrefix) + std::to_string(this->Patch) + "_" + stage + ".vtk");
    }
  };
  // Why Advance() stopped short (stopped, over its work or triangle limit).
  auto notConverged = [&]() -> vtkRemeshStatus
  {
    if (state.Aborted)
    {
      return { false, "aborted" };
    }
    if (state.OutOfWork)
    {
      ++counts.OutOfWork;
      return { false,
        "the front did not converge (its checks went over " +
          std::to_string(static_cast<long long>(state.WorkLimit)) +
          " point and side tests: front points crowd together far closer than the size)" };
    }
    return { false,
      "the front did not converge (more than " + std::to_string(limit) + " triangles)" };
  };
  const int rounds = 6;
  for (int round = 0; round < rounds; ++round)
  {
    if (!state.Advance(limit))
    {
      return notConverged();
    }
    // Small holes close by ear clipping at once; larger ones only at the end.
    if (state.LiveSides() > 0 && round + 1 < rounds)
    {
      state.CloseHoles(12);
      dump("closed" + std::to_string(round));
    }
    dump("advanced" + std::to_string(round));
    // Every reopening is followed by an advance.
    const double scale =
      round < static_cast<int>(this->ReopenScales.size()) ? this->ReopenScales[round] : 1.0;
    if (state.LiveSides() == 0 || round + 1 == rounds || !state.Reopen((1.0 + round) * h, scale))
    {
      break;
    }
    ++counts.Reopened;
  }
  dump("final");
  // Closing one hole may free another (a spike whose tip it shared): again
  // while that helps; false (the stuck line points noted) if some stay open.
  auto closeAll = [&]()
  {
    std::size_t live = state.LiveSides() + 1;
    while (state.LiveSides() > 0 && state.LiveSides() < live)
    {
      live = state.LiveSides();
      problem = state.CloseHoles(static_cast<std::size_t>(-1));
    }
    if (!problem.empty() && this->StuckLinePoints)
    {
      state.AppendStuckLinePoints(*this->StuckLinePoints);
    }
    return problem.empty();
  };
  const bool closed = closeAll();
  dump("unclosed");
  if (!closed)
  {
    return { false, problem };
  }
  vtkRemeshStatus checked =
    CheckPatchMesh(front, state.Dropped, triangles, first, this->ExpectedEulerCharacteristic);
  if (checked.Ok && this->RejectTurnedTriangles)
  {
    std::vector<int> corners;
    vtkIdType turned = state.CountTurnedTriangles(&corners);
    // A closed front with a few triangles turned over: the triangles round
    // them are removed and the front advances again there, over a wider
    // region each time (a repair of the spot, not of the whole patch).
    const int repairs = 3;
    for (int repair = 0; repair < repairs && turned > 0 && checked.Ok; ++repair)
    {
      if (!state.Reopen((1.0 + repair) * h, 1.0, &corners))
      {
        break;
      }
      ++counts.Reopened; // the patch's mesh is checked for crossings then
      ++counts.TurnRepairs;
      if (!state.Advance(limit))
      {
        return notConverged();
      }
      state.CloseHoles(12);
      if (!closeAll())
      {
        return { false, problem };
      }
      checked =
        CheckPatchMesh(front, state.Dropped, triangles, first, this->ExpectedEulerCharacteristic);
      corners.clear();
      turned = state.CountTurnedTriangles(&corners);
    }
    if (checked.Ok && turned > 0)
    {
      checked = { false,
        "its mesh has " + std::to_string(turned) + " triangle(s) turned against the surface" };
      // The front was stuck at them: their line points go where an open
      // front's would, so an inner line there may be given up.
      if (this->StuckLinePoints)
      {
        state.AppendLinePoints(corners, *this->StuckLinePoints);
      }
    }
  }
  if (!checked.Ok && this->StuckLinePoints)
  {
    // A mesh that closed only with fans and fails its check (a fan across a
    // pinch can change the topology) was stuck at them: the inner lines
    // there may be given up as where an open front stops.
    state.AppendLinePoints(state.FannedPoints, *this->StuckLinePoints);
  }
  if (!checked.Ok && dumpPrefix)
  {
    state.Dump(std::string(dumpPrefix) + std::to_string(this->Patch) + "_rejected.vtk");
    std::cerr << "DSR_FRONT_DUMP: patch " << this->Patch << " rejected: " << checked.Message
              << "\n";
  }
  return checked;
}
