// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Line discretisation (Löhner 1996, §3, first step).
 *
 * Passes:
 *   1. segment counts: n = round(integral of ds / h) per line, at least 1
 *      (3 for a closed line); then every patch loop with fewer than three
 *      segments gets more on the line that bends most away from its chord
 *      (else the longest), so that the loop encloses area: a fin triangle
 *      on a non-manifold edge has two lines between the same two corners,
 *      and splitting the straight one would give a front of zero area;
 *      a loop of three segments whose triangle has an angle above 130
 *      degrees (a sliver face between lines) splits the line of one
 *      segment opposite that corner at the foot of the altitude (two right
 *      angles instead of one cap);
 *      and of lines of one segment between the same two corners all but
 *      the straightest take an inner point (else they are one chord);
 *   2. points: corners once, then the inner points of every line at equal
 *      steps of the integral of 1/h, each on a host edge with its parameter;
 *      a line split only to open its loop takes its one inner point at its
 *      host vertex farthest from the chord;
 *   3. a point at every non-manifold vertex, also on no line (pinch corners);
 *   4. chords that enclose a point: where a chord and its line's host path
 *      between the chord's ends enclose a point of another line (or of the
 *      same line elsewhere), as where a line runs beside a bent one closer
 *      than the bent one's sagitta, the two discretised lines would cross
 *      and the patch between them could not be meshed. The chord is split
 *      at its host vertex farthest from it, until no chord encloses a point
 *      (each split takes a host vertex of the line, so it ends).
 */
#include "vtkRemeshLineDiscretization.h"

#include "vtkRemeshHostSurface.h"
#include "vtkRemeshSizingField.h"

#include "vtkRemeshVector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>

namespace
{
//------------------------------------------------------------------------------
double Distance(const double* a, const double* b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

//------------------------------------------------------------------------------
void LocateAtVertex(const vtkRemeshHostSurface& host,
  vtkIdType vertex,
  vtkIdType& face,
  double bary[3])
{
  face = host.VertexFaces.GetRow(vertex)[0];
  const vtkIdType* corners = host.Triangles.data() + 3 * face;
  for (int k = 0; k < 3; ++k)
  {
    bary[k] = corners[k] == vertex ? 1.0 : 0.0;
  }
}

//------------------------------------------------------------------------------
// The inner vertex of a line farthest from its chord (index into Vertices,
// 0 if the line has none) and that distance.
std::size_t FarthestFromChord(
  const vtkRemeshHostSurface& host, const std::vector<vtkIdType>& vertices, double& distance)
{
  distance = 0.0;
  std::size_t farthest = 0;
  const double* a = host.GetPoint(vertices.front());
  const double* b = host.GetPoint(vertices.back());
  const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double ab2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  for (std::size_t i = 1; i + 1 < vertices.size(); ++i)
  {
    const double* x = host.GetPoint(vertices[i]);
    const double ax[3] = { x[0] - a[0], x[1] - a[1], x[2] - a[2] };
    const double t = ab2 > 0.0
      ? std::min(1.0, std::max(0.0, (ax[0] * ab[0] + ax[1] * ab[1] + ax[2] * ab[2]) / ab2))
      : 0.0;
    const double foot[3] = { a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2] };
    const double d = Distance(x, foot);
    if (d > distance)
    {
      distance = d;
      farthest = i;
    }
  }
  return farthest;
}

//------------------------------------------------------------------------------
// The vertex of `path` farthest from the line through a and b (its index;
// path.size() if there is none) and that distance in `off`; vertices closer
// than `keepAway` to a or b are passed over.
std::size_t FarthestOffChord(const vtkRemeshVector& a,
  const vtkRemeshVector& b,
  const std::vector<vtkRemeshVector>& path,
  double keepAway,
  double& off)
{
  using Vec = vtkRemeshVector;
  const Vec u = (b - a).Unit();
  std::size_t farthest = path.size();
  off = -1.0;
  for (std::size_t k = 0; k < path.size(); ++k)
  {
    const Vec e = path[k] - a;
    const double distance = (e - u * e.Dot(u)).Norm();
    if (distance > off && e.Norm() >= keepAway && (path[k] - b).Norm() >= keepAway)
    {
      off = distance;
      farthest = k;
    }
  }
  return farthest;
}

//------------------------------------------------------------------------------
// The region that the chord from a to b and the host path between them (the
// polygon a, path..., b) enclose, seen in the plane of the chord and the
// path's farthest vertex (its frame found once per chord); points farther
// off that plane than the path's bend are not in it.
class Lens
{
public:
  using Vec = vtkRemeshVector;
  Lens(const Vec& a, const Vec& b, const std::vector<Vec>& path)
    : A(a)
    , B(b)
    , Path(path)
  {
    this->Length = (b - a).Norm();
    if (!(this->Length > 0.0))
    {
      return;
    }
    this->U = (b - a) * (1.0 / this->Length);
    const std::size_t farthest = FarthestOffChord(a, b, path, 0.0, this->Bend);
    if (farthest == path.size() || !(this->Bend > 1e-9 * this->Length))
    {
      return; // a straight path: no region
    }
    const Vec e = path[farthest] - a;
    this->W = (e - this->U * e.Dot(this->U)) * (1.0 / this->Bend);
    this->N = this->U.Cross(this->W);
    this->Open = true;
  }

  bool Contains(const Vec& x) const
  {
    const Vec r = x - this->A;
    if (!this->Open || std::fabs(r.Dot(this->N)) > this->Bend ||
      r.Dot(this->W) <= 1e-9 * this->Length)
    {
      return false;
    }
    // Crossings of the polygon's edges by the ray from x along +U.
    const double px = r.Dot(this->U), py = r.Dot(this->W);
    bool inside = false;
    auto crossing = [&](const Vec& p, const Vec& q)
    {
      const double p1 = (p - this->A).Dot(this->U), p2 = (p - this->A).Dot(this->W);
      const double q1 = (q - this->A).Dot(this->U), q2 = (q - this->A).Dot(this->W);
      if ((p2 > py) != (q2 > py))
      {
        const double at = p1 + (py - p2) * (q1 - p1) / (q2 - p2);
        inside = at > px ? !inside : inside;
      }
    };
    Vec previous = this->A;
    for (const Vec& v : this->Path)
    {
      crossing(previous, v);
      previous = v;
    }
    crossing(previous, this->B);
    crossing(this->B, this->A);
    return inside;
  }

private:
  Vec A, B;
  const std::vector<Vec>& Path;
  double Length = 0.0;
  double Bend = 0.0;
  Vec U{ 0, 0, 0 }, W{ 0, 0, 0 }, N{ 0, 0, 0 };
  bool Open = false; ///< the path bends away from the chord
};

//------------------------------------------------------------------------------
// Whether x lies within `tolerance` of the polyline a, path..., b.
bool NearPath(const vtkRemeshVector& a,
  const vtkRemeshVector& b,
  const std::vector<vtkRemeshVector>& path,
  const vtkRemeshVector& x,
  double tolerance)
{
  using Vec = vtkRemeshVector;
  auto near = [&](const Vec& p, const Vec& q)
  {
    const Vec d = q - p;
    const double d2 = d.Dot(d);
    const double t = d2 > 0.0 ? std::min(1.0, std::max(0.0, (x - p).Dot(d) / d2)) : 0.0;
    return (x - (p + d * t)).Norm() < tolerance;
  };
  Vec previous = a;
  for (const Vec& v : path)
  {
    if (near(previous, v))
    {
      return true;
    }
    previous = v;
  }
  return near(previous, b);
}

//------------------------------------------------------------------------------
// Point ids in cubic cells `Width` wide.
class PointBuckets
{
public:
  explicit PointBuckets(double width)
    : Width(width)
  {
  }
  void Add(vtkIdType id, const vtkRemeshVector& x)
  {
    this->Cells[this->Key(this->Cell(x.x), this->Cell(x.y), this->Cell(x.z))].push_back(id);
  }
  /// Whether `test` holds for a point in the cells that the box from `low`
  /// to `high` touches (stops at the first).
  template <typename Test>
  bool Any(const vtkRemeshVector& low, const vtkRemeshVector& high, Test test) const
  {
    for (long i = this->Cell(low.x); i <= this->Cell(high.x); ++i)
    {
      for (long j = this->Cell(low.y); j <= this->Cell(high.y); ++j)
      {
        for (long k = this->Cell(low.z); k <= this->Cell(high.z); ++k)
        {
          const auto found = this->Cells.find(this->Key(i, j, k));
          if (found != this->Cells.end() &&
            std::any_of(found->second.begin(), found->second.end(), test))
          {
            return true;
          }
        }
      }
    }
    return false;
  }

private:
  long Cell(double v) const { return static_cast<long>(std::floor(v / this->Width)); }
  // The size grid's packing (21 bits per axis): far cells may share a key,
  // which only adds candidates.
  static std::uint64_t Key(long i, long j, long k) { return vtkRemeshSizeGrid::Key(i, j, k); }
  double Width;
  std::unordered_map<std::uint64_t, std::vector<vtkIdType>> Cells;
};
} // namespace

//------------------------------------------------------------------------------
void vtkRemeshLineDiscretization::LocateOnEdge(const vtkRemeshHostSurface& host,
  vtkIdType edge,
  vtkIdType from,
  double t,
  vtkIdType& face,
  double bary[3])
{
  face = host.EdgeFaces.GetRow(edge)[0];
  const vtkIdType* corners = host.Triangles.data() + 3 * face;
  bary[0] = bary[1] = bary[2] = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    if (corners[k] == from)
    {
      bary[k] += 1.0 - t;
    }
    else if (corners[k] == host.Edges[edge][0] || corners[k] == host.Edges[edge][1])
    {
      bary[k] += t;
    }
  }
}

//------------------------------------------------------------------------------
std::size_t vtkRemeshLineDiscretization::FindSegment(const vtkRemeshHostSurface& host,
  const vtkRemeshLine& line,
  const double x[3],
  std::size_t first,
  double tolerance,
  double& t)
{
  std::size_t best = first;
  double bestDistance = VTK_DOUBLE_MAX;
  t = 0.0;
  for (std::size_t i = first; i + 1 < line.Vertices.size(); ++i)
  {
    const double* a = host.GetPoint(line.Vertices[i]);
    const double* b = host.GetPoint(line.Vertices[i + 1]);
    const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double ax[3] = { x[0] - a[0], x[1] - a[1], x[2] - a[2] };
    const double len2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    const double along = len2 > 0.0
      ? std::min(1.0, std::max(0.0, (ax[0] * ab[0] + ax[1] * ab[1] + ax[2] * ab[2]) / len2))
      : 0.0;
    const double foot[3] = { a[0] + ab[0] * along, a[1] + ab[1] * along, a[2] + ab[2] * along };
    const double d = Distance(foot, x);
    if (d < bestDistance)
    {
      bestDistance = d;
      best = i;
      t = along;
    }
    if (d <= tolerance)
    {
      break;
    }
  }
  return best;
}

namespace
{
/// The integral of 1 / h(x) along a-b: the number of target sizes it spans
/// (sampled every quarter cell where a grid makes the size vary).
double InverseSizeIntegral(const vtkRemeshSizingField& size, const double* a, const double* b)
{
  const double ds = Distance(a, b);
  const int n = size.Grid ? std::max(1, static_cast<int>(std::ceil(ds / (0.25 * size.Grid->Cell)))) : 1;
  double sum = 0.0;
  for (int k = 0; k < n; ++k)
  {
    const double t = (k + 0.5) / n;
    const double x[3] = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
      a[2] + t * (b[2] - a[2]) };
    sum += (ds / n) / size.Size(x);
  }
  return sum;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshLinePoints vtkRemeshLineDiscretization::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const vtkRemeshSizingField& size,
  vtkRemeshMeshPoints& points) const
{
  vtkRemeshLinePoints result;
  const std::size_t numberOfLines = features.Lines.size();

  // 1. Segment counts.
  std::vector<vtkIdType> segments(numberOfLines, 1);
  std::vector<double> lengths(numberOfLines, 0.0);
  std::vector<double> bends(numberOfLines, 0.0); // farthest host vertex from the chord
  for (std::size_t l = 0; l < numberOfLines; ++l)
  {
    const auto& line = features.Lines[l];
    FarthestFromChord(host, line.Vertices, bends[l]);
    double integral = 0.0;
    for (std::size_t i = 0; i + 1 < line.Vertices.size(); ++i)
    {
      const double* a = host.GetPoint(line.Vertices[i]);
      const double* b = host.GetPoint(line.Vertices[i + 1]);
      lengths[l] += Distance(a, b);
      integral += InverseSizeIntegral(size, a, b);
    }
    segments[l] = std::max<vtkIdType>(line.Closed ? 3 : 1, std::llround(integral));
  }
  // Loops of two or more lines first: a slit (one line out and back, as a
  // non-manifold edge inside a patch) may split its straight line only after
  // the fin on its other side has split its bent one.
  std::vector<char> opened(numberOfLines, 0);
  for (const bool slits : { false, true })
  {
    for (const auto& patchLoops : patches.Loops)
    {
      for (const auto& loop : patchLoops)
      {
        const bool slit = std::all_of(loop.begin(), loop.end(),
          [&](const vtkRemeshLineUse& use) { return use.Line == loop.front().Line; });
        if (loop.empty() || slit != slits)
        {
          continue;
        }
        vtkIdType total = 0;
        std::size_t longest = 0;
        std::size_t bent = 0;
        double bentMost = 0.0;
        for (std::size_t k = 0; k < loop.size(); ++k)
        {
          const vtkIdType line = loop[k].Line;
          total += segments[line];
          longest = lengths[line] > lengths[loop[longest].Line] ? k : longest;
          if (bends[line] > bentMost)
          {
            bentMost = bends[line];
            bent = k;
          }
        }
        if (total < 3)
        {
          const vtkIdType line = loop[bentMost > 0.0 ? bent : longest].Line;
          segments[line] += 3 - total;
          opened[line] = segments[line] == 2 && bentMost > 0.0;
        }
      }
    }
  }

  // A patch whose loop has three segments in all (three lines of one
  // segment, or a line opened at its bend and one of one segment), whose
  // triangle has an angle above 130 degrees (a sliver face of a CAD
  // tessellation between ridges), could only be one cap: the line of one
  // segment opposite that corner takes a point where the altitude from it
  // meets the line (nearest on its host path), so the patch becomes two
  // triangles with right angles there. Only where the foot lies well inside
  // the chord.
  std::vector<double> splitAlong(numberOfLines, -1.0); // i + t on the host path
  const double obtuse = std::cos(130.0 / 180.0 * 3.141592653589793);
  for (const auto& patchLoops : patches.Loops)
  {
    for (const auto& loop : patchLoops)
    {
      // The loop's points in order, each with the line of the segment that
      // starts there (-1 for the second half of an opened line).
      std::vector<std::pair<vtkIdType, vtkIdType>> corners; // host vertex, line
      bool simple = true;
      for (const vtkRemeshLineUse& use : loop)
      {
        const auto& line = features.Lines[use.Line];
        const vtkIdType start = use.Reversed ? line.Vertices.back() : line.Vertices.front();
        if (line.Closed || segments[use.Line] > 2 || (segments[use.Line] == 2 && !opened[use.Line]))
        {
          simple = false;
          break;
        }
        if (segments[use.Line] == 1)
        {
          corners.emplace_back(start, use.Line);
          continue;
        }
        double deviation;
        const vtkIdType bend = line.Vertices[FarthestFromChord(host, line.Vertices, deviation)];
        corners.emplace_back(start, -1);
        corners.emplace_back(bend, -1);
      }
      if (!simple || corners.size() != 3)
      {
        continue;
      }
      for (int k = 0; k < 3; ++k)
      {
        // Segment k runs from corner k to corner k + 1; corner k + 2 faces it.
        const vtkIdType lineId = corners[k].second;
        if (lineId < 0 || splitAlong[lineId] >= 0.0)
        {
          continue;
        }
        const vtkRemeshVector b(host.GetPoint(corners[k].first));
        const vtkRemeshVector c(host.GetPoint(corners[(k + 1) % 3].first));
        const vtkRemeshVector a(host.GetPoint(corners[(k + 2) % 3].first));
        const vtkRemeshVector ab = b - a, ac = c - a, bc = c - b;
        const double lengths2 = ab.Dot(ab) * ac.Dot(ac);
        if (!(lengths2 > 0.0) || ab.Dot(ac) > obtuse * std::sqrt(lengths2))
        {
          continue;
        }
        const double foot = (a - b).Dot(bc) / bc.Dot(bc);
        if (!(foot > 0.15 && foot < 0.85))
        {
          continue;
        }
        // The foot, then the nearest point of the line's host path.
        const vtkRemeshVector x = b + bc * foot;
        const auto& vertices = features.Lines[lineId].Vertices;
        double best = VTK_DOUBLE_MAX;
        for (std::size_t i = 0; i + 1 < vertices.size(); ++i)
        {
          const vtkRemeshVector p(host.GetPoint(vertices[i]));
          const vtkRemeshVector d = vtkRemeshVector(host.GetPoint(vertices[i + 1])) - p;
          const double span = d.Dot(d);
          const double t = span > 0.0 ? std::min(1.0, std::max(0.0, (x - p).Dot(d) / span)) : 0.0;
          const vtkRemeshVector r = p + d * t - x;
          if (r.Dot(r) < best)
          {
            best = r.Dot(r);
            splitAlong[lineId] = static_cast<double>(i) + t;
          }
        }
        const double end = static_cast<double>(vertices.size() - 1);
        if (!(splitAlong[lineId] > 1e-9 && splitAlong[lineId] < end - 1e-9))
        {
          splitAlong[lineId] = -1.0; // at a corner: nothing to split
          continue;
        }
        segments[lineId] = 2;
      }
    }
  }

  // Two lines of one segment between the same two corners would be the same
  // chord: where they bound one patch on both sides of a face that is not
  // its own (a scan's one-face hole between two ridge corners, which the
  // patch's loop passes round on its way), that patch's boundary would run
  // twice along one edge. All but the straightest of them take an inner
  // point, at their host vertex farthest from the chord.
  {
    std::vector<std::pair<std::pair<vtkIdType, vtkIdType>, std::size_t>> single;
    for (std::size_t l = 0; l < numberOfLines; ++l)
    {
      const auto& vertices = features.Lines[l].Vertices;
      if (segments[l] == 1 && !features.Lines[l].Closed)
      {
        single.push_back({ std::minmax(vertices.front(), vertices.back()), l });
      }
    }
    std::sort(single.begin(), single.end());
    for (std::size_t i = 0, j = 0; i < single.size(); i = j)
    {
      std::size_t straightest = single[i].second;
      for (j = i + 1; j < single.size() && single[j].first == single[i].first; ++j)
      {
        straightest = bends[single[j].second] < bends[straightest] ? single[j].second : straightest;
      }
      for (std::size_t k = i; k < j && j - i > 1; ++k)
      {
        const std::size_t line = single[k].second;
        if (line != straightest && bends[line] > 0.0)
        {
          segments[line] = 2;
          opened[line] = 1;
        }
      }
    }
  }

  // 2. Points: corners, then the inner points of each line.
  result.CornerPoint.assign(host.GetNumberOfPoints(), -1);
  auto cornerPoint = [&](vtkIdType vertex)
  {
    if (result.CornerPoint[vertex] < 0)
    {
      vtkIdType face;
      double bary[3];
      LocateAtVertex(host, vertex, face, bary);
      result.CornerPoint[vertex] =
        points.Add(host.GetPoint(vertex), face, bary, vtkRemeshPointKind::Corner, vertex);
    }
    return result.CornerPoint[vertex];
  };
  result.Points.resize(numberOfLines);
  // Per line point: where it is along the line's host vertices (i + t on
  // the segment from vertex i to i + 1).
  std::vector<std::vector<double>> along(numberOfLines);
  for (std::size_t l = 0; l < numberOfLines; ++l)
  {
    const auto& line = features.Lines[l];
    auto& ids = result.Points[l];
    ids.push_back(cornerPoint(line.Vertices.front()));
    along[l].push_back(0.0);
    // Cumulative integral of 1/h at the line's host vertices.
    std::vector<double> integral(line.Vertices.size(), 0.0);
    for (std::size_t i = 0; i + 1 < line.Vertices.size(); ++i)
    {
      const double* a = host.GetPoint(line.Vertices[i]);
      const double* b = host.GetPoint(line.Vertices[i + 1]);
      integral[i + 1] = integral[i] + InverseSizeIntegral(size, a, b);
    }
    const double step = integral.back() / static_cast<double>(segments[l]);
    std::size_t i = 0;
    if (opened[l])
    {
      double deviation;
      const std::size_t k = FarthestFromChord(host, line.Vertices, deviation);
      vtkIdType face;
      double bary[3];
      LocateOnEdge(host, line.Edges[k], line.Vertices[k], 0.0, face, bary);
      ids.push_back(points.Add(host.GetPoint(line.Vertices[k]), face, bary,
        vtkRemeshPointKind::Line, static_cast<vtkIdType>(l)));
      along[l].push_back(static_cast<double>(k));
    }
    // A line point at parameter t of the host segment from vertex k to k + 1.
    auto addOnSegment = [&](std::size_t k, double t)
    {
      const double* a = host.GetPoint(line.Vertices[k]);
      const double* b = host.GetPoint(line.Vertices[k + 1]);
      const double x[3] = {
        a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])
      };
      vtkIdType face;
      double bary[3];
      LocateOnEdge(host, line.Edges[k], line.Vertices[k], t, face, bary);
      ids.push_back(points.Add(x, face, bary, vtkRemeshPointKind::Line, static_cast<vtkIdType>(l)));
      along[l].push_back(static_cast<double>(k) + t);
    };
    const bool atFoot = splitAlong[l] >= 0.0 && segments[l] == 2 && !opened[l];
    if (atFoot)
    {
      const std::size_t k =
        std::min(static_cast<std::size_t>(splitAlong[l]), line.Vertices.size() - 2);
      addOnSegment(k, splitAlong[l] - static_cast<double>(k));
    }
    for (vtkIdType s = 1; s < segments[l] && !opened[l] && !atFoot; ++s)
    {
      const double target = step * static_cast<double>(s);
      while (i + 2 < integral.size() && integral[i + 1] < target)
      {
        ++i;
      }
      const double span = integral[i + 1] - integral[i];
      addOnSegment(
        i, span > 0.0 ? std::min(1.0, std::max(0.0, (target - integral[i]) / span)) : 0.0);
    }
    ids.push_back(cornerPoint(line.Vertices.back()));
    along[l].push_back(static_cast<double>(line.Vertices.size() - 1));
  }
  // 3. Non-manifold vertices (where parts of the surface touch): a point
  // even when on no line, which every patch around must keep.
  for (vtkIdType v = 0; v < host.GetNumberOfPoints(); ++v)
  {
    if ((features.CornerReasons[v] & vtkRemeshCornerNonManifold) &&
      host.VertexFaces.GetRowSize(v) > 0)
    {
      result.PinchCorners.push_back(v);
      cornerPoint(v);
    }
  }
  result.SplitChords =
    SplitChordsAroundPoints(host, features, size.LargestSize(), points, along, result);
  return result;
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshLineDiscretization::SplitChordsAroundPoints(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  double h,
  vtkRemeshMeshPoints& points,
  std::vector<std::vector<double>>& along,
  vtkRemeshLinePoints& result)
{
  using Vec = vtkRemeshVector;
  if (!(h > 0.0))
  {
    return 0;
  }
  // Lines given up before the discretisation (dangling ridges pruned,
  // ridges round small patches suppressed) no longer own their edges; their
  // points bound no patch.
  auto kept = [&](std::size_t l)
  {
    const auto& edges = features.Lines[l].Edges;
    return !edges.empty() && features.EdgeLine[edges.front()] == static_cast<vtkIdType>(l);
  };
  PointBuckets buckets(h);
  for (vtkIdType p = 0; p < points.GetNumberOfPoints(); ++p)
  {
    if (points.Kind[p] != vtkRemeshPointKind::Line || kept(static_cast<std::size_t>(points.Owner[p])))
    {
      buckets.Add(p, Vec(points.GetPoint(p)));
    }
  }
  vtkIdType splits = 0;
  std::vector<Vec> path;
  for (bool again = true; again;)
  {
    again = false;
    for (std::size_t l = 0; l < features.Lines.size(); ++l)
    {
      if (!kept(l))
      {
        continue;
      }
      const auto& line = features.Lines[l];
      auto& ids = result.Points[l];
      auto& at = along[l];
      // Only a point of a line that bounds a patch with this one (or a
      // corner) can make that patch's boundary cross itself.
      auto sharesPatch = [&](vtkIdType p)
      {
        if (points.Kind[p] != vtkRemeshPointKind::Line)
        {
          return true;
        }
        const auto& mine = line.Patches;
        const auto& theirs = features.Lines[points.Owner[p]].Patches;
        return std::find_first_of(mine.begin(), mine.end(), theirs.begin(), theirs.end()) !=
          mine.end();
      };
      for (std::size_t j = 0; j + 1 < ids.size();)
      {
        // The host vertices strictly between the chord's two ends.
        const auto first = static_cast<std::size_t>(std::floor(at[j])) + 1;
        const auto last = static_cast<std::size_t>(std::ceil(at[j + 1])) - 1;
        if (first > last || last >= line.Vertices.size())
        {
          ++j;
          continue;
        }
        const Vec a(points.GetPoint(ids[j])), b(points.GetPoint(ids[j + 1]));
        path.clear();
        Vec low = a, high = a;
        auto grow = [&](const Vec& x)
        {
          low = Vec(std::min(low.x, x.x), std::min(low.y, x.y), std::min(low.z, x.z));
          high = Vec(std::max(high.x, x.x), std::max(high.y, x.y), std::max(high.z, x.z));
        };
        grow(b);
        for (std::size_t k = first; k <= last; ++k)
        {
          path.emplace_back(host.GetPoint(line.Vertices[k]));
          grow(path.back());
        }
        // A point within h/100 of the host path touches the line (two lines
        // that nearly meet) rather than lies across the chord: a split
        // there would put two points on top of each other.
        const Lens lens(a, b, path);
        const bool enclosed = buckets.Any(low, high,
          [&](vtkIdType p)
          {
            const Vec x(points.GetPoint(p));
            return p != ids[j] && p != ids[j + 1] && sharesPatch(p) && lens.Contains(x) &&
              !NearPath(a, b, path, x, 0.01 * h);
          });
        // Split at the path's vertex farthest from the chord (none within
        // h/100 of the chord's ends, which would double a point).
        double off = 0.0;
        const std::size_t onPath =
          enclosed ? FarthestOffChord(a, b, path, 0.01 * h, off) : path.size();
        if (onPath == path.size())
        {
          ++j;
          continue;
        }
        const std::size_t farthest = first + onPath;
        vtkIdType face;
        double bary[3];
        LocateOnEdge(host, line.Edges[farthest], line.Vertices[farthest], 0.0, face, bary);
        const vtkIdType added = points.Add(host.GetPoint(line.Vertices[farthest]), face, bary,
          vtkRemeshPointKind::Line, static_cast<vtkIdType>(l));
        ids.insert(ids.begin() + static_cast<std::ptrdiff_t>(j + 1), added);
        at.insert(at.begin() + static_cast<std::ptrdiff_t>(j + 1), static_cast<double>(farthest));
        buckets.Add(added, Vec(points.GetPoint(added)));
        ++splits;
        again = true; // the new point may lie in another line's chord
      }
    }
  }
  return splits;
}
