// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Patches of a discrete surface (Löhner 1996, §2).
 *
 * Passes:
 *   1. flood fill: faces are joined across smooth edges (which always have
 *      two faces); seeds are taken in ascending face order so patch ids are
 *      deterministic;
 *   2. the patches on either side of each line, from its first edge;
 *   3. boundary loops: every (face, local edge) on a feature edge is a
 *      boundary half-edge of the face's patch; from its end vertex the next
 *      one is found by turning around that vertex through the patch's faces
 *      across smooth edges until a feature edge is met;
 *   4. each loop, started at a corner, is cut into the lines it runs along.
 */
#include "vtkRemeshPatchRecovery.h"

#include "vtkRemeshHostSurface.h"
#include "vtkRemeshUnionFind.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace
{
//------------------------------------------------------------------------------
struct LoopWalk
{
  std::vector<vtkIdType> Vertices; // Vertices[i] -> Vertices[i+1] along Edges[i]
  std::vector<vtkIdType> Edges;
};

//------------------------------------------------------------------------------
// Local index (0..2) of `vertex` in `face`, or -1.
int Corner(const vtkRemeshHostSurface& host, vtkIdType face, vtkIdType vertex)
{
  for (int k = 0; k < 3; ++k)
  {
    if (host.Triangles[3 * face + k] == vertex)
    {
      return k;
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
// Follows the boundary loop of a patch from the half-edge `slot` (3 * face +
// k, on a feature edge), marking every half-edge it runs along in `visited`.
// At each vertex it turns inside the patch across smooth edges until a
// feature edge is met. False if the walk does not come back to its start.
bool FollowLoop(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  vtkIdType slot,
  std::vector<char>& visited,
  LoopWalk& walk)
{
  auto isFeature = [&](vtkIdType edge)
  { return features.EdgeKinds[edge] != vtkRemeshEdgeKind::Smooth; };
  vtkIdType face = slot / 3;
  int local = static_cast<int>(slot % 3);
  vtkIdType from = host.Triangles[3 * face + local];
  const std::size_t limit = host.Triangles.size() + 1;
  while (walk.Edges.size() < limit)
  {
    visited[3 * face + local] = 1;
    const vtkIdType edge = host.FaceEdges[3 * face + local];
    const vtkIdType to = host.Edges[edge][0] == from ? host.Edges[edge][1] : host.Edges[edge][0];
    walk.Vertices.push_back(from);
    walk.Edges.push_back(edge);
    vtkIdType g = face;
    int entered = local;
    int next = -1;
    for (vtkIdType turns = 0; turns <= host.VertexFaces.GetRowSize(to); ++turns)
    {
      const int c = Corner(host, g, to);
      const int candidate = (entered == c) ? (c + 2) % 3 : c;
      const vtkIdType candidateEdge = host.FaceEdges[3 * g + candidate];
      if (isFeature(candidateEdge))
      {
        next = candidate;
        break;
      }
      const vtkIdType twin = host.Twins[3 * g + candidate]; // smooth: two faces
      g = twin / 3;
      entered = static_cast<int>(twin % 3);
    }
    if (next < 0)
    {
      return false;
    }
    face = g;
    local = next;
    from = to;
    if (3 * face + local == slot)
    {
      walk.Vertices.push_back(walk.Vertices.front());
      return true;
    }
    if (visited[3 * face + local])
    {
      return false;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
// Cuts a closed walk into the lines it runs along, starting at a corner.
// False if the walk does not follow whole lines (an inconsistent input).
bool CutIntoLineUses(const vtkRemeshFeatures& features,
  const LoopWalk& walk,
  std::vector<vtkRemeshLineUse>& uses)
{
  const std::size_t n = walk.Edges.size();
  std::size_t start = n;
  for (std::size_t j = 0; j < n && start == n; ++j)
  {
    start = features.IsCorner(walk.Vertices[j]) ? j : n;
  }
  if (start == n)
  {
    return false;
  }
  for (std::size_t j = 0; j < n;)
  {
    const std::size_t at = (start + j) % n;
    const vtkIdType lineId = features.EdgeLine[walk.Edges[at]];
    if (lineId < 0)
    {
      return false;
    }
    const vtkRemeshLine& line = features.Lines[lineId];
    const bool forward =
      line.Vertices.front() == walk.Vertices[at] && line.Edges.front() == walk.Edges[at];
    const bool reversed =
      !forward && line.Vertices.back() == walk.Vertices[at] && line.Edges.back() == walk.Edges[at];
    if (!forward && !reversed)
    {
      return false;
    }
    uses.push_back({ lineId, reversed });
    j += line.Edges.size();
  }
  return true;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshPatches vtkRemeshPatchRecovery::Execute(const vtkRemeshHostSurface& host,
  vtkRemeshFeatures& features) const
{
  vtkRemeshPatches patches;
  const vtkIdType numberOfFaces = host.GetNumberOfFaces();
  auto isFeature = [&](vtkIdType edge)
  { return features.EdgeKinds[edge] != vtkRemeshEdgeKind::Smooth; };

  // 1. Flood fill.
  patches.FacePatch.assign(numberOfFaces, -1);
  std::vector<vtkIdType> queue;
  queue.reserve(numberOfFaces);
  for (vtkIdType seed = 0; seed < numberOfFaces; ++seed)
  {
    if (patches.FacePatch[seed] >= 0)
    {
      continue;
    }
    const vtkIdType id = patches.NumberOfPatches++;
    patches.FacePatch[seed] = id;
    queue.clear();
    queue.push_back(seed);
    for (std::size_t head = 0; head < queue.size(); ++head)
    {
      const vtkIdType f = queue[head];
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType edge = host.FaceEdges[3 * f + k];
        if (isFeature(edge))
        {
          continue;
        }
        const vtkIdType g = host.Twins[3 * f + k] / 3; // smooth edges have two faces
        if (patches.FacePatch[g] < 0)
        {
          patches.FacePatch[g] = id;
          queue.push_back(g);
        }
      }
    }
  }
  {
    auto& rows = patches.PatchFaces;
    rows.Offsets.assign(patches.NumberOfPatches + 1, 0);
    for (vtkIdType p : patches.FacePatch)
    {
      ++rows.Offsets[p + 1];
    }
    std::partial_sum(rows.Offsets.begin(), rows.Offsets.end(), rows.Offsets.begin());
    rows.Values.resize(numberOfFaces);
    std::vector<vtkIdType> fill(rows.Offsets.begin(), rows.Offsets.end() - 1);
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      rows.Values[fill[patches.FacePatch[f]]++] = f;
    }
  }

  // Components: patches joined across the feature edges they share.
  {
    std::vector<vtkIdType> parent(patches.NumberOfPatches);
    std::iota(parent.begin(), parent.end(), 0);
    patches.NumberOfComponents = patches.NumberOfPatches;
    for (vtkIdType edge = 0; edge < host.GetNumberOfEdges(); ++edge)
    {
      if (!isFeature(edge))
      {
        continue;
      }
      const vtkIdType* faces = host.EdgeFaces.GetRow(edge);
      for (vtkIdType i = 1; i < host.EdgeFaces.GetRowSize(edge); ++i)
      {
        const vtkIdType a = vtkRemeshFindRoot(parent, patches.FacePatch[faces[0]]);
        const vtkIdType b = vtkRemeshFindRoot(parent, patches.FacePatch[faces[i]]);
        if (a != b)
        {
          parent[std::max(a, b)] = std::min(a, b);
          --patches.NumberOfComponents;
        }
      }
    }
  }

  // 2. Patches beside each line.
  for (auto& line : features.Lines)
  {
    const vtkIdType edge = line.Edges.front();
    const vtkIdType* faces = host.EdgeFaces.GetRow(edge);
    const vtkIdType count = host.EdgeFaces.GetRowSize(edge);
    line.Patches.clear();
    for (vtkIdType i = 0; i < count; ++i)
    {
      line.Patches.push_back(patches.FacePatch[faces[i]]);
    }
    std::sort(line.Patches.begin(), line.Patches.end());
    line.Patches.erase(std::unique(line.Patches.begin(), line.Patches.end()), line.Patches.end());
    line.Internal = count >= 2 && line.Patches.size() == 1;
  }

  // 3. Boundary loops, per patch.
  patches.Loops.assign(patches.NumberOfPatches, {});
  std::vector<char> visited(3 * static_cast<std::size_t>(numberOfFaces), 0);
  vtkIdType brokenLoops = 0;
  // Boundary half-edges (the face slots on feature edges), by patch and slot:
  // found from the feature edges, so the cost follows the lines, not the faces.
  std::vector<std::pair<vtkIdType, vtkIdType>> starts;
  for (vtkIdType edge = 0; edge < host.GetNumberOfEdges(); ++edge)
  {
    if (isFeature(edge))
    {
      const vtkIdType* faces = host.EdgeFaces.GetRow(edge);
      for (vtkIdType i = 0; i < host.EdgeFaces.GetRowSize(edge); ++i)
      {
        starts.emplace_back(
          patches.FacePatch[faces[i]], 3 * faces[i] + host.LocalEdge(faces[i], edge));
      }
    }
  }
  std::sort(starts.begin(), starts.end());
  for (const auto& start : starts)
  {
    if (visited[start.second])
    {
      continue;
    }
    LoopWalk walk;
    std::vector<vtkRemeshLineUse> uses;
    if (FollowLoop(host, features, start.second, visited, walk) &&
        CutIntoLineUses(features, walk, uses))
    {
      patches.Loops[start.first].push_back(std::move(uses));
    }
    else
    {
      ++brokenLoops;
    }
  }
  if (brokenLoops > 0)
  {
    patches.Status = { false,
      std::to_string(brokenLoops) + " patch boundary loop(s) could not be followed" };
  }
  return patches;
}
