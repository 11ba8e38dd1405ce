// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Ridge lines beside other lines, closer than the new mesh can show: the
 * segments of every line go into a sparse grid of cells Width wide (each
 * cut into pieces no longer than a cell, so a long diagonal segment stays a
 * few cells per piece), and each ridge line's samples look for the nearest
 * segment of another live line in the 27 cells round them.
 */
#include "vtkRemeshNarrowStrips.h"

#include "vtkMath.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshUnionFind.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <utility>

namespace
{
//------------------------------------------------------------------------------
double SegmentDistance(const double* x, const double* a, const double* b)
{
  double d[3], r[3];
  for (int c = 0; c < 3; ++c)
  {
    d[c] = b[c] - a[c];
    r[c] = x[c] - a[c];
  }
  const double length2 = vtkMath::Dot(d, d);
  const double t = length2 > 0.0 ? std::max(0.0, std::min(1.0, vtkMath::Dot(r, d) / length2)) : 0.0;
  double q[3];
  for (int c = 0; c < 3; ++c)
  {
    q[c] = r[c] - t * d[c];
  }
  return std::sqrt(vtkMath::Dot(q, q));
}

//------------------------------------------------------------------------------
// A cell's key: 21 bits per axis, offset so that negative indices fit.
std::uint64_t CellKey(std::int64_t i, std::int64_t j, std::int64_t k)
{
  const std::int64_t offset = std::int64_t(1) << 20;
  const std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
  return ((static_cast<std::uint64_t>(i + offset) & mask) << 42) |
         ((static_cast<std::uint64_t>(j + offset) & mask) << 21) |
         (static_cast<std::uint64_t>(k + offset) & mask);
}
}

//------------------------------------------------------------------------------
std::vector<char> vtkRemeshNarrowStrips::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features) const
{
  const std::size_t lineCount = features.Lines.size();
  std::vector<char> redundant(lineCount, 0);
  const double w = this->Width;
  if (!(w > 0.0) || lineCount < 2)
  {
    return redundant;
  }
  // Cells w wide, from the host's lower corner (keys stay small and positive
  // for any surface below 2^20 cells across; a larger one wraps round,
  // which only puts far segments into the same cell, never loses a near one).
  const auto& bounds = host.Bounds;
  auto cellOf = [&](const double* x, std::int64_t index[3])
  {
    for (int c = 0; c < 3; ++c)
    {
      index[c] = static_cast<std::int64_t>(std::floor((x[c] - bounds[2 * c]) / w));
    }
  };

  // Segments and their cells.
  struct Segment
  {
    vtkIdType A, B, Line;
  };
  std::vector<Segment> segments;
  std::vector<std::pair<std::uint64_t, vtkIdType>> cells;
  for (std::size_t l = 0; l < lineCount; ++l)
  {
    const auto& vertices = features.Lines[l].Vertices;
    for (std::size_t i = 0; i + 1 < vertices.size(); ++i)
    {
      const vtkIdType id = static_cast<vtkIdType>(segments.size());
      segments.push_back({ vertices[i], vertices[i + 1], static_cast<vtkIdType>(l) });
      const double* a = host.GetPoint(vertices[i]);
      const double* b = host.GetPoint(vertices[i + 1]);
      const double length = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      const int pieces = std::max(1, static_cast<int>(std::ceil(length / w)));
      for (int p = 0; p < pieces; ++p)
      {
        double x0[3], x1[3];
        for (int c = 0; c < 3; ++c)
        {
          x0[c] = a[c] + (b[c] - a[c]) * p / pieces;
          x1[c] = a[c] + (b[c] - a[c]) * (p + 1) / pieces;
        }
        std::int64_t i0[3], i1[3];
        cellOf(x0, i0);
        cellOf(x1, i1);
        for (std::int64_t i = std::min(i0[0], i1[0]); i <= std::max(i0[0], i1[0]); ++i)
        {
          for (std::int64_t j = std::min(i0[1], i1[1]); j <= std::max(i0[1], i1[1]); ++j)
          {
            for (std::int64_t k = std::min(i0[2], i1[2]); k <= std::max(i0[2], i1[2]); ++k)
            {
              cells.emplace_back(CellKey(i, j, k), id);
            }
          }
        }
      }
    }
  }
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());

  // The nearest segment of another live line to x, within w: (distance, line).
  std::vector<char> kept(lineCount, 0);
  auto nearest = [&](const double* x, std::size_t line)
  {
    std::pair<double, vtkIdType> best{ VTK_DOUBLE_MAX, -1 };
    std::int64_t index[3];
    cellOf(x, index);
    for (std::int64_t i = index[0] - 1; i <= index[0] + 1; ++i)
    {
      for (std::int64_t j = index[1] - 1; j <= index[1] + 1; ++j)
      {
        for (std::int64_t k = index[2] - 1; k <= index[2] + 1; ++k)
        {
          const std::uint64_t key = CellKey(i, j, k);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(key, vtkIdType(0)));
          for (; it != cells.end() && it->first == key; ++it)
          {
            const Segment& s = segments[it->second];
            if (static_cast<std::size_t>(s.Line) == line || redundant[s.Line])
            {
              continue;
            }
            const double d = SegmentDistance(x, host.GetPoint(s.A), host.GetPoint(s.B));
            if (d < best.first)
            {
              best = { d, s.Line };
            }
          }
        }
      }
    }
    return best;
  };

  // Ridge lines from the least sharp on; each with the sign of its turn
  // (+1 convex: the far corner of the second face lies below the first
  // face's plane, -1 concave; the host is consistently oriented).
  std::vector<double> sharpness(lineCount, 0.0);
  std::vector<double> turn(lineCount, 0.0);
  std::vector<double> length(lineCount, 0.0);
  std::vector<std::size_t> order;
  for (std::size_t l = 0; l < lineCount; ++l)
  {
    const vtkRemeshLine& line = features.Lines[l];
    if (line.Kind != vtkRemeshEdgeKind::Ridge || line.Edges.empty())
    {
      continue;
    }
    length[l] = host.PathLength(line.Vertices);
    for (std::size_t i = 0; i < line.Edges.size(); ++i)
    {
      const vtkIdType e = line.Edges[i];
      if (host.EdgeFaces.GetRowSize(e) == 2)
      {
        const vtkIdType* faces = host.EdgeFaces.GetRow(e);
        const double cosine =
          vtkMath::Dot(host.GetFaceNormal(faces[0]), host.GetFaceNormal(faces[1]));
        const double angle = std::acos(std::max(-1.0, std::min(1.0, cosine)));
        sharpness[l] += angle;
        // The corner of the second face off the edge: below the first
        // face's plane where the edge is convex.
        const vtkIdType* second = host.Triangles.data() + 3 * faces[1];
        const double* a = host.GetPoint(line.Vertices[i]);
        double height = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          if (second[k] != line.Vertices[i] && second[k] != line.Vertices[i + 1])
          {
            const double* x = host.GetPoint(second[k]);
            const double r[3] = { x[0] - a[0], x[1] - a[1], x[2] - a[2] };
            height = vtkMath::Dot(host.GetFaceNormal(faces[0]), r);
          }
        }
        turn[l] += height < 0.0 ? angle : -angle;
      }
    }
    sharpness[l] /= static_cast<double>(line.Edges.size());
    if (length[l] >= 2.0 * w)
    {
      order.push_back(l);
    }
  }
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::size_t a, std::size_t b) { return sharpness[a] < sharpness[b]; });

  // Patches merged by the lines found so far (a line that separates two
  // patches joins them when it goes).
  vtkIdType patchCount = 0;
  for (const vtkRemeshLine& line : features.Lines)
  {
    for (const vtkIdType patch : line.Patches)
    {
      patchCount = std::max(patchCount, patch + 1);
    }
  }
  std::vector<vtkIdType> merged(static_cast<std::size_t>(patchCount));
  std::iota(merged.begin(), merged.end(), 0);
  auto sides = [&](std::size_t l)
  {
    const auto& patches = features.Lines[l].Patches;
    vtkIdType a = vtkRemeshFindRoot(merged, patches[0]);
    vtkIdType b = vtkRemeshFindRoot(merged, patches[1]);
    return std::make_pair(std::min(a, b), std::max(a, b));
  };
  auto separates = [&](std::size_t l)
  { return features.Lines[l].Patches.size() == 2 && sides(l).first != sides(l).second; };
  // Line l may go: the ridges beside it turn the same way (a chamfer, a
  // rim: as one edge the strip turns by both; the two edges of a step
  // would cancel), and no other line is left with the same patch on both
  // sides when l's two patches become one.
  auto mayGo = [&](std::size_t l, const std::vector<vtkIdType>& others)
  {
    for (const vtkIdType other : others)
    {
      if (features.Lines[other].Kind == vtkRemeshEdgeKind::Ridge && !(turn[other] * turn[l] > 0.0))
      {
        return false;
      }
    }
    if (!separates(l))
    {
      return true;
    }
    const auto pair = sides(l);
    for (std::size_t m = 0; m < lineCount; ++m)
    {
      if (m != l && !redundant[m] && separates(m) && sides(m) == pair)
      {
        return false;
      }
    }
    return true;
  };

  std::vector<std::array<double, 3>> samples;
  std::vector<vtkIdType> beside;
  for (const std::size_t l : order)
  {
    if (kept[l])
    {
      continue;
    }
    // Samples at most w/2 apart, the middle one first (ends are often
    // corners that other lines share, the middle decides most lines).
    const auto& vertices = features.Lines[l].Vertices;
    samples.clear();
    for (std::size_t i = 0; i + 1 < vertices.size(); ++i)
    {
      const double* a = host.GetPoint(vertices[i]);
      const double* b = host.GetPoint(vertices[i + 1]);
      const double segment = std::sqrt(vtkMath::Distance2BetweenPoints(a, b));
      const int steps = std::max(1, static_cast<int>(std::ceil(segment / (0.5 * w))));
      for (int s = 0; s < steps; ++s)
      {
        samples.push_back({ { a[0] + (b[0] - a[0]) * s / steps,
          a[1] + (b[1] - a[1]) * s / steps,
          a[2] + (b[2] - a[2]) * s / steps } });
      }
    }
    const double* last = host.GetPoint(vertices.back());
    samples.push_back({ { last[0], last[1], last[2] } });
    std::swap(samples[0], samples[samples.size() / 2]);
    beside.clear();
    bool near = true;
    for (const auto& x : samples)
    {
      const auto found = nearest(x.data(), l);
      if (!(found.first <= w))
      {
        near = false;
        break;
      }
      beside.push_back(found.second);
    }
    std::sort(beside.begin(), beside.end());
    beside.erase(std::unique(beside.begin(), beside.end()), beside.end());
    if (near && mayGo(l, beside))
    {
      if (separates(l))
      {
        vtkRemeshUnite(merged, features.Lines[l].Patches[0], features.Lines[l].Patches[1]);
      }
      redundant[l] = 1;
      for (const vtkIdType other : beside)
      {
        kept[other] = 1;
      }
    }
  }
  return redundant;
}
