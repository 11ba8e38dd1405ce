// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshLinePruning.h"

#include "vtkRemeshHostSurface.h"
#include "vtkRemeshUnionFind.h"

#include <algorithm>
#include <unordered_map>

//------------------------------------------------------------------------------
vtkIdType vtkRemeshLinePruning::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  double length,
  vtkRemeshPatches& patches,
  std::vector<char>& pruned) const
{
  const std::size_t count = features.Lines.size();
  pruned.assign(count, 0);
  if (!(length > 0.0))
  {
    return 0;
  }
  // Line ends per corner vertex.
  std::unordered_map<vtkIdType, int> ends;
  std::vector<double> lengths(count, 0.0);
  for (std::size_t l = 0; l < count; ++l)
  {
    const auto& line = features.Lines[l];
    if (line.Vertices.empty())
    {
      continue;
    }
    ++ends[line.Vertices.front()];
    ++ends[line.Vertices.back()];
    lengths[l] = host.PathLength(line.Vertices);
  }
  vtkIdType removed = 0;
  // Small clusters of ridges inside a patch, touching no other line (noise
  // on a scan): all of their lines go, when together shorter than `length`.
  std::vector<vtkIdType> parent(count);
  for (std::size_t l = 0; l < count; ++l)
  {
    parent[l] = static_cast<vtkIdType>(l);
  }
  std::unordered_map<vtkIdType, vtkIdType> lineAtVertex;
  for (std::size_t l = 0; l < count; ++l)
  {
    const auto& line = features.Lines[l];
    for (const vtkIdType v : { line.Vertices.empty() ? -1 : line.Vertices.front(),
           line.Vertices.empty() ? -1 : line.Vertices.back() })
    {
      if (v < 0)
      {
        continue;
      }
      auto it = lineAtVertex.find(v);
      if (it == lineAtVertex.end())
      {
        lineAtVertex[v] = static_cast<vtkIdType>(l);
      }
      else
      {
        parent[vtkRemeshFindRoot(parent, static_cast<vtkIdType>(l))] =
          vtkRemeshFindRoot(parent, it->second);
      }
    }
  }
  std::unordered_map<vtkIdType, double> clusterLength;
  std::unordered_map<vtkIdType, bool> clusterInside;
  for (std::size_t l = 0; l < count; ++l)
  {
    const auto& line = features.Lines[l];
    const vtkIdType root = vtkRemeshFindRoot(parent, static_cast<vtkIdType>(l));
    clusterLength[root] += lengths[l];
    const bool inside = line.Internal && line.Kind == vtkRemeshEdgeKind::Ridge;
    auto it = clusterInside.find(root);
    clusterInside[root] = (it == clusterInside.end() ? true : it->second) && inside;
  }
  for (std::size_t l = 0; l < count; ++l)
  {
    const vtkIdType root = vtkRemeshFindRoot(parent, static_cast<vtkIdType>(l));
    if (clusterInside[root] && clusterLength[root] < length)
    {
      pruned[l] = 1;
      --ends[features.Lines[l].Vertices.front()];
      --ends[features.Lines[l].Vertices.back()];
      ++removed;
    }
  }
  // Then dangling branches, leaf first: pruning one may leave a new free end.

  for (bool changed = true; changed;)
  {
    changed = false;
    for (std::size_t l = 0; l < count; ++l)
    {
      const auto& line = features.Lines[l];
      if (pruned[l] || !line.Internal || line.Closed || line.Kind != vtkRemeshEdgeKind::Ridge ||
          line.Vertices.size() < 2 || !(lengths[l] < length))
      {
        continue;
      }
      const int front = ends[line.Vertices.front()], back = ends[line.Vertices.back()];
      if (front != 1 && back != 1)
      {
        continue; // both ends on other lines: not dangling
      }
      pruned[l] = 1;
      --ends[line.Vertices.front()];
      --ends[line.Vertices.back()];
      ++removed;
      changed = true;
    }
  }
  if (removed == 0)
  {
    return 0;
  }
  // A dangling line is walked out and back in one loop, and a cluster has
  // loops of its own: dropping their uses keeps every loop a closed chain.
  for (auto& loops : patches.Loops)
  {
    for (auto& loop : loops)
    {
      loop.erase(std::remove_if(loop.begin(),
                   loop.end(),
                   [&](const vtkRemeshLineUse& use) { return pruned[use.Line] != 0; }),
        loop.end());
    }
    loops.erase(std::remove_if(loops.begin(),
                  loops.end(),
                  [](const std::vector<vtkRemeshLineUse>& loop) { return loop.empty(); }),
      loops.end());
  }
  return removed;
}
