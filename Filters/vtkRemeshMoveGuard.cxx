// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshMoveGuard.h"

#include "vtkRemeshSelfIntersection.h"
#include "vtkRemeshSizingField.h" // for vtkRemeshSizeGrid::Key

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <unordered_map>
#include <utility>

namespace
{
using Box = std::array<double, 6>;

Box BoxOf(const std::vector<double>& x, const vtkIdType* ids)
{
  Box box{ { x[3 * ids[0]],
    x[3 * ids[0]],
    x[3 * ids[0] + 1],
    x[3 * ids[0] + 1],
    x[3 * ids[0] + 2],
    x[3 * ids[0] + 2] } };
  for (int k = 1; k < 3; ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      box[2 * c] = std::min(box[2 * c], x[3 * ids[k] + c]);
      box[2 * c + 1] = std::max(box[2 * c + 1], x[3 * ids[k] + c]);
    }
  }
  return box;
}

void Grow(Box& box, const Box& other)
{
  for (int c = 0; c < 3; ++c)
  {
    box[2 * c] = std::min(box[2 * c], other[2 * c]);
    box[2 * c + 1] = std::max(box[2 * c + 1], other[2 * c + 1]);
  }
}

/// The triangles of the check: the `near` ones (of a moved point, whose
/// `boxes` are given, at most `widest` along an axis) and every other one
/// whose box, before or after the moves, meets one of theirs.
std::vector<vtkIdType> Neighbourhood(const std::vector<double>& before,
  const std::vector<double>& x,
  const std::vector<vtkIdType>& triangles,
  const std::vector<char>& near,
  const std::vector<Box>& boxes,
  double widest)
{
  const std::size_t count = triangles.size() / 3;
  // The moved triangles' boxes in a hash grid of cells as wide as the widest.
  const double origin[3] = { boxes[0][0], boxes[0][2], boxes[0][4] };
  auto cellOf = [&](double v, int c)
  { return static_cast<long>(std::floor((v - origin[c]) / widest)); };
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  for (std::size_t b = 0; b < boxes.size(); ++b)
  {
    const Box& box = boxes[b];
    for (long i = cellOf(box[0], 0); i <= cellOf(box[1], 0); ++i)
      for (long j = cellOf(box[2], 1); j <= cellOf(box[3], 1); ++j)
        for (long k = cellOf(box[4], 2); k <= cellOf(box[5], 2); ++k)
          cells[vtkRemeshSizeGrid::Key(i, j, k)].push_back(b);
  }
  const double slack = 1e-9 * widest;
  Box all = boxes[0]; // round every moved triangle: most others are far from it
  for (const Box& box : boxes)
  {
    Grow(all, box);
  }
  auto meets = [slack](const Box& a, const Box& b)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (a[2 * c] > b[2 * c + 1] + slack || b[2 * c] > a[2 * c + 1] + slack)
      {
        return false;
      }
    }
    return true;
  };
  std::vector<vtkIdType> subset; // global triangle ids of the check
  for (std::size_t t = 0; t < count; ++t)
  {
    if (near[t])
    {
      subset.push_back(static_cast<vtkIdType>(t));
      continue;
    }
    const vtkIdType* ids = triangles.data() + 3 * t;
    Box box = BoxOf(x, ids);
    Grow(box, BoxOf(before, ids));
    if (!meets(box, all))
    {
      continue;
    }
    bool reached = false;
    const long spans = (cellOf(box[1], 0) - cellOf(box[0], 0) + 1) *
                       (cellOf(box[3], 1) - cellOf(box[2], 1) + 1) *
                       (cellOf(box[5], 2) - cellOf(box[4], 2) + 1);
    if (spans > 64)
    {
      // A triangle much larger than the moved ones (a graded mesh): its box
      // against theirs, rather than each of its many cells.
      reached =
        std::any_of(boxes.begin(), boxes.end(), [&](const Box& b) { return meets(box, b); });
    }
    for (long i = cellOf(box[0], 0); i <= cellOf(box[1], 0) && !reached && spans <= 64; ++i)
      for (long j = cellOf(box[2], 1); j <= cellOf(box[3], 1) && !reached; ++j)
        for (long k = cellOf(box[4], 2); k <= cellOf(box[5], 2) && !reached; ++k)
        {
          const auto found = cells.find(vtkRemeshSizeGrid::Key(i, j, k));
          if (found == cells.end())
          {
            continue;
          }
          for (std::size_t b : found->second)
          {
            if (meets(box, boxes[b]))
            {
              reached = true;
              break;
            }
          }
        }
    if (reached)
    {
      subset.push_back(static_cast<vtkIdType>(t));
    }
  }
  return subset;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshMoveGuard::Counts vtkRemeshMoveGuard::Execute(const std::vector<double>& before,
  const std::vector<vtkIdType>& triangles,
  std::vector<char>& moved,
  std::vector<double>& x,
  const std::function<void(vtkIdType)>& restored) const
{
  Counts counts;
  const std::size_t count = triangles.size() / 3;
  // The triangles of the moved points, with their boxes before and after.
  std::vector<char> near(count, 0);
  std::vector<Box> boxes;
  double widest = 0.0;
  for (std::size_t t = 0; t < count; ++t)
  {
    const vtkIdType* ids = triangles.data() + 3 * t;
    if (!moved[ids[0]] && !moved[ids[1]] && !moved[ids[2]])
    {
      continue;
    }
    near[t] = 1;
    Box box = BoxOf(x, ids);
    Grow(box, BoxOf(before, ids));
    for (int c = 0; c < 3; ++c)
    {
      widest = std::max(widest, box[2 * c + 1] - box[2 * c]);
    }
    boxes.push_back(box);
  }
  if (boxes.empty() || !(widest > 0.0))
  {
    return counts;
  }
  // The whole mesh when every triangle has a moved point (the surface
  // recovery), else the moved triangles' neighbourhood.
  std::vector<vtkIdType> corners;
  if (boxes.size() == count)
  {
    corners = triangles;
  }
  else
  {
    for (vtkIdType t : Neighbourhood(before, x, triangles, near, boxes, widest))
    {
      corners.insert(corners.end(), triangles.begin() + 3 * t, triangles.begin() + 3 * t + 3);
    }
  }
  vtkRemeshSelfIntersection intersection;
  intersection.KeepAllPairs = true;
  const auto pairsBefore = intersection.Execute(before, corners).Examples;
  for (bool changed = true; changed;)
  {
    changed = false;
    ++counts.Rounds;
    const auto pairs = intersection.Execute(x, corners).Examples;
    std::vector<std::pair<vtkIdType, vtkIdType>> added;
    std::set_difference(pairs.begin(),
      pairs.end(),
      pairsBefore.begin(),
      pairsBefore.end(),
      std::back_inserter(added));
    counts.Pairs += static_cast<vtkIdType>(added.size());
    for (const auto& pair : added)
    {
      for (const vtkIdType local : { pair.first, pair.second })
      {
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType p = corners[3 * local + k];
          if (!moved[p])
          {
            continue;
          }
          std::copy(before.begin() + 3 * p, before.begin() + 3 * p + 3, x.begin() + 3 * p);
          if (restored)
          {
            restored(p);
          }
          moved[p] = 0;
          ++counts.Restored;
          changed = true;
        }
      }
    }
  }
  return counts;
}
