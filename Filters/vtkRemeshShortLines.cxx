// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshShortLines.h"

#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshHostSurface.h"

#include "vtkMath.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

namespace
{
constexpr auto EdgeKey = &vtkRemeshEdgeSet::UndirectedKey;

// How many sides of `loops` have the key of a side before them (sorted).
template<typename Key>
vtkIdType Repeats(const std::vector<std::vector<std::array<vtkIdType, 2>>>& loops, Key key)
{
  std::vector<std::uint64_t> keys;
  for (const auto& loop : loops)
  {
    for (const auto& side : loop)
    {
      keys.push_back(key(side));
    }
  }
  std::sort(keys.begin(), keys.end());
  vtkIdType count = 0;
  for (std::size_t i = 0; i + 1 < keys.size(); ++i)
  {
    count += keys[i] == keys[i + 1] ? 1 : 0;
  }
  return count;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshShortLines::Result vtkRemeshShortLines::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const vtkRemeshMeshPoints& points,
  vtkRemeshLinePoints& lines) const
{
  const std::size_t numberOfLines = lines.Points.size();
  Result result;
  result.Lines.assign(numberOfLines, 0);
  result.Patches.assign(patches.Loops.size(), 0);
  if (!(this->Length > 0.0) || numberOfLines != features.Lines.size())
  {
    return result;
  }
  // The patches whose loops use each line, and the lines in use at each
  // corner (pruned lines are in no loop).
  std::vector<std::vector<vtkIdType>> linePatches(numberOfLines);
  for (vtkIdType patch = 0; patch < static_cast<vtkIdType>(patches.Loops.size()); ++patch)
  {
    for (const auto& loop : patches.Loops[patch])
    {
      for (const auto& use : loop)
      {
        auto& of = linePatches[use.Line];
        if (std::find(of.begin(), of.end(), patch) == of.end())
        {
          of.push_back(patch);
        }
      }
    }
  }
  std::vector<double> patchArea(patches.Loops.size(), 0.0);
  for (vtkIdType f = 0; f < host.GetNumberOfFaces(); ++f)
  {
    const vtkIdType patch = patches.FacePatch[f];
    if (patch >= 0 && static_cast<std::size_t>(patch) < patchArea.size())
    {
      patchArea[patch] += host.FaceAreas[f];
    }
  }
  std::map<vtkIdType, std::vector<vtkIdType>> linesAt;
  vtkRemeshEdgeSet segments;
  for (std::size_t l = 0; l < numberOfLines; ++l)
  {
    const auto& ids = lines.Points[l];
    if (linePatches[l].empty() || ids.size() < 2)
    {
      continue;
    }
    linesAt[features.Lines[l].Vertices.front()].push_back(static_cast<vtkIdType>(l));
    linesAt[features.Lines[l].Vertices.back()].push_back(static_cast<vtkIdType>(l));
    for (std::size_t i = 0; i + 1 < ids.size(); ++i)
    {
      segments.Insert(EdgeKey(ids[i], ids[i + 1]));
    }
  }

  // Candidates, shortest first.
  std::vector<std::pair<double, vtkIdType>> candidates;
  for (std::size_t l = 0; l < numberOfLines; ++l)
  {
    const vtkRemeshLine& line = features.Lines[l];
    if (line.Closed || linePatches[l].empty() || lines.Points[l].size() != 2 ||
        line.Vertices.front() == line.Vertices.back())
    {
      continue;
    }
    const double length = host.PathLength(line.Vertices);
    if (length < this->Length)
    {
      candidates.emplace_back(length, static_cast<vtkIdType>(l));
    }
  }
  std::sort(candidates.begin(), candidates.end());

  // The sides of a patch's loops with point `from` read as `to`, less the
  // line `skip`, loop by loop.
  auto sidesOf = [&](vtkIdType patch, vtkIdType from, vtkIdType to, vtkIdType skip)
  {
    std::vector<std::vector<std::array<vtkIdType, 2>>> loops;
    for (const auto& loop : patches.Loops[patch])
    {
      loops.emplace_back();
      for (const auto& use : loop)
      {
        if (use.Line == skip)
        {
          continue;
        }
        const auto& ids = lines.Points[use.Line];
        for (std::size_t i = 0; i + 1 < ids.size(); ++i)
        {
          vtkIdType a = use.Reversed ? ids[ids.size() - 1 - i] : ids[i];
          vtkIdType b = use.Reversed ? ids[ids.size() - 2 - i] : ids[i + 1];
          a = a == from ? to : a;
          b = b == from ? to : b;
          loops.back().push_back({ { a, b } });
        }
      }
    }
    return loops;
  };
  // Edges met more than once over a patch's loops (an internal line's
  // edges come twice).
  auto repeated = [](const std::vector<std::vector<std::array<vtkIdType, 2>>>& loops)
  {
    return Repeats(
      loops, [](const std::array<vtkIdType, 2>& side) { return EdgeKey(side[0], side[1]); });
  };

  // Points met more than once along a patch's loops (two loops that touch,
  // a loop that comes back to a point): the front would see a pinch.
  auto pinched = [](const std::vector<std::vector<std::array<vtkIdType, 2>>>& loops)
  {
    return Repeats(loops,
      [](const std::array<vtkIdType, 2>& side) { return static_cast<std::uint64_t>(side[0]); });
  };

  // Loops whose every side is met by its reverse: nothing is left between
  // them (two one-segment lines that now join the same two points).
  auto cancels = [](const std::vector<std::vector<std::array<vtkIdType, 2>>>& loops)
  {
    std::vector<std::pair<vtkIdType, vtkIdType>> forward, backward;
    for (const auto& loop : loops)
    {
      for (const auto& side : loop)
      {
        forward.emplace_back(side[0], side[1]);
        backward.emplace_back(side[1], side[0]);
      }
    }
    std::sort(forward.begin(), forward.end());
    std::sort(backward.begin(), backward.end());
    return !forward.empty() && forward == backward;
  };

  // The smallest angle between the sides into and out of `at` along the
  // loops (180 where the loops do not pass there).
  auto narrowest = [&](
                     const std::vector<std::vector<std::array<vtkIdType, 2>>>& loops, vtkIdType at)
  {
    double smallest = 180.0;
    for (const auto& loop : loops)
    {
      for (std::size_t i = 0; i < loop.size(); ++i)
      {
        const auto& in = loop[i];
        const auto& out = loop[(i + 1) % loop.size()];
        if (in[1] != at || out[0] != at)
        {
          continue;
        }
        const double* x = points.GetPoint(at);
        const double* a = points.GetPoint(in[0]);
        const double* b = points.GetPoint(out[1]);
        const double u[3] = { a[0] - x[0], a[1] - x[1], a[2] - x[2] };
        const double v[3] = { b[0] - x[0], b[1] - x[1], b[2] - x[2] };
        const double c[3] = {
          u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
        };
        smallest = std::min(smallest,
          std::atan2(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]),
            u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) *
            180.0 / 3.14159265358979323846);
      }
    }
    return smallest;
  };

  // Per host corner: the corner whose point it now is (itself if none).
  std::vector<vtkIdType> mergedInto(static_cast<std::size_t>(host.GetNumberOfPoints()), -1);
  std::vector<char> merged(mergedInto.size(), 0);
  auto survivor = [&](vtkIdType v) { return mergedInto[v] >= 0 ? mergedInto[v] : v; };
  for (const auto& candidate : candidates)
  {
    const vtkIdType l = candidate.second;
    const vtkRemeshLine& line = features.Lines[l];
    vtkIdType keep = survivor(line.Vertices.front()), other = survivor(line.Vertices.back());
    if (merged[keep] && merged[other])
    {
      continue;
    }
    // The corner on more lines stays (a junction rather than a turn); a
    // non-manifold corner always does, and so does a merged point.
    const auto reasons = [&](vtkIdType v) { return features.CornerReasons[v]; };
    const bool keepPinch = (reasons(keep) & vtkRemeshCornerNonManifold) != 0 || merged[keep];
    const bool otherPinch = (reasons(other) & vtkRemeshCornerNonManifold) != 0 || merged[other];
    if (keepPinch && otherPinch)
    {
      continue;
    }
    if (otherPinch || (!keepPinch && linesAt[other].size() > linesAt[keep].size()))
    {
      std::swap(keep, other);
    }
    const vtkIdType to = lines.CornerPoint[keep];
    const vtkIdType from = lines.CornerPoint[other];
    if (to < 0 || from < 0 || to == from)
    {
      continue;
    }
    // Where the line ends at a corner merged before, its other corner comes
    // to that merged point: the line's input points must stay within
    // Length of it.
    const vtkIdType near =
      line.Vertices.front() == other ? line.Vertices.back() : line.Vertices.front();
    if (near != keep && candidate.first + std::sqrt(vtkMath::Distance2BetweenPoints(
                                            host.GetPoint(near), points.GetPoint(to))) >=
                          this->Length)
    {
      continue;
    }
    // The patches round the other corner; a sliver between the short line
    // and two one-segment lines from one corner to its two ends vanishes
    // (its loop cancels) if the short line is under Length / 2 and the
    // sliver's area under Length^2 (the corner that goes, an end of the
    // sliver's short side, then stays within Length / 2 of the mesh).
    std::vector<vtkIdType> around;
    for (vtkIdType m : linesAt[other])
    {
      around.insert(around.end(), linePatches[m].begin(), linePatches[m].end());
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    std::vector<vtkIdType> vanishing;
    for (vtkIdType patch : around)
    {
      if (candidate.first < 0.5 * this->Length && patches.Loops[patch].size() == 1 &&
          patchArea[patch] < this->Length * this->Length && cancels(sidesOf(patch, from, to, l)))
      {
        vanishing.push_back(patch);
      }
    }
    auto bounds = [&](vtkIdType m, vtkIdType patch) {
      return std::find(linePatches[m].begin(), linePatches[m].end(), patch) != linePatches[m].end();
    };
    // No segment of another line may come to join `to` to a point that a
    // segment already joins it to, but for the two sides of a vanishing
    // patch.
    bool fit = true;
    for (vtkIdType m : linesAt[other])
    {
      if (m == l)
      {
        continue;
      }
      const auto& ids = lines.Points[m];
      for (std::size_t i = 0; fit && i + 1 < ids.size(); ++i)
      {
        if (ids[i] == from || ids[i + 1] == from)
        {
          const vtkIdType far = ids[i] == from ? ids[i + 1] : ids[i];
          bool shared = false;
          for (vtkIdType patch : vanishing)
          {
            for (vtkIdType n : linesAt[keep])
            {
              const auto& nIds = lines.Points[n];
              shared =
                shared || (n != l && bounds(m, patch) && bounds(n, patch) && nIds.size() == 2 &&
                            ids.size() == 2 && EdgeKey(nIds[0], nIds[1]) == EdgeKey(to, far));
            }
          }
          fit = far != to && (shared || !segments.Contains(EdgeKey(to, far)));
        }
      }
    }
    // Every other patch round the other corner keeps a front.
    std::vector<std::pair<vtkIdType, int>> slits; // per patch: loops that close
    for (std::size_t i = 0; fit && i < around.size(); ++i)
    {
      fit = static_cast<std::size_t>(around[i]) >= this->Keep.size() || !this->Keep[around[i]];
      if (std::find(vanishing.begin(), vanishing.end(), around[i]) != vanishing.end())
      {
        continue;
      }
      const auto before = sidesOf(around[i], -1, -1, -1);
      auto after = sidesOf(around[i], from, to, l);
      // A loop round the vanishing patch (an island of it) closes into a
      // slit, as an inner line's two sides.
      if (!vanishing.empty())
      {
        const std::size_t loops = after.size();
        after.erase(std::remove_if(after.begin(),
                      after.end(),
                      [&](const std::vector<std::array<vtkIdType, 2>>& loop)
                      { return loop.size() == 2 && cancels({ loop }); }),
          after.end());
        if (after.size() < loops)
        {
          slits.emplace_back(around[i], static_cast<int>(loops - after.size()));
        }
      }
      for (const auto& loop : after)
      {
        fit = fit && loop.size() >= 3;
        for (const auto& side : loop)
        {
          fit = fit && side[0] != side[1];
        }
      }
      fit = fit && repeated(after) <= repeated(before) && pinched(after) <= pinched(before) &&
            narrowest(after, to) >= std::min(this->MinimumLoopAngle,
                                      std::min(narrowest(before, to), narrowest(before, from)));
    }
    if (!fit)
    {
      continue;
    }
    // Collapse: the line keeps the merged point, the other lines at the
    // other corner start or end there.
    segments.Erase(EdgeKey(from, to));
    for (vtkIdType m : linesAt[other])
    {
      if (m == l)
      {
        continue;
      }
      auto& ids = lines.Points[m];
      for (std::size_t i = 0; i + 1 < ids.size(); ++i)
      {
        if (ids[i] == from || ids[i + 1] == from)
        {
          segments.Erase(EdgeKey(ids[i], ids[i + 1]));
          const vtkIdType far = ids[i] == from ? ids[i + 1] : ids[i];
          segments.Insert(EdgeKey(to, far));
        }
      }
      std::replace(ids.begin(), ids.end(), from, to);
      linesAt[keep].push_back(m);
    }
    lines.Points[l] = { to };
    lines.CornerPoint[other] = to;
    for (vtkIdType patch : vanishing)
    {
      lines.VanishedPatches.resize(patches.Loops.size(), 0);
      lines.VanishedPatches[patch] = 1;
      ++result.Vanished;
    }
    for (const auto& slit : slits)
    {
      lines.SlitLoops.resize(patches.Loops.size(), 0);
      lines.SlitLoops[slit.first] += slit.second;
    }
    merged[keep] = merged[other] = 1;
    mergedInto[other] = keep;
    result.Lines[l] = 1;
    for (vtkIdType patch : around)
    {
      result.Patches[patch] = 1;
    }
    ++result.Collapsed;
  }
  return result;
}
