// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDiscreteSurfaceRemesher.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRemeshAdvancingFront.h"
#include "vtkRemeshAssembly.h"
#include "vtkRemeshCornerInsertion.h"
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshFeatureStages.h"
#include "vtkRemeshFidelity.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshImprovement.h"
#include "vtkRemeshLineDiscretization.h"
#include "vtkRemeshLinePruning.h"
#include "vtkRemeshLineSmoothing.h"
#include "vtkRemeshLocalRemesher.h"
#include "vtkRemeshSizeFromGeometry.h"
#include "vtkRemeshSizingField.h"
#include "vtkRemeshSurfaceOutput.h"
#include "vtkRemeshSurfaceRecovery.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <thread>

vtkStandardNewMacro(vtkDiscreteSurfaceRemesher);

namespace
{
void AddValue(vtkFieldData* fieldData, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fieldData->AddArray(array);
}

// V - E + F of a triangulation (3 ids per triangle; unused points do not count).
long EulerCharacteristic(const std::vector<vtkIdType>& triangles)
{
  std::vector<char> used;
  for (vtkIdType id : triangles)
  {
    if (static_cast<std::size_t>(id) >= used.size())
    {
      used.resize(static_cast<std::size_t>(id) + 1, 0);
    }
    used[id] = 1;
  }
  const long v = static_cast<long>(std::count(used.begin(), used.end(), 1));
  const long e = static_cast<long>(vtkRemeshAssembly::Edges(triangles).size());
  return v - e + static_cast<long>(triangles.size() / 3);
}

// V - E + F of every patch of the host: of its faces, their edges and their
// vertices, as EulerCharacteristic() counts the patch's triangles. One pass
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
  vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  vtkRemeshAdvancingFront::Counts& frontCounts,
  vtkRemeshLocalRemesher::Counts& localCounts,
  vtkIdType& retries,
  const vtkRemeshEdgeSet& taken,
  std::string& warning,
  const std::function<bool(double)>& progress = nullptr)
{
  warning.clear();
  // `progress` (the fraction of the front done; true: stop) stops every
  // attempt: the patch then fails with "aborted".
  bool stopped = false;
  const vtkRemeshStatus aborted{ false, "aborted" };
  const vtkIdType patch = locator.GetPatch();
  const std::vector<std::array<vtkIdType, 2>> front = PatchFront(patches, linePoints, patch);
  const std::size_t first = triangles.size() / 3;
  const vtkIdType firstPoint = points.GetNumberOfPoints();
  auto restart = [&]()
  {
    triangles.resize(3 * first);
    points.Truncate(firstPoint);
  };
  std::vector<vtkIdType> stuck; // line points where the front got stuck
  auto advance = [&](const std::vector<std::array<vtkIdType, 2>>& sides, int attempts,
                   bool rejectTurned = true)
  {
    const double sizeScale[] = { 1.0, 0.92, 1.08, 0.85 };
    const double angleScale[] = { 1.0, 0.8, 1.0, 0.67 };
    vtkRemeshStatus result;
    stuck.clear();
    for (int attempt = 0; attempt < attempts; ++attempt)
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
      advancing.Patch = patch;
      advancing.ExpectedEulerCharacteristic = euler;
      advancing.TakenEdges = &taken;
      advancing.StuckLinePoints = &stuck;
      advancing.RejectTurnedTriangles = rejectTurned;
      if (progress)
      {
        advancing.Progress = [&](double fraction)
        {
          stopped = stopped || progress(fraction);
          return stopped;
        };
      }
      result = advancing.Execute(locator, attemptSize, sides, points, triangles, frontCounts);
      if (result.Ok || stopped)
      {
        break;
      }
    }
    return result;
  };
  auto local = [&]()
  {
    restart();
    vtkRemeshLocalRemesher remesher;
    remesher.Patch = patch;
    remesher.ExpectedEulerCharacteristic = euler;
    return remesher.Execute(
      locator, host, features, patches, linePoints, size, front, points, triangles, localCounts);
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
    const vtkRemeshStatus advanced = advance(front, 4);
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
                       : vtkRemeshStatus{ false,
                           "meshing it from its host faces to keep a corner on none of its "
                           "lines failed (" +
                             kept.Message + "), and so did the front: " + advanced.Message };
  }
  const vtkRemeshStatus advanced = advance(front, 4);
  if (advanced.Ok || stopped)
  {
    return stopped ? aborted : advanced;
  }
  // Where the front got stuck at an inner line of the patch, that line is
  // given up and the front runs again (a few times, each time without the
  // inner lines it got stuck at so far), before the whole patch is meshed
  // from its host faces: a ridge inside a patch is the feature least worth
  // the front's quality over the whole patch.
  const auto inner = InnerLines(patches, linePoints, patch);
  std::vector<vtkIdType> leftOut;
  vtkRemeshStatus without = advanced;
  for (int round = 0; round < 3 && !without.Ok && !inner.empty(); ++round)
  {
    const std::size_t before = leftOut.size();
    std::sort(stuck.begin(), stuck.end());
    for (const auto& line : inner)
    {
      const bool touched = std::any_of(line.second.begin(), line.second.end(),
        [&](vtkIdType id) { return std::binary_search(stuck.begin(), stuck.end(), id); });
      if (touched && !std::binary_search(leftOut.begin(), leftOut.end(), line.first))
      {
        leftOut.insert(std::upper_bound(leftOut.begin(), leftOut.end(), line.first), line.first);
      }
    }
    if (leftOut.size() == before)
    {
      break; // stuck elsewhere: giving up more lines would not help
    }
    restart();
    without = advance(PatchFront(patches, linePoints, patch, leftOut), 2);
    if (stopped)
    {
      return aborted;
    }
  }
  if (without.Ok)
  {
    frontCounts.DroppedInnerLines += static_cast<vtkIdType>(leftOut.size());
    warning = "the advancing front could not close round " + std::to_string(leftOut.size()) +
      " inner line(s) of the patch (" + advanced.Message +
      "); they were given up and the front closed without them";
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
    warning = "the advancing front could not close (" + advanced.Message +
      ") and meshing it from its host faces failed (" + kept.Message +
      "); the front's mesh with triangles turned over is kept";
    return turned;
  }
  return { false,
    advanced.Message + "; meshing it from its host faces failed too: " + kept.Message };
}

// The edges of the triangles from `first` on that join two boundary points
// (line points, corners) and are no line edge: inner edges of that patch.
void TakeInnerEdges(const vtkRemeshMeshPoints& points,
  const vtkRemeshEdgeSet& lineEdges,
  const std::vector<vtkIdType>& triangles,
  std::size_t first,
  vtkRemeshEdgeSet& taken)
{
  for (std::size_t t = first; t < triangles.size() / 3; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
      if (points.Kind[a] == vtkRemeshPointKind::Interior ||
        points.Kind[b] == vtkRemeshPointKind::Interior)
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

// Step 3 for every patch. Patches are meshed side by side (vtkSMPTools), a
// few per thread at a time, each into its own copy of the line points and
// seeing no other patch, then merged in patch order. A patch that took a
// chord between line points that a patch merged before it took too (two
// patches that share all of a small boundary; vtkRemeshAdvancingFront::
// TakenEdges), or that failed on its own, is meshed again at its turn to
// merge, seeing all the patches before it: what meshing them one after
// another gives, and the same mesh for any number of threads.
struct PatchMeshing
{
  const vtkRemeshHostSurface& Host;
  const vtkRemeshFeatures& Features;
  const vtkRemeshPatches& Patches;
  const vtkRemeshLinePoints& LinePoints;
  const vtkRemeshSizingField& Size;
  double MinimumAngle;
  std::vector<long> Euler; ///< per patch, V - E + F on the host

  vtkRemeshAdvancingFront::Counts Front;
  vtkRemeshLocalRemesher::Counts Local;
  vtkIdType Retries = 0;
  bool Aborted = false;

  /// What one patch made on its own: its new points, numbered from the line
  /// points on, and its triangles.
  struct Mesh
  {
    vtkRemeshStatus Result;
    std::string Warning;
    vtkRemeshMeshPoints Points; ///< the new points only
    std::vector<vtkIdType> Triangles;
    vtkRemeshAdvancingFront::Counts Front;
    vtkRemeshLocalRemesher::Counts Local;
    vtkIdType Retries = 0;
  };

  /// `points` holds the line points; the patches' points and triangles are
  /// appended. `progress` gets the fraction done and returns true to abort;
  /// `warn` gets a patch's warning, in patch order.
  vtkRemeshStatus Execute(const std::vector<vtkRemeshHostLocator*>& locators,
    vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    std::vector<vtkIdType>& trianglePatch,
    const std::function<bool(double)>& progress,
    const std::function<void(vtkIdType, const std::string&)>& warn)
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
    struct Workspace
    {
      bool Ready = false;
      vtkRemeshMeshPoints Points;
    };
    vtkSMPThreadLocal<Workspace> workspaces;
    const vtkIdType n = this->Patches.NumberOfPatches;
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
      const bool alone = n == 1; // nothing to do side by side
      meshes.assign(static_cast<std::size_t>(end - begin), Mesh());
      if (!alone)
      {
        vtkSMPTools::For(begin,
          end,
          1,
          [&](vtkIdType first, vtkIdType last)
          {
            Workspace& workspace = workspaces.Local();
            if (!workspace.Ready)
            {
              workspace.Points = linePoints;
              workspace.Ready = true;
            }
            for (vtkIdType patch = first; patch < last && !stop; ++patch)
            {
              Mesh& mesh = meshes[static_cast<std::size_t>(patch - begin)];
              workspace.Points.Truncate(linePointCount);
              mesh.Result = MeshPatch(*locators[patch], this->Host, this->Features,
                this->Patches, this->LinePoints, this->Size, this->Euler[patch],
                this->MinimumAngle, workspace.Points, mesh.Triangles, mesh.Front, mesh.Local,
                mesh.Retries, none, mesh.Warning, within);
              mesh.Points = Slice(workspace.Points, linePointCount);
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
        const bool here =
          alone || !mesh.Result.Ok || TakesAny(mesh.Triangles, linePointCount, lineEdges, taken);
        if (here)
        {
          mesh = Mesh();
          mesh.Result = MeshPatch(*locators[patch], this->Host, this->Features, this->Patches,
            this->LinePoints, this->Size, this->Euler[patch], this->MinimumAngle, points,
            mesh.Triangles, mesh.Front, mesh.Local, mesh.Retries, taken, mesh.Warning, within);
          if (stop)
          {
            this->Aborted = true;
            return {};
          }
        }
        this->Add(mesh);
        if (!mesh.Warning.empty())
        {
          warn(patch, mesh.Warning);
        }
        if (!mesh.Result.Ok)
        {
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
        TakeInnerEdges(points, lineEdges, triangles, first, taken);
        mesh = Mesh(); // its memory back
      }
      if (alone)
      {
        meshed(1);
      }
    }
    if (stop)
    {
      this->Aborted = true;
      return {};
    }
    return { true, "" };
  }

private:
  void Add(const Mesh& mesh)
  {
    this->Front.Triangles += mesh.Front.Triangles;
    this->Front.NewPoints += mesh.Front.NewPoints;
    this->Front.ExistingPoints += mesh.Front.ExistingPoints;
    this->Front.Retries += mesh.Front.Retries;
    this->Front.EarClipped += mesh.Front.EarClipped;
    this->Front.Reopened += mesh.Front.Reopened;
    this->Front.DroppedDanglingLines += mesh.Front.DroppedDanglingLines;
    this->Front.DroppedInnerLines += mesh.Front.DroppedInnerLines;
    this->Local.Patches += mesh.Local.Patches;
    this->Local.Splits += mesh.Local.Splits;
    this->Local.Collapses += mesh.Local.Collapses;
    this->Local.Swaps += mesh.Local.Swaps;
    this->Local.Moves += mesh.Local.Moves;
    this->Retries += mesh.Retries;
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

  // Whether the triangles take an edge between two line points that is no
  // line edge and is in `taken`.
  static bool TakesAny(const std::vector<vtkIdType>& triangles,
    vtkIdType linePointCount,
    const vtkRemeshEdgeSet& lineEdges,
    const vtkRemeshEdgeSet& taken)
  {
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = triangles[t + k], b = triangles[t + (k + 1) % 3];
        if (a < linePointCount && b < linePointCount)
        {
          const std::uint64_t key = vtkRemeshEdgeSet::UndirectedKey(a, b);
          if (!lineEdges.Contains(key) && taken.Contains(key))
          {
            return true;
          }
        }
      }
    }
    return false;
  }
};

// The fraction of triangle sides within [h/sqrt 2, h sqrt 2] of the size
// asked for at their midpoints (the band of the sizing field; with a uniform
// size, the band of the target).
double EdgesInLocalBand(const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& triangles,
  const vtkRemeshSizingField& size)
{
  std::size_t inBand = 0;
  for (std::size_t k = 0; k < triangles.size(); ++k)
  {
    const double* a = points.GetPoint(triangles[k]);
    const double* b = points.GetPoint(triangles[k % 3 == 2 ? k - 2 : k + 1]);
    const double mid[3] = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
    const double length = std::sqrt(vtkMath::Distance2BetweenPoints(a, b)) / size.Size(mid);
    inBand += (length >= std::sqrt(0.5) && length <= std::sqrt(2.0)) ? 1 : 0;
  }
  return triangles.empty() ? 1.0 : static_cast<double>(inBand) / triangles.size();
}

// Field data of the surface recovery and of the fidelity measurement.
void AddRecoveryValues(vtkFieldData* fieldData,
  const vtkRemeshSurfaceRecovery::Counts& counts,
  const vtkRemeshFidelity::Distances* distances,
  double recoverySeconds,
  double fidelitySeconds)
{
  AddValue(fieldData, "RecoveryMovedPoints", static_cast<double>(counts.Moved));
  AddValue(fieldData, "RecoveryUndonePoints", static_cast<double>(counts.Undone));
  AddValue(fieldData, "RecoveryBadTriangles", static_cast<double>(counts.BadTriangles));
  AddValue(
    fieldData, "RecoveryIntersectingPairs", static_cast<double>(counts.IntersectingPairs));
  AddValue(fieldData, "TimeRecovery", recoverySeconds);
  if (!distances)
  {
    return;
  }
  const std::pair<const char*, double> values[] = {
    { "DistanceMaxOutToIn", distances->MaxOutToIn },
    { "DistanceMeanOutToIn", distances->MeanOutToIn },
    { "DistanceMaxInToOut", distances->MaxInToOut },
    { "DistanceMeanInToOut", distances->MeanInToOut },
  };
  for (const auto& value : values)
  {
    AddValue(fieldData, value.first, value.second);
    AddValue(fieldData,
      (std::string(value.first) + "Relative").c_str(),
      distances->Relative(value.second));
  }
  AddValue(fieldData,
    "DistanceSamples",
    static_cast<double>(distances->SamplesOutToIn + distances->SamplesInToOut));
  AddValue(fieldData, "TimeFidelity", fidelitySeconds);
}
}

//------------------------------------------------------------------------------
vtkDiscreteSurfaceRemesher::vtkDiscreteSurfaceRemesher() = default;

//------------------------------------------------------------------------------
vtkDiscreteSurfaceRemesher::~vtkDiscreteSurfaceRemesher()
{
  this->SetRegionArrayName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkDiscreteSurfaceRemesher::ReportProgress(double fraction)
{
  return vtkRemeshFeatureStages::ReportProgress(this, fraction);
}

//------------------------------------------------------------------------------
int vtkDiscreteSurfaceRemesher::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || input->GetNumberOfCells() == 0)
  {
    return 1; // empty in, empty out
  }
  vtkNew<vtkTimerLog> timer;

  // 1. Feature recovery (§2): host, ridges, corners, lines, patches.
  vtkRemeshFeatureStages stages;
  stages.FeatureAngle = this->FeatureAngle;
  stages.CornerAngle = this->CornerAngle;
  stages.RegionArrayName = this->RegionArrayName ? this->RegionArrayName : "";
  const vtkRemeshStatus status = stages.Execute(
    input, nullptr, [this](double fraction) { return this->ReportProgress(0.15 * fraction); });
  int result = 1;
  if (!stages.Report(this, status, "Cannot remesh", result))
  {
    return result;
  }
  const auto& host = stages.Host;
  auto& patches = stages.Patches;

  // The desired size: uniform for now, from the bounds when not given.
  const auto& b = host.Bounds;
  const double diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  vtkRemeshSizingField size;
  size.TargetSize =
    this->TargetEdgeLength > 0.0 ? this->TargetEdgeLength : this->RelativeEdgeLength * diagonal;
  size.MinimumSize = this->MinimumEdgeLength;
  size.MaximumSize = this->MaximumEdgeLength > 0.0 ? this->MaximumEdgeLength : VTK_DOUBLE_MAX;
  const double h = size.Size(nullptr);
  if (!(h > 0.0) || !std::isfinite(h))
  {
    vtkErrorMacro("Cannot remesh: the target edge length " << h << " is not positive.");
    return 0;
  }

  // Features smaller than the mesh can show: islands of a patch smaller than
  // a few triangles of the new mesh, and short dangling ridges.
  const vtkIdType suppressedRidges =
    this->SmallPatchArea > 0.0 ? stages.SuppressSmallPatches(this->SmallPatchArea * h * h) : 0;
  // Dangling ridges shorter than the mesh can show are not features here.
  std::vector<char> prunedLines;
  const vtkIdType pruned = vtkRemeshLinePruning().Execute(
    host, stages.Features, this->DanglingLineLength * h, patches, prunedLines);
  for (vtkIdType& line : stages.Features.EdgeLine)
  {
    line = line >= 0 && prunedLines[line] ? -1 : line; // inner edges from now on
  }

  // Where the geometry asks for less than h (AdaptiveSize): curvature and
  // bent lines, graded.
  timer->StartTimer();
  vtkRemeshSizeFromGeometry::Counts sizeCounts;
  if (this->AdaptiveSize)
  {
    vtkRemeshSizeFromGeometry geometric;
    geometric.TurnAngle = this->CurvatureAngle;
    geometric.Gradation = this->SizeGradation;
    size.Grid = geometric.Execute(host, stages.Features, patches, prunedLines, h, sizeCounts);
  }
  timer->StopTimer();
  const double sizeSeconds = timer->GetElapsedTime();

  // 2. Lines first: their points are shared by the patches on both sides.
  timer->StartTimer();
  vtkRemeshMeshPoints points;
  const vtkRemeshLinePoints linePoints =
    vtkRemeshLineDiscretization().Execute(host, stages.Features, patches, size, points);
  timer->StopTimer();
  const double lineSeconds = timer->GetElapsedTime();

  // 3. An advancing front per patch, from its discretised boundary loops
  // (local operations on its host faces where the front cannot close);
  // patches side by side, merged in patch order.
  timer->StartTimer();
  std::vector<vtkIdType> triangles, trianglePatch, triangleHost;
  std::vector<std::unique_ptr<vtkRemeshHostLocator>> locators;
  std::vector<vtkRemeshHostLocator*> patchLocators;
  for (vtkIdType patch = 0; patch < patches.NumberOfPatches; ++patch)
  {
    locators.emplace_back(new vtkRemeshHostLocator(host, patches, patch));
    patchLocators.push_back(locators.back().get());
    locators.back()->WalkAcceptance = 0.5 * h;
    locators.back()->EdgeLine = &stages.Features.EdgeLine;
  }
  PatchMeshing meshing{ host, stages.Features, patches, linePoints, size, this->MinimumAngle,
    PatchEulerCharacteristics(host, patches) };
  const vtkRemeshStatus meshed = meshing.Execute(
    patchLocators,
    points,
    triangles,
    trianglePatch,
    [this](double fraction) { return this->ReportProgress(0.15 + 0.7 * fraction); },
    [this, &patchLocators](vtkIdType patch, const std::string& warning)
    {
      vtkWarningMacro("Patch " << patch << " (" << patchLocators[patch]->GetFaces().size()
                               << " host faces): " << warning << ".");
    });
  if (meshing.Aborted)
  {
    return 1;
  }
  if (!meshed.Ok)
  {
    vtkErrorMacro("Cannot remesh " << meshed.Message << ".");
    return 0;
  }
  const vtkRemeshAdvancingFront::Counts& frontCounts = meshing.Front;
  const vtkRemeshLocalRemesher::Counts& localCounts = meshing.Local;
  const vtkIdType patchRetries = meshing.Retries;
  timer->StopTimer();
  const double frontSeconds = timer->GetElapsedTime();

  // 4. Mesh improvement: edge swaps and smoothing on the host.
  timer->StartTimer();
  vtkRemeshImprovement improvement;
  improvement.Iterations = this->SmoothingIterations;
  vtkRemeshImprovement::Counts improved =
    improvement.Execute(patchLocators, linePoints, trianglePatch, points, triangles);
  // Line points slide along their lines where needles sit between two lines,
  // then the points next to them follow once more.
  std::vector<char> nearMoved;
  const vtkIdType lineMoves = this->SmoothingIterations > 0
    ? vtkRemeshLineSmoothing().Execute(
        host, stages.Features, linePoints, triangles, points, &nearMoved)
    : 0;
  if (lineMoves > 0)
  {
    vtkRemeshImprovement again;
    again.Iterations = 1;
    again.Active = &nearMoved;
    const vtkRemeshImprovement::Counts more =
      again.Execute(patchLocators, linePoints, trianglePatch, points, triangles);
    improved.Swaps += more.Swaps;
    improved.Moves += more.Moves;
    improved.Collapses += more.Collapses;
  }
  // The host face under each triangle (for its cell data).
  for (std::size_t t = 0; t < triangles.size() / 3; ++t)
  {
    double centroid[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      const double* x = points.GetPoint(triangles[3 * t + k]);
      for (int c = 0; c < 3; ++c)
      {
        centroid[c] += x[c] / 3.0;
      }
    }
    triangleHost.push_back(
      patchLocators[trianglePatch[t]]->Project(centroid, points.HostFace[triangles[3 * t]]).Face);
  }
  vtkRemeshHostLocator::Counts locatorCounts;
  for (const auto& locator : locators)
  {
    locatorCounts.Walks += locator->GetCounts().Walks;
    locatorCounts.Octree += locator->GetCounts().Octree;
    locatorCounts.BruteForce += locator->GetCounts().BruteForce;
  }
  timer->StopTimer();
  const double improvementSeconds = timer->GetElapsedTime();
  if (this->ReportProgress(0.9))
  {
    return 1;
  }

  // 5. Surface recovery (§6): the points leave the input's facets for a
  // recovered surface (corners kept, moves that flip a triangle undone); then
  // the sampled two-sided distance to the input.
  timer->StartTimer();
  vtkRemeshSurfaceRecovery recovery;
  recovery.RecoveryMode = static_cast<vtkRemeshSurfaceRecovery::Mode>(this->RecoveryMode);
  const vtkRemeshSurfaceRecovery::Counts recoveryCounts =
    recovery.Execute(host, stages.Features, patches, triangles, points);
  timer->StopTimer();
  const double recoverySeconds = timer->GetElapsedTime();
  if (this->ReportProgress(0.94))
  {
    return 1;
  }
  timer->StartTimer();
  vtkRemeshFidelity::Distances distances;
  if (this->MeasureFidelity)
  {
    distances = vtkRemeshFidelity().Execute(host, points, triangles, h);
  }
  timer->StopTimer();
  const double fidelitySeconds = timer->GetElapsedTime();

  // 6. Assembly: points, triangles, data interpolated from the host.
  timer->StartTimer();
  vtkRemeshAssembly::DropUnusedPoints(points, triangles);
  // Every patch kept its own topology; the whole can still differ where
  // patches touch at a point only (a pinch, a non-manifold vertex on no line).
  const long hostEuler = EulerCharacteristic(host.Triangles);
  const long meshEuler = EulerCharacteristic(triangles);
  if (hostEuler != meshEuler)
  {
    vtkWarningMacro(
      "The remeshed surface has Euler characteristic "
      << meshEuler << " where the input has " << hostEuler
      << ": parts of the input that touch at a single point (a pinch or a non-manifold vertex on "
         "no feature line) come apart.");
  }
  vtkRemeshAssembly assembly;
  assembly.PointsDouble = this->OutputPointsPrecision == vtkAlgorithm::DOUBLE_PRECISION ||
                          (this->OutputPointsPrecision == vtkAlgorithm::DEFAULT_PRECISION &&
                            input->GetPoints()->GetDataType() == VTK_DOUBLE);
  assembly.GeneratePatchIds = this->GeneratePatchIds;
  assembly.GenerateHostFaceIds = this->GenerateHostFaceIds;
  assembly.Execute(
    input, stages.Prepared, host, points, triangles, trianglePatch, triangleHost, output);
  const vtkRemeshAssembly::Quality quality = vtkRemeshAssembly::Measure(points, triangles, h);
  const double localBand = EdgesInLocalBand(points, triangles, size);
  timer->StopTimer();

  vtkFieldData* fieldData = output->GetFieldData();
  vtkRemeshSurfaceOutput::WriteCounts(stages.Prepared, host, stages.Features, patches, fieldData);
  vtkRemeshSurfaceOutput::WriteTimes(stages.Times, fieldData);
  const std::pair<const char*, double> values[] = {
    { "TargetEdgeLength", h },
    { "MeanQuality", quality.MeanQuality },
    { "MinimumQuality", quality.MinimumQuality },
    { "LowQualityFraction", quality.LowQualityFraction },
    { "MinimumAngle", quality.MinimumAngle },
    { "MaximumAngle", quality.MaximumAngle },
    { "EdgesInBand", quality.EdgesInBand },
    { "EdgesInLocalBand", localBand },
    { "SizeAdaptive", this->AdaptiveSize ? 1.0 : 0.0 },
    { "SizeCurvatureSources", static_cast<double>(sizeCounts.CurvatureSources) },
    { "SizeLineSources", static_cast<double>(sizeCounts.LineSources) },
    { "SizeGridNodes", static_cast<double>(sizeCounts.Nodes) },
    { "SizeSmallestRatio", sizeCounts.SmallestRatio },
    { "MinimumAngleAwayFromCorners", quality.MinimumAngleAwayFromCorners },
    { "MaximumAngleAwayFromCorners", quality.MaximumAngleAwayFromCorners },
    { "SmallAngleTriangles", static_cast<double>(quality.SmallAngleTriangles) },
    { "SmallAngleTrianglesAtCorners", static_cast<double>(quality.SmallAngleTrianglesAtCorners) },
    { "FrontNewPoints", static_cast<double>(frontCounts.NewPoints) },
    { "FrontExistingPoints", static_cast<double>(frontCounts.ExistingPoints) },
    { "FrontRetries", static_cast<double>(frontCounts.Retries) },
    { "FrontEarClipped", static_cast<double>(frontCounts.EarClipped) },
    { "FrontReopened", static_cast<double>(frontCounts.Reopened) },
    { "FrontPatchRetries", static_cast<double>(patchRetries) },
    { "LocalRemeshedPatches", static_cast<double>(localCounts.Patches) },
    { "PrunedDanglingLines", static_cast<double>(pruned) },
    { "DroppedDanglingLines", static_cast<double>(frontCounts.DroppedDanglingLines) },
    { "DroppedInnerLines", static_cast<double>(frontCounts.DroppedInnerLines) },
    { "SuppressedRidgeEdges", static_cast<double>(suppressedRidges) },
    { "ImprovementSwaps", static_cast<double>(improved.Swaps) },
    { "ImprovementMoves", static_cast<double>(improved.Moves) },
    { "ImprovementCollapses", static_cast<double>(improved.Collapses) },
    { "ImprovementLineMoves", static_cast<double>(lineMoves) },
    { "LocatorWalks", static_cast<double>(locatorCounts.Walks) },
    { "LocatorOctree", static_cast<double>(locatorCounts.Octree) },
    { "LocatorBruteForce", static_cast<double>(locatorCounts.BruteForce) },
    { "TimeSize", sizeSeconds },
    { "TimeLines", lineSeconds },
    { "TimeFront", frontSeconds },
    { "TimeImprovement", improvementSeconds },
    { "TimeAssembly", timer->GetElapsedTime() },
  };
  for (const auto& value : values)
  {
    AddValue(fieldData, value.first, value.second);
  }
  AddRecoveryValues(fieldData,
    recoveryCounts,
    this->MeasureFidelity ? &distances : nullptr,
    recoverySeconds,
    fidelitySeconds);
  this->ReportProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::SetRecoveryMode(int mode)
{
  if (mode < RECOVERY_NONE || mode > RECOVERY_CUBIC)
  {
    vtkErrorMacro("SetRecoveryMode: " << mode << " is not a recovery mode (0 none, 1 closest "
                                      << "point, 2 quadratic, 3 cubic); kept " << this->RecoveryMode
                                      << ".");
    return;
  }
  if (this->RecoveryMode != mode)
  {
    this->RecoveryMode = mode;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "RelativeEdgeLength: " << this->RelativeEdgeLength << "\n";
  os << indent << "MinimumEdgeLength: " << this->MinimumEdgeLength << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
  os << indent << "RegionArrayName: " << (this->RegionArrayName ? this->RegionArrayName : "(none)")
     << "\n";
  static const char* const recoveryNames[] = { "None", "ClosestPoint", "Quadratic", "Cubic" };
  os << indent << "RecoveryMode: " << recoveryNames[this->RecoveryMode] << "\n";
  os << indent << "MeasureFidelity: " << (this->MeasureFidelity ? "On" : "Off") << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "DanglingLineLength: " << this->DanglingLineLength << "\n";
  os << indent << "SmallPatchArea: " << this->SmallPatchArea << "\n";
  os << indent << "AdaptiveSize: " << (this->AdaptiveSize ? "On" : "Off") << "\n";
  os << indent << "CurvatureAngle: " << this->CurvatureAngle << "\n";
  os << indent << "SizeGradation: " << this->SizeGradation << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "GeneratePatchIds: " << (this->GeneratePatchIds ? "On" : "Off") << "\n";
  os << indent << "GenerateHostFaceIds: " << (this->GenerateHostFaceIds ? "On" : "Off") << "\n";
}
