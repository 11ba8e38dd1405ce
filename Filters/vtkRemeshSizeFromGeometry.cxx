// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshSizeFromGeometry.h"

#include "vtkMath.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshSizingField.h"
#include "vtkRemeshSurfaceTurns.h"
#include "vtkRemeshVector.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <unordered_map>
#include <unordered_set>

namespace
{
using Vec = vtkRemeshVector;

/// The grid while it is built: cells h/2 wide, nodes at their corners.
class GridBuilder
{
public:
  GridBuilder(const std::array<double, 6>& bounds, double cell)
  {
    this->Grid = std::make_shared<vtkRemeshSizeGrid>();
    this->Grid->Cell = cell;
    for (int c = 0; c < 3; ++c)
    {
      this->Grid->Origin[c] = bounds[2 * c] - 2.0 * cell;
    }
  }

  void CellOf(const double* x, long ijk[3]) const
  {
    for (int c = 0; c < 3; ++c)
    {
      ijk[c] = static_cast<long>(std::floor((x[c] - this->Grid->Origin[c]) / this->Grid->Cell));
    }
  }

  /// Stores the corners of x's cell (ratio 1 where new).
  void Touch(const double* x)
  {
    long ijk[3];
    this->CellOf(x, ijk);
    for (int k = 0; k < 8; ++k)
    {
      this->Grid->Nodes.try_emplace(
        vtkRemeshSizeGrid::Key(ijk[0] + (k & 1), ijk[1] + ((k >> 1) & 1), ijk[2] + ((k >> 2) & 1)),
        1.0f);
    }
  }

  /// A source: the corners of x's cell ask for at most `ratio`, plus
  /// `growth` per unit distance from x.
  void Splat(const double* x, double ratio, double growth)
  {
    long ijk[3];
    this->CellOf(x, ijk);
    for (int k = 0; k < 8; ++k)
    {
      const long n[3] = { ijk[0] + (k & 1), ijk[1] + ((k >> 1) & 1), ijk[2] + ((k >> 2) & 1) };
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        const double offset = this->Grid->Origin[c] + n[c] * this->Grid->Cell - x[c];
        d2 += offset * offset;
      }
      const auto value = static_cast<float>(ratio + growth * std::sqrt(d2));
      float& node = this->Grid->Nodes[vtkRemeshSizeGrid::Key(n[0], n[1], n[2])];
      node = (node == 0.0f) ? value : std::min(node, value);
    }
  }

  std::shared_ptr<vtkRemeshSizeGrid> Grid;
};

} // namespace

//------------------------------------------------------------------------------
std::shared_ptr<const vtkRemeshSizeGrid> vtkRemeshSizeFromGeometry::Execute(
  const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const std::vector<char>& pruned,
  double h,
  Counts& counts) const
{
  counts = Counts();
  const vtkIdType numberOfFaces = host.GetNumberOfFaces();
  if (!(h > 0.0) || numberOfFaces == 0)
  {
    return nullptr;
  }
  // Cells h/2 wide, fewer than 2^21 - 8 along any axis (the grid's keys).
  const double cell = vtkRemeshSurfaceTurns::CellWidth(host, h);
  const double floor = std::max(1e-3, std::min(1.0, this->Floor));
  GridBuilder builder(host.Bounds, cell);
  std::vector<std::pair<Vec, double>> sources;
  auto addSource = [&](const Vec& x, double ratio, vtkIdType& count)
  {
    if (ratio < 1.0)
    {
      sources.emplace_back(x, std::max(floor, ratio));
      ++count;
    }
  };
  // Sources along a segment, every half cell, ends included.
  auto addSegment = [&](const Vec& a, const Vec& b, double ratio, vtkIdType& count)
  {
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).Norm() / (0.5 * cell))));
    for (int k = 0; k <= n; ++k)
    {
      addSource(a + (b - a) * (static_cast<double>(k) / n), ratio, count);
    }
  };
  // 1. Curvature inside patches, between groups of faces (per cell, patch
  // and edge-connected piece).
  const double turn = vtkMath::RadiansFromDegrees(this->TurnAngle);
  const double surfaceChord = this->SurfaceChordTolerance;
  if (turn > 0.0 || surfaceChord > 0.0)
  {
    for (const vtkRemeshSurfaceTurns::Turn& bend :
      vtkRemeshSurfaceTurns::Execute(host, features, patches, pruned, builder.Grid->Origin, cell)
        .Turns)
    {
      const Vec a(host.GetPoint(host.Edges[bend.Edge][0]));
      const Vec b(host.GetPoint(host.Edges[bend.Edge][1]));
      const double phi = bend.Angle, d = bend.Distance;
      double ratio = turn > 0.0 ? turn * d / (phi * h) : 1.0;
      if (surfaceChord > 0.0)
      {
        ratio = std::min(ratio, std::sqrt(6.0 * surfaceChord * d / (phi * h)));
      }
      if (ratio < 1.0)
      {
        addSegment(a, b, ratio, counts.CurvatureSources);
      }
    }
  }

  // 2. Bent lines: the chords may leave them by ChordTolerance h.
  if (this->ChordTolerance > 0.0)
  {
    const double window = 0.25 * h;
    for (std::size_t l = 0; l < features.Lines.size(); ++l)
    {
      const auto& vertices = features.Lines[l].Vertices;
      if ((!pruned.empty() && pruned[l]) || vertices.size() < 3)
      {
        continue;
      }
      std::vector<double> s(vertices.size(), 0.0);
      for (std::size_t i = 1; i < vertices.size(); ++i)
      {
        s[i] = s[i - 1] +
          (Vec(host.GetPoint(vertices[i])) - Vec(host.GetPoint(vertices[i - 1]))).Norm();
      }
      std::size_t back = 0, ahead = 1;
      for (std::size_t i = 1; i + 1 < vertices.size(); ++i)
      {
        while (back + 1 < i && s[i] - s[back + 1] >= window)
        {
          ++back;
        }
        ahead = std::max(ahead, i + 1);
        while (ahead + 1 < vertices.size() && s[ahead] - s[i] < window)
        {
          ++ahead;
        }
        const Vec x(host.GetPoint(vertices[i]));
        const Vec u = (x - Vec(host.GetPoint(vertices[back]))).Unit();
        const Vec v = (Vec(host.GetPoint(vertices[ahead])) - x).Unit();
        const double tau = std::acos(std::max(-1.0, std::min(1.0, u.Dot(v))));
        const double arc = s[ahead] - s[back];
        if (tau > 0.0 && arc > 0.0)
        {
          const double curvature = 2.0 * tau / arc;
          addSource(x, std::sqrt(8.0 * this->ChordTolerance / (curvature * h)), counts.LineSources);
        }
      }
    }
  }

  if (this->PointSizes)
  {
    for (const auto& sample : *this->PointSizes)
    {
      addSource(Vec(sample.data()), sample[3] / h, counts.DataSources);
    }
  }
  if (sources.empty())
  {
    return nullptr;
  }
  // The cells that the surface passes through, where a source may reach:
  // coarse cells as wide as that reach, round the sources, tell which
  // pieces of the host faces are rasterised (a size that nothing asks for
  // costs nothing).
  const double reach = h + (1.0 - floor) * h / std::max(1e-3, this->Gradation);
  std::unordered_set<std::uint64_t> nearSources;
  auto coarseOf = [&](const double* x, long ijk[3])
  {
    for (int c = 0; c < 3; ++c)
    {
      ijk[c] = static_cast<long>(std::floor((x[c] - builder.Grid->Origin[c]) / reach));
    }
  };
  for (const auto& source : sources)
  {
    long ijk[3];
    coarseOf(&source.first.x, ijk);
    for (int k = 0; k < 27; ++k)
    {
      nearSources.insert(
        vtkRemeshSizeGrid::Key(ijk[0] + k % 3 - 1, ijk[1] + (k / 3) % 3 - 1, ijk[2] + k / 9 - 1));
    }
  }
  // 1 if a coarse cell of the piece's box is near a source, 2 if the box
  // spans too many coarse cells to tell (it is split first), 0 if far.
  auto nearOrLarge = [&](const std::array<Vec, 3>& piece) -> int
  {
    long low[3], high[3];
    const Vec lo(std::min({ piece[0].x, piece[1].x, piece[2].x }),
      std::min({ piece[0].y, piece[1].y, piece[2].y }),
      std::min({ piece[0].z, piece[1].z, piece[2].z }));
    const Vec hi(std::max({ piece[0].x, piece[1].x, piece[2].x }),
      std::max({ piece[0].y, piece[1].y, piece[2].y }),
      std::max({ piece[0].z, piece[1].z, piece[2].z }));
    coarseOf(&lo.x, low);
    coarseOf(&hi.x, high);
    if ((high[0] - low[0] + 1) * (high[1] - low[1] + 1) * (high[2] - low[2] + 1) > 27)
    {
      return 2;
    }
    for (long i = low[0]; i <= high[0]; ++i)
    {
      for (long j = low[1]; j <= high[1]; ++j)
      {
        for (long k = low[2]; k <= high[2]; ++k)
        {
          if (nearSources.count(vtkRemeshSizeGrid::Key(i, j, k)))
          {
            return 1;
          }
        }
      }
    }
    return 0;
  };
  // Longest-edge bisection down to pieces less than a cell long, far pieces
  // dropped on the way: the cost follows the area near the sources.
  struct Piece
  {
    std::array<Vec, 3> X;
    bool Near; ///< known to be near a source: no more checks
  };
  std::vector<Piece> pieces;
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    pieces.push_back({ { { Vec(host.GetPoint(host.Triangles[3 * f])),
                         Vec(host.GetPoint(host.Triangles[3 * f + 1])),
                         Vec(host.GetPoint(host.Triangles[3 * f + 2])) } },
      false });
    while (!pieces.empty())
    {
      const std::array<Vec, 3> piece = pieces.back().X;
      bool near = pieces.back().Near;
      pieces.pop_back();
      if (!near)
      {
        const int check = nearOrLarge(piece);
        if (check == 0)
        {
          continue;
        }
        near = check == 1;
      }
      int longest = 0;
      double length = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        const double l = (piece[(k + 1) % 3] - piece[k]).Norm();
        if (l > length)
        {
          length = l;
          longest = k;
        }
      }
      if (length < cell)
      {
        // Less than a cell: its corners and centroid are in, or next to,
        // every cell it passes through (whose nodes those share).
        for (const Vec& x : piece)
        {
          builder.Touch(&x.x);
        }
        const Vec centroid = (piece[0] + piece[1] + piece[2]) * (1.0 / 3.0);
        builder.Touch(&centroid.x);
        continue;
      }
      const Vec& p = piece[longest];
      const Vec& q = piece[(longest + 1) % 3];
      const Vec& r = piece[(longest + 2) % 3];
      const Vec middle = (p + q) * 0.5;
      // Pieces of a near piece shorter than a coarse cell stay near it.
      const bool keep = near && length < reach;
      pieces.push_back({ { { p, middle, r } }, keep });
      pieces.push_back({ { { middle, q, r } }, keep });
    }
  }
  // Grading: Dijkstra over the stored nodes from the sources.
  auto& nodes = builder.Grid->Nodes;
  using Item = std::pair<float, std::uint64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  for (const auto& source : sources)
  {
    builder.Splat(&source.first.x, source.second, this->Gradation / h);
  }
  for (const auto& node : nodes)
  {
    if (node.second < 1.0f)
    {
      queue.emplace(node.second, node.first);
    }
  }
  const std::uint64_t mask = 0x1FFFFF;
  const double step = this->Gradation * cell / h;
  while (!queue.empty())
  {
    const Item item = queue.top();
    queue.pop();
    const auto here = nodes.find(item.second);
    if (here == nodes.end() || here->second < item.first)
    {
      continue;
    }
    const long i = static_cast<long>(item.second & mask);
    const long j = static_cast<long>((item.second >> 21) & mask);
    const long k = static_cast<long>((item.second >> 42) & mask);
    for (int n = 0; n < 27; ++n)
    {
      const int di = n % 3 - 1, dj = (n / 3) % 3 - 1, dk = n / 9 - 1;
      if (n == 13)
      {
        continue;
      }
      const auto there = nodes.find(vtkRemeshSizeGrid::Key(i + di, j + dj, k + dk));
      if (there == nodes.end())
      {
        continue;
      }
      const float candidate =
        item.first + static_cast<float>(step * std::sqrt(double(di * di + dj * dj + dk * dk)));
      if (candidate < there->second)
      {
        there->second = candidate;
        queue.emplace(candidate, there->first);
      }
    }
  }
  // Only what asks for less than the target is kept.
  for (auto it = nodes.begin(); it != nodes.end();)
  {
    it = it->second >= 1.0f ? nodes.erase(it) : std::next(it);
  }
  for (const auto& node : nodes)
  {
    builder.Grid->SmallestRatio = std::min(builder.Grid->SmallestRatio, double(node.second));
  }
  counts.Nodes = static_cast<vtkIdType>(nodes.size());
  counts.SmallestRatio = builder.Grid->SmallestRatio;
  return builder.Grid;
}
