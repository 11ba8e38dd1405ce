// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshPatchMeshing.h"

#include "vtkRemeshCornerInsertion.h"
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshSelfIntersection.h"
#include "vtkRemeshSizingField.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <unordered_map>

namespace
{
//------------------------------------------------------------------------------
// V - E + F of every patch of the host: of its faces, their edges and their
// vertices, as the check of a closed front counts its triangles. One pass
// over the host's edge and vertex tables for all patches (counting each patch
// on its own list of triangles cost a sort of the host per patch).
std::vector<long> PatchEulerCharacteristics(const vtkRemeshHostSurface& host,
  const vtkRemeshPatches& patches)
{
  std::vector<long> euler(static_cast<std::size_t>(patches.NumberOfPatches), 0);
  for (vtkIdType patch = 0; patch < patches.NumberOfPatches; ++patch)
  {
    euler[patch] = static_cast<long>(patches.PatchFaces.GetRowSize(patch));
  }
  // An edge or a vertex counts once for each patch among its faces (a
  // handful of faces: the distinct patches are found by a scan).
  std::vector<vtkIdType> seen;
  auto countPatches = [&](const vtkIdType* faces, vtkIdType count, long sign)
  {
    seen.clear();
    for (vtkIdType i = 0; i < count; ++i)
    {
      const vtkIdType patch = patches.FacePatch[faces[i]];
      if (patch >= 0 && std::find(seen.begin(), seen.end(), patch) == seen.end())
      {
        seen.push_back(patch);
        euler[patch] += sign;
      }
    }
  };
  for (vtkIdType edge = 0; edge < host.GetNumberOfEdges(); ++edge)
  {
    countPatches(host.EdgeFaces.GetRow(edge), host.EdgeFaces.GetRowSize(edge), -1);
  }
  for (vtkIdType vertex = 0; vertex < host.GetNumberOfPoints(); ++vertex)
  {
    countPatches(host.VertexFaces.GetRow(vertex), host.VertexFaces.GetRowSize(vertex), +1);
  }
  return euler;
}

// The discretised boundary of a patch as directed sides, patch on the left,
// less the lines in `leftOut` (ascending).
std::vector<std::array<vtkIdType, 2>> PatchFront(const vtkRemeshPatches& patches,
  const vtkRemeshLinePoints& linePoints,
  vtkIdType patch,
  const std::vector<vtkIdType>& leftOut = {})
{
  std::vector<std::array<vtkIdType, 2>> front;
  for (const auto& loop : patches.Loops[patch])
  {
    for (const auto& use : loop)
    {
      if (std::binary_search(leftOut.begin(), leftOut.end(), use.Line))
      {
        continue;
      }
      const auto& ids = linePoints.Points[use.Line];
      for (std::size_t i = 0; i + 1 < ids.size(); ++i)
      {
        if (use.Reversed)
        {
          front.push_back({ { ids[ids.size() - 1 - i], ids[ids.size() - 2 - i] } });
        }
        else
        {
          front.push_back({ { ids[i], ids[i + 1] } });
        }
      }
    }
  }
  return front;
}

// The inner lines of a patch: those with the patch on both sides (ridges
// inside it, often ones that fade out), with their points.
std::vector<std::pair<vtkIdType, std::vector<vtkIdType>>> InnerLines(
  const vtkRemeshPatches& patches, const vtkRemeshLinePoints& linePoints, vtkIdType patch)
{
  std::vector<vtkIdType> used;
  for (const auto& loop : patches.Loops[patch])
  {
    for (const auto& use : loop)
    {
      used.push_back(use.Line);
    }
  }
  std::sort(used.begin(), used.end());
  std::vector<std::pair<vtkIdType, std::vector<vtkIdType>>> inner;
  for (std::size_t i = 0; i + 1 < used.size(); ++i)
  {
    if (used[i] == used[i + 1] && (inner.empty() || inner.back().first != used[i]))
    {
      std::vector<vtkIdType> ids = linePoints.Points[used[i]];
      std::sort(ids.begin(), ids.end());
      inner.emplace_back(used[i], std::move(ids));
    }
  }
  return inner;
}

// Whether the patch holds a pinch corner (parts touching at a point) on none
// of its lines: a point the front cannot take.
std::vector<vtkIdType> IsolatedCorners(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const vtkRemeshLinePoints& linePoints,
  vtkIdType patch)
{
  std::vector<vtkIdType> isolated;
  for (const vtkIdType vertex : linePoints.PinchCorners)
  {
    const vtkIdType* faces = host.VertexFaces.GetRow(vertex);
    const vtkIdType count = host.VertexFaces.GetRowSize(vertex);
    if (std::none_of(
          faces, faces + count, [&](vtkIdType face) { return patches.FacePatch[face] == patch; }))
    {
      continue;
    }
    bool onLoop = false;
    for (const auto& loop : patches.Loops[patch])
    {
      for (const auto& use : loop)
      {
        const auto& line = features.Lines[use.Line];
        onLoop = onLoop || line.Vertices.front() == vertex || line.Vertices.back() == vertex;
      }
    }
    if (!onLoop && linePoints.CornerPoint[vertex] >= 0)
    {
      isolated.push_back(linePoints.CornerPoint[vertex]);
    }
  }
  return isolated;
}

// Triangle pairs that intersect among the triangles whose corners are
// `corners` (3 point ids each), the points at `pointOf(id)`: a compact copy
// of their points goes to vtkRemeshSelfIntersection, in the calling thread
// (patches are meshed side by side).
template <typename PointOf>
vtkIdType IntersectingPairs(const vtkIdType* corners, std::size_t count, PointOf&& pointOf)
{
  std::unordered_map<vtkIdType, vtkIdType> compact;
  std::vector<double> xyz;
  std::vector<vtkIdType> ids;
  ids.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    const auto found = compact.emplace(corners[i], static_cast<vtkIdType>(xyz.size() / 3));
    if (found.second)
    {
      const double* x = pointOf(corners[i]);
      xyz.insert(xyz.end(), x, x + 3);
    }
    ids.push_back(found.first->second);
  }
  vtkRemeshSelfIntersection check;
  check.Serial = true;
  return check.Execute(xyz, ids).Pairs;
}

// Triangle pairs that intersect among `triangles` from triangle `first` on.
vtkIdType IntersectingPairs(const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& triangles,
  std::size_t first)
{
  return IntersectingPairs(triangles.data() + 3 * first, triangles.size() - 3 * first,
    [&](vtkIdType id) { return points.GetPoint(id); });
}

// Triangle pairs of the patch's host faces that intersect.
vtkIdType HostIntersectingPairs(const vtkRemeshHostSurface& host,
  const vtkRemeshPatches& patches,
  vtkIdType patch)
{
  std::vector<vtkIdType> corners;
  const vtkIdType count = patches.PatchFaces.GetRowSize(patch);
  const vtkIdType* faces = patches.PatchFaces.GetRow(patch);
  for (vtkIdType i = 0; i < count; ++i)
  {
    corners.insert(corners.end(), host.Triangles.begin() + 3 * faces[i],
      host.Triangles.begin() + 3 * faces[i] + 3);
  }
  return IntersectingPairs(corners.data(), corners.size(),
    [&](vtkIdType vertex) { return host.GetPoint(vertex); });
}

// Whether a triangle from `first` on has an edge in `taken` (chords of the
// patches merged before: keys of line points only, so new points, numbered
// from the line points on, never match).
bool TakesAny(const std::vector<vtkIdType>& triangles,
  std::size_t first,
  const vtkRemeshEdgeSet& taken)
{
  for (std::size_t k = 3 * first; k < triangles.size(); ++k)
  {
    const vtkIdType next = triangles[k % 3 == 2 ? k - 2 : k + 1];
    if (taken.Contains(vtkRemeshEdgeSet::UndirectedKey(triangles[k], next)))
    {
      return true;
    }
  }
  return false;
}

// The area of the patch's host faces.
double PatchArea(const vtkRemeshHostSurface& host, const vtkRemeshPatches& patches, vtkIdType patch)
{
  double area = 0.0;
  const vtkIdType count = patches.PatchFaces.GetRowSize(patch);
  const vtkIdType* faces = patches.PatchFaces.GetRow(patch);
  for (vtkIdType i = 0; i < count; ++i)
  {
    area += host.FaceAreas[faces[i]];
  }
  return area;
}

// Patches that take more triangles than this at the target size give up
// the inner lines their first try got stuck at before they are meshed
// again at other sizes.
constexpr double LargePatchTriangles = 50000.0;

// One patch (paper §3-5, then a fallback), `euler` its V - E + F on the
// host: the advancing front, meshed again
// with a slightly different interior size and first-try angle when it cannot
// close (4 attempts), then local operations on the patch's host faces. A
// patch with a pinch corner inside goes the other way round. `warning` says
// when the fallback meshed it.
vtkRemeshStatus MeshPatch(vtkRemeshHostLocator& locator,
  const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const vtkRemeshLinePoints& linePoints,
  const vtkRemeshSizingField& size,
  long euler,
  double minimumAngle,
  const vtkRemeshVisibility* visibility,
  vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  vtkRemeshAdvancingFront::Counts& frontCounts,
  vtkRemeshLocalRemesher::Counts& localCounts,
  vtkIdType& retries,
  const vtkRemeshEdgeSet& taken,
  const vtkRemeshEdgeSet& lineEdges,
  std::string& warning,
  bool& flawed,
  const std::function<bool(double)>& progress = nullptr)
{
  warning.clear();
  flawed = false;
  // `progress` (the fraction of the front done; true: stop) stops every
  // attempt: the patch then fails with "aborted".
  bool stopped = false;
  const vtkRemeshStatus aborted{ false, "aborted" };
  const vtkIdType patch = locator.GetPatch();
  // A line inside the patch along which its faces disagree in orientation
  // (the seam the orientation repair left on a Moebius-like part): the
  // patch is not orientable, and no mesh of it can be.
  vtkIdType seams = 0;
  for (const auto& loop : patches.Loops[patch])
  {
    for (const auto& use : loop)
    {
      const auto& line = features.Lines[use.Line];
      for (std::size_t k = 0; line.Internal && k < line.Edges.size(); ++k)
      {
        seams += host.EdgeFaces.GetRowSize(line.Edges[k]) == 2 && !host.EdgeConsistent[line.Edges[k]];
      }
    }
  }
  if (seams > 0)
  {
    return { false,
      "it is not orientable (a Moebius-like part: its faces disagree in orientation across " +
        std::to_string(seams / 2) + " edge(s) inside it whatever the orientation)" };
  }
  if (static_cast<std::size_t>(patch) < linePoints.VanishedPatches.size() &&
      linePoints.VanishedPatches[patch])
  {
    return {}; // a sliver whose merged corners left nothing to mesh
  }
  if (static_cast<std::size_t>(patch) < linePoints.SlitLoops.size())
  {
    // A loop round a vanished island is a slit now: the patch is meshed
    // across it, and has one hole fewer.
    euler += linePoints.SlitLoops[patch];
  }
  const std::vector<std::array<vtkIdType, 2>> front = PatchFront(patches, linePoints, patch);
  // The edges of this patch's own lines, inner lines given up included: of
  // all line edges, the only ones its triangles may use.
  vtkRemeshEdgeSet ownLineEdges;
  for (const auto& side : front)
  {
    ownLineEdges.Insert(vtkRemeshEdgeSet::UndirectedKey(side[0], side[1]));
  }
  const std::size_t first = triangles.size() / 3;
  const vtkIdType firstPoint = points.GetNumberOfPoints();
  auto restart = [&]()
  {
    triangles.resize(3 * first);
    points.Truncate(firstPoint);
  };
  std::vector<vtkIdType> stuck; // line points where the front got stuck
  // A front that closed only by clipping ears off its last holes or by
  // reopening, or a mesh made from the host faces, may have triangles that
  // cross: such a mesh is refused like a front that cannot close, unless
  // the patch's host faces intersect already (the mesh follows them).
  int hostIntersects = -1; // not known yet
  // Last resorts: the first such mesh (`crossed`), and the first mesh from
  // the host faces refused for a chord of a patch meshed before (`collided`).
  struct Kept
  {
    vtkIdType Pairs = 0; ///< of intersecting triangles
    vtkRemeshMeshPoints Points;
    std::vector<vtkIdType> Triangles;
  } crossed, collided;
  auto crosses = [&](vtkRemeshStatus& result)
  {
    if (!result.Ok)
    {
      return;
    }
    const vtkIdType pairs = IntersectingPairs(points, triangles, first);
    if (pairs == 0)
    {
      return;
    }
    if (hostIntersects < 0)
    {
      hostIntersects = HostIntersectingPairs(host, patches, patch) > 0 ? 1 : 0;
    }
    if (hostIntersects == 0)
    {
      ++frontCounts.Intersecting;
      if (crossed.Pairs == 0)
      {
        crossed.Pairs = pairs;
        crossed.Points = points;
        crossed.Triangles = triangles;
      }
      result = { false, std::to_string(pairs) + " pair(s) of its triangles intersect" };
    }
  };
  // Whether the front refuses triangles of three line points turned from
  // the patch (vtkRemeshAdvancingFront::RejectTurnedLineTriangles).
  bool strictLines = true;
  // A front that went over its work limit (its points crowd together far
  // below the size): no other size, bound or set of lines is tried, the
  // patch goes to its host faces at once.
  vtkRemeshStatus crowded;
  auto advance = [&](const std::vector<std::array<vtkIdType, 2>>& sides,
                   int attempts,
                   bool rejectTurned = true,
                   int firstAttempt = 0)
  {
    const double sizeScale[] = { 1.0, 0.92, 1.08, 0.85 };
    const double angleScale[] = { 1.0, 0.8, 1.0, 0.67 };
    vtkRemeshStatus result;
    stuck.clear();
    if (!crowded.Ok)
    {
      return crowded; // another try would run into the same work limit
    }
    for (int attempt = firstAttempt; attempt < attempts; ++attempt)
    {
      if (attempt > 0)
      {
        restart();
        ++retries;
      }
      vtkRemeshSizingField attemptSize = size;
      attemptSize.TargetSize *= sizeScale[attempt];
      vtkRemeshAdvancingFront advancing;
      advancing.MinimumAngle = minimumAngle * angleScale[attempt];
      if (attempt == 0)
      {
        // The first try's reopenings remesh the stuck spot at the sizes of
        // the whole-patch retries below (from the second on: the first is
        // plain), so a spot is tried again at another size where it is
        // before the whole patch is; the retries reopen plainly.
        advancing.ReopenScales = { 1.0, sizeScale[3], sizeScale[2], sizeScale[3], sizeScale[1] };
      }
      advancing.Visibility = visibility;
      advancing.Patch = patch;
      advancing.ExpectedEulerCharacteristic = euler;
      advancing.TakenEdges = &taken;
      advancing.LineEdges = &lineEdges;
      advancing.PatchLineEdges = &ownLineEdges;
      advancing.StuckLinePoints = &stuck;
      advancing.RejectTurnedTriangles = rejectTurned;
      advancing.RejectTurnedLineTriangles = rejectTurned && strictLines;
      if (progress)
      {
        advancing.Progress = [&](double fraction)
        {
          stopped = stopped || progress(fraction);
          return stopped;
        };
      }
      const vtkIdType closings = frontCounts.EarClipped + frontCounts.Reopened;
      const vtkIdType outOfWork = frontCounts.OutOfWork;
      result = advancing.Execute(locator, attemptSize, sides, points, triangles, frontCounts);
      if (frontCounts.OutOfWork > outOfWork)
      {
        crowded = result;
        break;
      }
      if (frontCounts.EarClipped + frontCounts.Reopened > closings)
      {
        crosses(result);
      }
      if (result.Ok && triangles.size() == 3 * first)
      {
        // Every side met its reverse (a boundary that runs out and back
        // along the same points, on a defective input): a patch of host
        // faces would silently be missing from the output.
        result = { false, "its front closed without a triangle" };
      }
      if (result.Ok || stopped)
      {
        break;
      }
    }
    return result;
  };
  // When nothing else meshes the patch: the first mesh refused for its
  // crossing triangles, with a warning, else the failure `message`.
  auto keepCrossed = [&](const std::string& message)
  {
    if (crossed.Pairs == 0 && !collided.Triangles.empty())
    {
      points = std::move(collided.Points);
      triangles = std::move(collided.Triangles);
      flawed = true;
      warning = "no mesh of it that leaves the edges of the patches meshed before alone was "
                "found (" +
        message + "); the one from its host faces is kept, and overlaps one of them";
      return vtkRemeshStatus{};
    }
    if (crossed.Pairs == 0)
    {
      return vtkRemeshStatus{ false, message };
    }
    points = std::move(crossed.Points);
    triangles = std::move(crossed.Triangles);
    flawed = true;
    warning = "no mesh of it without crossing triangles was found (" + message +
      "); one with " + std::to_string(crossed.Pairs) + " pair(s) of intersecting triangles is kept";
    return vtkRemeshStatus{};
  };
  auto local = [&]()
  {
    restart();
    vtkRemeshLocalRemesher remesher;
    remesher.Patch = patch;
    remesher.ExpectedEulerCharacteristic = euler;
    vtkRemeshStatus result = remesher.Execute(
      locator, host, features, patches, linePoints, size, front, points, triangles, localCounts);
    // It does not see the chords that the patches meshed before took: where
    // the two sheets of a flattened part meet (x43's fin tips with feature
    // angle 20), it took the chord the other sheet had, and four triangles
    // met on it.
    if (result.Ok && TakesAny(triangles, first, taken))
    {
      if (collided.Triangles.empty())
      {
        collided.Points = points;
        collided.Triangles = triangles;
      }
      result = { false, "its mesh took an edge that a patch meshed before has" };
    }
    crosses(result);
    return result;
  };
  const std::vector<vtkIdType> isolated =
    IsolatedCorners(host, features, patches, linePoints, patch);
  if (!isolated.empty())
  {
    const vtkRemeshStatus kept = local();
    if (kept.Ok)
    {
      return kept;
    }
    restart();
    const vtkIdType refused = frontCounts.TurnedLineTriangles;
    vtkRemeshStatus advanced = advance(front, 4);
    if (!advanced.Ok && !stopped && frontCounts.TurnedLineTriangles > refused)
    {
      strictLines = false; // as below
      restart();
      advanced = advance(front, 4);
    }
    if (stopped)
    {
      return aborted;
    }
    if (advanced.Ok)
    {
      // The corners the front cannot see go into its triangles.
      const vtkIdType inserted =
        vtkRemeshCornerInsertion::Execute(points, isolated, first, triangles);
      warning = "meshing it from its host faces to keep a corner on none of its lines failed (" +
        kept.Message + "); the front meshed it and " + std::to_string(inserted) + " of " +
        std::to_string(isolated.size()) + " such corner(s) were put into its triangles";
    }
    return advanced.Ok ? advanced
                       : keepCrossed("meshing it from its host faces to keep a corner on none "
                                     "of its lines failed (" +
                           kept.Message + "), and so did the front: " + advanced.Message);
  }
  // Where the front got stuck at an inner line of the patch, that line is
  // given up and the front runs again (a few times, each time without the
  // inner lines it got stuck at so far), before the whole patch is meshed
  // from its host faces: a ridge inside a patch is the feature least worth
  // the front's quality over the whole patch. On a large patch (a scan of
  // one patch at a fine size) that comes right after the first try, before
  // the whole patch is meshed again at other sizes (then with all its lines
  // again), since each such try costs the whole patch.
  const auto inner = InnerLines(patches, linePoints, patch);
  const bool large =
    !inner.empty() && PatchArea(host, patches, patch) >
                        LargePatchTriangles * 0.433 * size.TargetSize * size.TargetSize;
  std::vector<vtkIdType> leftOut;
  auto frontThenInner = [&](vtkRemeshStatus& advanced)
  {
    vtkRemeshStatus without;
    for (int phase = large ? 0 : 1; phase < 2; ++phase)
    {
      if (phase == 0)
      {
        advanced = advance(front, 1);
      }
      else
      {
        if (large)
        {
          restart();
        }
        advanced = advance(front, 4, true, large ? 1 : 0);
      }
      leftOut.clear();
      without = advanced;
      for (int round = 0; round < 3 && !without.Ok && !stopped && !inner.empty(); ++round)
      {
        const std::size_t before = leftOut.size();
        std::sort(stuck.begin(), stuck.end());
        for (const auto& line : inner)
        {
          const bool touched = std::any_of(line.second.begin(),
            line.second.end(),
            [&](vtkIdType id) { return std::binary_search(stuck.begin(), stuck.end(), id); });
          if (touched && !std::binary_search(leftOut.begin(), leftOut.end(), line.first))
          {
            leftOut.insert(
              std::upper_bound(leftOut.begin(), leftOut.end(), line.first), line.first);
          }
        }
        if (leftOut.size() == before)
        {
          break; // stuck elsewhere: giving up more lines would not help
        }
        restart();
        without = advance(PatchFront(patches, linePoints, patch, leftOut), 2);
      }
      if (without.Ok || stopped)
      {
        break;
      }
    }
    return without;
  };
  vtkRemeshStatus advanced;
  const vtkIdType refused = frontCounts.TurnedLineTriangles;
  vtkRemeshStatus without = frontThenInner(advanced);
  if (!without.Ok && !stopped && frontCounts.TurnedLineTriangles > refused)
  {
    // Then as before the check against turned triangles of line points
    // (where it refused one: else the same again): a front that closes only
    // by turning one over (a fold) still beats the whole patch meshed from
    // its host faces (the camel head scan at d/50).
    strictLines = false;
    restart();
    without = frontThenInner(advanced);
  }
  if (stopped)
  {
    return aborted;
  }
  if (without.Ok)
  {
    if (!leftOut.empty())
    {
      frontCounts.DroppedInnerLines += static_cast<vtkIdType>(leftOut.size());
      warning = "the advancing front could not close round " + std::to_string(leftOut.size()) +
        " inner line(s) of the patch (" + advanced.Message +
        "); they were given up and the front closed without them";
    }
    return without;
  }
  const vtkRemeshStatus kept = local();
  if (kept.Ok)
  {
    warning = "the advancing front could not close (" + advanced.Message +
      "); it was meshed from its host faces instead";
    return kept;
  }
  // Last: a closed front with triangles turned over is better than none.
  restart();
  const vtkRemeshStatus turned = advance(front, 4, false);
  if (stopped)
  {
    return aborted;
  }
  if (turned.Ok)
  {
    flawed = true;
    warning = "the advancing front could not close (" + advanced.Message +
      ") and meshing it from its host faces failed (" + kept.Message +
      "); the front's mesh with triangles turned over is kept";
    return turned;
  }
  return keepCrossed(
    advanced.Message + "; meshing it from its host faces failed too: " + kept.Message);
}

// Adds to `taken` every edge of the triangles from `first` on that joins two
// line points or corners (the ids below `linePointCount`) and is no line
// edge: the chords of a patch, which no other patch may take
// (vtkRemeshAdvancingFront::TakenEdges).
void TakeChords(const std::vector<vtkIdType>& triangles,
  std::size_t first,
  vtkIdType linePointCount,
  const vtkRemeshEdgeSet& lineEdges,
  vtkRemeshEdgeSet& taken)
{
  for (std::size_t t = first; t < triangles.size() / 3; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      if (a >= linePointCount || b >= linePointCount)
      {
        continue;
      }
      const std::uint64_t key = vtkRemeshEdgeSet::UndirectedKey(a, b);
      if (!lineEdges.Contains(key))
      {
        taken.Insert(key);
      }
    }
  }
}

// The batches and the merge (see the header).
struct PatchMeshing
{
  const vtkRemeshHostSurface& Host;
  const vtkRemeshFeatures& Features;
  const vtkRemeshPatches& Patches;
  const vtkRemeshLinePoints& LinePoints;
  const vtkRemeshSizingField& Size;
  double MinimumAngle;
  const vtkRemeshVisibility* Visibility;
  std::vector<long> Euler; ///< per patch, V - E + F on the host

  vtkRemeshPatchMeshing::Result Out; ///< counts added up in patch order

  /// What one patch made on its own: its new points, numbered from the line
  /// points on, and its triangles.
  struct Mesh
  {
    vtkRemeshStatus Result;
    std::string Warning;
    bool Flawed = false;        ///< kept although its triangles cross, overlap or turn over
    vtkRemeshMeshPoints Points; ///< the new points only
    std::vector<vtkIdType> Triangles;
    vtkRemeshAdvancingFront::Counts Front;
    vtkRemeshLocalRemesher::Counts Local;
    vtkIdType Retries = 0;
  };

  /// See vtkRemeshPatchMeshing::Execute.
  vtkRemeshStatus Execute(const std::vector<vtkRemeshHostLocator*>& locators,
    vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    std::vector<vtkIdType>& trianglePatch,
    const std::function<bool(double)>& progress,
    const std::function<void(vtkIdType, const std::string&, bool)>& warn)
  {
    const vtkIdType linePointCount = points.GetNumberOfPoints();
    const vtkRemeshMeshPoints linePoints = points;
    vtkRemeshEdgeSet lineEdges, taken;
    for (const auto& line : this->LinePoints.Points)
    {
      for (std::size_t i = 0; i + 1 < line.size(); ++i)
      {
        lineEdges.Insert(vtkRemeshEdgeSet::UndirectedKey(line[i], line[i + 1]));
      }
    }
    // Per thread: the line points to mesh a patch on.
    vtkSMPThreadLocal<vtkRemeshMeshPoints> workspaces;
    const vtkIdType n = this->Patches.NumberOfPatches;
    const bool alone = n == 1; // nothing to do side by side
    // Batches of a few patches per thread; the calling thread reports
    // progress after each patch it meshes, and every thread stops taking
    // patches once that asked to abort.
    const vtkIdType batch = 4 * std::max(1, vtkSMPTools::GetEstimatedNumberOfThreads());
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<vtkIdType> done(0);
    std::atomic<bool> stop(false);
    auto meshed = [&](vtkIdType count)
    {
      const vtkIdType total = done += count;
      if (std::this_thread::get_id() == caller &&
        progress(static_cast<double>(total) / static_cast<double>(n)))
      {
        stop = true;
      }
    };
    // Within a patch's front: the calling thread reports, every thread stops.
    const std::function<bool(double)> within = [&](double fraction)
    {
      if (std::this_thread::get_id() == caller &&
        progress((static_cast<double>(done) + fraction) / static_cast<double>(n)))
      {
        stop = true;
      }
      return stop.load();
    };
    const vtkRemeshEdgeSet none;
    std::vector<Mesh> meshes;
    for (vtkIdType begin = 0; begin < n && !stop; begin += batch)
    {
      const vtkIdType end = std::min(n, begin + batch);
      meshes.assign(static_cast<std::size_t>(end - begin), Mesh());
      if (!alone)
      {
        vtkSMPTools::For(begin,
          end,
          1,
          [&](vtkIdType first, vtkIdType last)
          {
            vtkRemeshMeshPoints& workspace = workspaces.Local();
            if (workspace.GetNumberOfPoints() < linePointCount)
            {
              workspace = linePoints; // this thread's first patch
            }
            for (vtkIdType patch = first; patch < last && !stop; ++patch)
            {
              Mesh& mesh = meshes[static_cast<std::size_t>(patch - begin)];
              workspace.Truncate(linePointCount);
              this->MeshOne(*locators[patch], workspace, none, lineEdges, within, mesh);
              mesh.Points = Slice(workspace, linePointCount);
              meshed(1);
            }
          });
      }
      if (stop)
      {
        break;
      }
      // Merged in order; what the patches before took decides who meshes again.
      for (vtkIdType patch = begin; patch < end; ++patch)
      {
        Mesh& mesh = meshes[static_cast<std::size_t>(patch - begin)];
        // Meshed here, onto the merged points (its new points go straight
        // there): the one patch of a surface, a patch that failed on its own
        // (it may not, seeing what the patches before it took) or took an
        // edge that one of them took.
        const bool here = alone || !mesh.Result.Ok || TakesAny(mesh.Triangles, 0, taken);
        if (here)
        {
          mesh = Mesh();
          this->MeshOne(*locators[patch], points, taken, lineEdges, within, mesh);
          if (stop)
          {
            this->Out.Aborted = true;
            return { false, "" };
          }
        }
        this->Add(mesh);
        if (!mesh.Warning.empty())
        {
          warn(patch, mesh.Warning, mesh.Flawed);
        }
        if (!mesh.Result.Ok)
        {
          this->Out.FailedPatch = patch;
          return { false,
            "patch " + std::to_string(patch) + " (" +
              std::to_string(locators[patch]->GetFaces().size()) +
              " host faces): " + mesh.Result.Message };
        }
        const std::size_t first = triangles.size() / 3;
        if (here)
        {
          triangles.insert(triangles.end(), mesh.Triangles.begin(), mesh.Triangles.end());
        }
        else
        {
          Merge(mesh, linePointCount, points, triangles);
        }
        trianglePatch.resize(triangles.size() / 3, patch);
        TakeChords(triangles, first, linePointCount, lineEdges, taken);
        mesh = Mesh(); // its memory back
      }
      if (alone)
      {
        meshed(1);
      }
    }
    this->Out.Aborted = stop;
    return { !stop, "" };
  }

private:
  // Meshes one patch onto `points` (the line points, then the new points),
  // into `mesh`, leaving alone the edges in `taken`.
  void MeshOne(vtkRemeshHostLocator& locator,
    vtkRemeshMeshPoints& points,
    const vtkRemeshEdgeSet& taken,
    const vtkRemeshEdgeSet& lineEdges,
    const std::function<bool(double)>& progress,
    Mesh& mesh) const
  {
    const vtkIdType patch = locator.GetPatch();
    mesh.Result = MeshPatch(locator,
      this->Host,
      this->Features,
      this->Patches,
      this->LinePoints,
      this->Size,
      this->Euler[patch],
      this->MinimumAngle,
      this->Visibility,
      points,
      mesh.Triangles,
      mesh.Front,
      mesh.Local,
      mesh.Retries,
      taken,
      lineEdges,
      mesh.Warning,
      mesh.Flawed,
      progress);
  }

  void Add(const Mesh& mesh)
  {
    this->Out.Front += mesh.Front;
    this->Out.Local += mesh.Local;
    this->Out.Retries += mesh.Retries;
  }

  // The points of `points` from `first` on.
  static vtkRemeshMeshPoints Slice(const vtkRemeshMeshPoints& points, vtkIdType first)
  {
    vtkRemeshMeshPoints slice;
    const std::size_t k = static_cast<std::size_t>(first);
    slice.X.assign(points.X.begin() + 3 * k, points.X.end());
    slice.HostFace.assign(points.HostFace.begin() + k, points.HostFace.end());
    slice.Bary.assign(points.Bary.begin() + 3 * k, points.Bary.end());
    slice.Kind.assign(points.Kind.begin() + k, points.Kind.end());
    slice.Owner.assign(points.Owner.begin() + k, points.Owner.end());
    return slice;
  }

  // Appends a patch's new points and its triangles, renumbered after the
  // points there.
  static void Merge(const Mesh& mesh,
    vtkIdType linePointCount,
    vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles)
  {
    const vtkIdType shift = points.GetNumberOfPoints() - linePointCount;
    points.X.insert(points.X.end(), mesh.Points.X.begin(), mesh.Points.X.end());
    points.HostFace.insert(
      points.HostFace.end(), mesh.Points.HostFace.begin(), mesh.Points.HostFace.end());
    points.Bary.insert(points.Bary.end(), mesh.Points.Bary.begin(), mesh.Points.Bary.end());
    points.Kind.insert(points.Kind.end(), mesh.Points.Kind.begin(), mesh.Points.Kind.end());
    points.Owner.insert(points.Owner.end(), mesh.Points.Owner.begin(), mesh.Points.Owner.end());
    for (vtkIdType id : mesh.Triangles)
    {
      triangles.push_back(id < linePointCount ? id : id + shift);
    }
  }
};

} // namespace

//------------------------------------------------------------------------------
vtkRemeshPatchMeshing::Result vtkRemeshPatchMeshing::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const vtkRemeshLinePoints& linePoints,
  const vtkRemeshSizingField& size,
  const std::vector<vtkRemeshHostLocator*>& locators,
  vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  std::vector<vtkIdType>& trianglePatch,
  const std::function<bool(double)>& progress,
  const std::function<void(vtkIdType, const std::string&, bool)>& warn) const
{
  PatchMeshing meshing{ host,
    features,
    patches,
    linePoints,
    size,
    this->MinimumAngle,
    this->Visibility,
    PatchEulerCharacteristics(host, patches) };
  const vtkRemeshStatus status =
    meshing.Execute(locators, points, triangles, trianglePatch, progress, warn);
  Result result = meshing.Out;
  result.Status = status;
  return result;
}
