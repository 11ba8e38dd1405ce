// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"

#include <gtest/gtest.h>

#include <set>

namespace
{
// Loops must be closed chains: each use ends where the next one starts.
void ExpectClosedLoops(const RemeshTestStages& stages)
{
  for (const auto& patchLoops : stages.Patches.Loops)
  {
    for (const auto& loop : patchLoops)
    {
      ASSERT_FALSE(loop.empty());
      for (std::size_t i = 0; i < loop.size(); ++i)
      {
        const auto& line = stages.Features.Lines[loop[i].Line];
        const auto& next = stages.Features.Lines[loop[(i + 1) % loop.size()].Line];
        const vtkIdType end = loop[i].Reversed ? line.Vertices.front() : line.Vertices.back();
        const vtkIdType start =
          loop[(i + 1) % loop.size()].Reversed ? next.Vertices.back() : next.Vertices.front();
        EXPECT_EQ(end, start);
      }
    }
  }
}
}

TEST(RemeshPatchRecovery, CubeHasSixPatchesEachBoundedByFourLines)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::Cube());
  ASSERT_TRUE(stages.Patches.Status.Ok) << stages.Patches.Status.Message;
  EXPECT_EQ(stages.Patches.NumberOfPatches, 6);
  for (vtkIdType p = 0; p < 6; ++p)
  {
    EXPECT_EQ(stages.Patches.PatchFaces.GetRowSize(p), 2);
    ASSERT_EQ(stages.Patches.Loops[p].size(), 1u);
    EXPECT_EQ(stages.Patches.Loops[p][0].size(), 4u);
  }
  for (const auto& line : stages.Features.Lines)
  {
    EXPECT_EQ(line.Patches.size(), 2u);
    EXPECT_FALSE(line.Internal);
  }
  ExpectClosedLoops(stages);
}

TEST(RemeshPatchRecovery, EveryLineIsUsedOnceFromEachSide)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::Cube());
  std::set<std::pair<vtkIdType, bool>> uses;
  for (const auto& patchLoops : stages.Patches.Loops)
  {
    for (const auto& loop : patchLoops)
    {
      for (const auto& use : loop)
      {
        EXPECT_TRUE(uses.insert({ use.Line, use.Reversed }).second);
      }
    }
  }
  EXPECT_EQ(uses.size(), 24u);
}

TEST(RemeshPatchRecovery, CappedCylinderHasThreePatches)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::CappedCylinder(24));
  EXPECT_EQ(stages.Patches.NumberOfPatches, 3);
  std::multiset<std::size_t> loopCounts;
  for (const auto& loops : stages.Patches.Loops)
  {
    loopCounts.insert(loops.size());
  }
  EXPECT_EQ(loopCounts, (std::multiset<std::size_t>{ 1, 1, 2 }));
  ExpectClosedLoops(stages);
}

TEST(RemeshPatchRecovery, SphereAndTorusAreOnePatchWithoutLoops)
{
  for (auto input : { RemeshTestShapes::Sphere(), RemeshTestShapes::Torus() })
  {
    const auto stages = RemeshTestStages::Run(input);
    EXPECT_EQ(stages.Patches.NumberOfPatches, 1);
    EXPECT_TRUE(stages.Patches.Loops[0].empty());
    EXPECT_EQ(stages.Features.NumberOfFeatureEdges, 0);
  }
}

TEST(RemeshPatchRecovery, OpenSquareHasOneBoundaryLoop)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::OpenSquare(3));
  EXPECT_EQ(stages.Patches.NumberOfPatches, 1);
  ASSERT_EQ(stages.Patches.Loops[0].size(), 1u);
  EXPECT_EQ(stages.Patches.Loops[0][0].size(), 4u);
  ExpectClosedLoops(stages);
}

TEST(RemeshPatchRecovery, ADanglingLineInsideAPatchIsInternal)
{
  auto input = RemeshTestShapes::OpenSquare(4);
  const auto plain = RemeshTestStages::Run(input);
  // A chain of two interior edges through the centre (0, 0) of the square.
  vtkRemeshFeatureDetection detection;
  vtkIdType centre = -1;
  for (vtkIdType v = 0; v < plain.Host.GetNumberOfPoints(); ++v)
  {
    const double* p = plain.Host.GetPoint(v);
    if (std::abs(p[0]) < 1e-9 && std::abs(p[1]) < 1e-9)
    {
      centre = v;
    }
  }
  ASSERT_GE(centre, 0);
  vtkIdType added = 0;
  for (vtkIdType e = 0; e < plain.Host.GetNumberOfEdges() && added < 2; ++e)
  {
    const auto& ends = plain.Host.Edges[e];
    if (ends[0] == centre || ends[1] == centre)
    {
      detection.UserEdges.push_back(ends);
      ++added;
    }
  }
  const auto stages = RemeshTestStages::Run(input, detection);
  EXPECT_EQ(stages.Patches.NumberOfPatches, 1);
  vtkIdType internal = 0;
  for (const auto& line : stages.Features.Lines)
  {
    internal += line.Internal ? 1 : 0;
  }
  EXPECT_GE(internal, 1);
  // One loop for the outer boundary, one around the slit.
  EXPECT_EQ(stages.Patches.Loops[0].size(), 2u);
  ExpectClosedLoops(stages);
}

TEST(RemeshPatchRecovery, NonManifoldEdgeSeparatesThreePatches)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::ThreeFacesOnOneEdge());
  EXPECT_EQ(stages.Patches.NumberOfPatches, 3);
  for (const auto& line : stages.Features.Lines)
  {
    if (line.Kind == vtkRemeshEdgeKind::NonManifold)
    {
      EXPECT_EQ(line.Patches.size(), 3u);
    }
  }
  ExpectClosedLoops(stages);
}

TEST(RemeshPatchRecovery, CountsEdgeConnectedComponents)
{
  // Faces that share only a vertex are not edge-connected.
  EXPECT_EQ(RemeshTestStages::Run(RemeshTestShapes::TetrahedraTouchingAtAVertex())
              .Patches.NumberOfComponents,
    2);
  EXPECT_EQ(RemeshTestStages::Run(RemeshTestShapes::Cube()).Patches.NumberOfComponents, 1);
  EXPECT_EQ(RemeshTestStages::Run(RemeshTestShapes::Sphere()).Patches.NumberOfComponents, 1);
}
