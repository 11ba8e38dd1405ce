// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"
#include "vtkRemeshNarrowStrips.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

namespace
{
// The lines of `stages` that run along x at the chamfer (both ends at
// x = 0 and x = 4, z above 0.5, y above 1.5).
std::vector<std::size_t> ChamferLines(const RemeshTestStages& stages)
{
  std::vector<std::size_t> found;
  for (std::size_t l = 0; l < stages.Features.Lines.size(); ++l)
  {
    const auto& vertices = stages.Features.Lines[l].Vertices;
    const double* a = stages.Host.GetPoint(vertices.front());
    const double* b = stages.Host.GetPoint(vertices.back());
    if (std::abs(std::abs(a[0] - b[0]) - 4.0) < 1e-9 && a[1] > 1.5 && a[2] > 0.5)
    {
      found.push_back(l);
    }
  }
  return found;
}
}

TEST(RemeshNarrowStrips, TheWeakerOfTwoRidgesCloserThanTheWidthGoes)
{
  // A chamfer 0.02 on each side: its two ridges run 0.02 sqrt 2 = 0.028
  // apart, each 4 long, at 45 degrees.
  const RemeshTestStages stages = RemeshTestStages::Run(RemeshTestShapes::ChamferedBlock(0.02));
  ASSERT_EQ(stages.Features.Lines.size(), 15u);
  const std::vector<std::size_t> chamfer = ChamferLines(stages);
  ASSERT_EQ(chamfer.size(), 2u);

  vtkRemeshNarrowStrips strips;
  strips.Width = 0.05;
  std::vector<char> redundant = strips.Execute(stages.Host, stages.Features);
  ASSERT_EQ(redundant.size(), stages.Features.Lines.size());
  EXPECT_EQ(std::accumulate(redundant.begin(), redundant.end(), 0), 1);
  EXPECT_NE(redundant[chamfer[0]], redundant[chamfer[1]]);

  // Wider apart than the width: both stay; no width: nothing goes.
  strips.Width = 0.02;
  redundant = strips.Execute(stages.Host, stages.Features);
  EXPECT_EQ(std::accumulate(redundant.begin(), redundant.end(), 0), 0);
  strips.Width = 0.0;
  redundant = strips.Execute(stages.Host, stages.Features);
  EXPECT_EQ(std::accumulate(redundant.begin(), redundant.end(), 0), 0);
}

TEST(RemeshNarrowStrips, AShortLineBetweenTwoOthersIsNotRedundant)
{
  // The chamfer's end edges (0.028 long, between the two ridges' corners)
  // lie within a width of 0.05 of the ridges along their whole length, but
  // are shorter than twice the width: corners, not strips.
  const RemeshTestStages stages = RemeshTestStages::Run(RemeshTestShapes::ChamferedBlock(0.02));
  vtkRemeshNarrowStrips strips;
  strips.Width = 0.05;
  const std::vector<char> redundant = strips.Execute(stages.Host, stages.Features);
  for (std::size_t l = 0; l < redundant.size(); ++l)
  {
    const auto& vertices = stages.Features.Lines[l].Vertices;
    const double* a = stages.Host.GetPoint(vertices.front());
    const double* b = stages.Host.GetPoint(vertices.back());
    if (std::abs(a[0] - b[0]) < 1e-9)
    {
      EXPECT_EQ(redundant[l], 0) << "line " << l;
    }
  }
}

TEST(RemeshNarrowStrips, OnlyRidgesThatTurnTheSameWayMakeOneEdge)
{
  // Two ridges 0.02 sqrt 2 apart along x, between a flat sheet and a 45
  // degree ramp: up then up again (a chamfer in a concave corner: as one
  // edge it turns by both) is one edge; up then back down (a step: the two
  // turns would cancel, the edge would vanish) keeps both.
  const double c = 0.02;
  vtkRemeshNarrowStrips strips;
  strips.Width = 0.05;
  const RemeshTestStages corner = RemeshTestStages::Run(
    RemeshTestShapes::ExtrudedProfile({ { -1, 0 }, { 0, 0 }, { c, c }, { c, 1 } }));
  std::vector<char> redundant = strips.Execute(corner.Host, corner.Features);
  EXPECT_EQ(std::accumulate(redundant.begin(), redundant.end(), 0), 1);
  const RemeshTestStages step = RemeshTestStages::Run(
    RemeshTestShapes::ExtrudedProfile({ { -1, 0 }, { 0, 0 }, { c, c }, { 1, c } }));
  redundant = strips.Execute(step.Host, step.Features);
  EXPECT_EQ(std::accumulate(redundant.begin(), redundant.end(), 0), 0);
}
