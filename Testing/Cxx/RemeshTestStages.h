// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RemeshTestStages.h
 * @brief runs the internal stages in order on a vtkPolyData, for unit tests;
 * MeshLocally meshes every patch with the local remesher alone.
 */
#ifndef RemeshTestStages_h
#define RemeshTestStages_h

#include "vtkRemeshFeatureDetection.h"
#include "vtkRemeshHostPreparation.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshLineDiscretization.h"
#include "vtkRemeshLocalRemesher.h"
#include "vtkRemeshPatchRecovery.h"
#include "vtkRemeshSizingField.h"

#include <array>
#include <memory>
#include <set>
#include <string>
#include <vector>

struct RemeshTestStages
{
  vtkRemeshPreparedSurface Prepared;
  vtkRemeshHostSurface Host;
  vtkRemeshFeatures Features;
  vtkRemeshPatches Patches;

  static RemeshTestStages Run(vtkPolyData* input,
    const vtkRemeshFeatureDetection& detection = vtkRemeshFeatureDetection(),
    bool repairOrientation = true)
  {
    RemeshTestStages stages;
    stages.Prepared = vtkRemeshHostPreparation().Execute(input);
    vtkRemeshHostSurface::Options options;
    options.RepairOrientation = repairOrientation;
    stages.Host = vtkRemeshHostSurface::Build(stages.Prepared, options);
    stages.Features = detection.Execute(stages.Host);
    stages.Patches = vtkRemeshPatchRecovery().Execute(stages.Host, stages.Features);
    return stages;
  }
};

namespace RemeshTestLocal
{
// Every patch of `input` meshed by the local remesher alone (no front).
struct LocalMesh
{
  RemeshTestStages Stages;
  vtkRemeshMeshPoints Points;
  vtkRemeshLinePoints LinePoints;
  std::vector<vtkIdType> Triangles;
  std::vector<vtkIdType> TrianglePatch;
  std::vector<std::unique_ptr<vtkRemeshHostLocator>> Locators;
  std::string Problem; ///< the first patch that failed, empty if none
};

inline std::unique_ptr<LocalMesh> MeshLocally(vtkPolyData* input, double h)
{
  auto meshed = std::make_unique<LocalMesh>();
  meshed->Stages = RemeshTestStages::Run(input);
  const auto& host = meshed->Stages.Host;
  const auto& patches = meshed->Stages.Patches;
  vtkRemeshSizingField size;
  size.TargetSize = h;
  meshed->LinePoints = vtkRemeshLineDiscretization().Execute(
    host, meshed->Stages.Features, patches, size, meshed->Points);
  const vtkRemeshLinePoints& linePoints = meshed->LinePoints;
  for (vtkIdType patch = 0; patch < patches.NumberOfPatches; ++patch)
  {
    meshed->Locators.emplace_back(new vtkRemeshHostLocator(host, patches, patch));
    vtkRemeshHostLocator& locator = *meshed->Locators.back();
    locator.WalkAcceptance = 0.5 * h;
    locator.EdgeLine = &meshed->Stages.Features.EdgeLine;
    std::vector<std::array<vtkIdType, 2>> front;
    for (const auto& loop : patches.Loops[patch])
    {
      for (const auto& use : loop)
      {
        const auto& ids = linePoints.Points[use.Line];
        for (std::size_t i = 0; i + 1 < ids.size(); ++i)
        {
          front.push_back(use.Reversed
              ? std::array<vtkIdType, 2>{ { ids[ids.size() - 1 - i], ids[ids.size() - 2 - i] } }
              : std::array<vtkIdType, 2>{ { ids[i], ids[i + 1] } });
        }
      }
    }
    // V - E + F of the patch's host faces.
    std::set<vtkIdType> vertices;
    std::set<std::pair<vtkIdType, vtkIdType>> edges;
    const vtkIdType* faces = patches.PatchFaces.GetRow(patch);
    for (vtkIdType i = 0; i < patches.PatchFaces.GetRowSize(patch); ++i)
    {
      const vtkIdType* corners = host.Triangles.data() + 3 * faces[i];
      for (int k = 0; k < 3; ++k)
      {
        vertices.insert(corners[k]);
        edges.insert({ std::min(corners[k], corners[(k + 1) % 3]),
          std::max(corners[k], corners[(k + 1) % 3]) });
      }
    }
    vtkRemeshLocalRemesher remesher;
    remesher.Patch = patch;
    remesher.ExpectedEulerCharacteristic = static_cast<long>(vertices.size()) -
      static_cast<long>(edges.size()) + static_cast<long>(patches.PatchFaces.GetRowSize(patch));
    vtkRemeshLocalRemesher::Counts counts;
    const vtkRemeshStatus status = remesher.Execute(locator, host, meshed->Stages.Features, patches,
      linePoints, size, front, meshed->Points, meshed->Triangles, counts);
    if (!status.Ok && meshed->Problem.empty())
    {
      meshed->Problem = "patch " + std::to_string(patch) + ": " + status.Message;
    }
    meshed->TrianglePatch.resize(meshed->Triangles.size() / 3, patch);
  }
  return meshed;
}

}

#endif
