// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"
#include "vtkRemeshStretch.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(RemeshFeatureDetection, CubeHasTwelveRidgesAndEightCorners)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::Cube());
  EXPECT_EQ(stages.Features.NumberOfRidgeEdges, 12);
  EXPECT_EQ(stages.Features.NumberOfCorners, 8);
  EXPECT_EQ(stages.Features.Lines.size(), 12u);
  for (const auto& line : stages.Features.Lines)
  {
    EXPECT_EQ(line.Kind, vtkRemeshEdgeKind::Ridge);
    EXPECT_FALSE(line.Closed);
    EXPECT_TRUE(stages.Features.IsCorner(line.Vertices.front()));
    EXPECT_TRUE(stages.Features.IsCorner(line.Vertices.back()));
  }
}

TEST(RemeshFeatureDetection, SphereHasNoFeature)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::Sphere());
  EXPECT_EQ(stages.Features.NumberOfFeatureEdges, 0);
  EXPECT_EQ(stages.Features.NumberOfCorners, 0);
  EXPECT_TRUE(stages.Features.Lines.empty());
}

TEST(RemeshFeatureDetection, FeatureAngleDecidesARidge)
{
  vtkRemeshFeatureDetection detection;
  detection.FeatureAngle = 30.0;
  EXPECT_EQ(
    RemeshTestStages::Run(RemeshTestShapes::Fold(40.0), detection).Features.NumberOfRidgeEdges, 1);
  EXPECT_EQ(
    RemeshTestStages::Run(RemeshTestShapes::Fold(20.0), detection).Features.NumberOfRidgeEdges, 0);
  detection.FeatureAngle = 50.0;
  EXPECT_EQ(
    RemeshTestStages::Run(RemeshTestShapes::Fold(40.0), detection).Features.NumberOfRidgeEdges, 0);
}

TEST(RemeshFeatureDetection, AFlippedNeighbourDoesNotFakeARidge)
{
  // Without orientation repair a reversed face has a reversed normal; the
  // ridge test must see through it.
  auto input = RemeshTestShapes::WithCellReversed(RemeshTestShapes::Sphere(), 5);
  const auto stages = RemeshTestStages::Run(input, vtkRemeshFeatureDetection(), false);
  EXPECT_EQ(stages.Host.NonOrientableEdges, 3);
  EXPECT_EQ(stages.Features.NumberOfRidgeEdges, 0);
}

TEST(RemeshFeatureDetection, OpenSquareHasOneBoundaryLoopWithFourCorners)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::OpenSquare(4));
  EXPECT_EQ(stages.Features.NumberOfBoundaryEdges, 16);
  EXPECT_EQ(stages.Features.NumberOfRidgeEdges, 0);
  EXPECT_EQ(stages.Features.NumberOfCorners, 4);
  EXPECT_EQ(stages.Features.Lines.size(), 4u);
  for (const auto& line : stages.Features.Lines)
  {
    EXPECT_EQ(line.Kind, vtkRemeshEdgeKind::Boundary);
    EXPECT_EQ(line.Edges.size(), 4u);
  }
}

TEST(RemeshFeatureDetection, ThreeFacesOnOneEdgeMakeANonManifoldLine)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::ThreeFacesOnOneEdge());
  EXPECT_EQ(stages.Features.NumberOfNonManifoldEdges, 1);
  bool found = false;
  for (const auto& line : stages.Features.Lines)
  {
    found = found || line.Kind == vtkRemeshEdgeKind::NonManifold;
  }
  EXPECT_TRUE(found);
}

TEST(RemeshFeatureDetection, RegionLabelsMakeLines)
{
  // A flat square whose two halves carry different labels: the border is a line.
  auto input = RemeshTestShapes::OpenSquare(4);
  vtkRemeshFeatureDetection detection;
  const auto plain = RemeshTestStages::Run(input);
  for (vtkIdType f = 0; f < plain.Host.GetNumberOfFaces(); ++f)
  {
    const vtkIdType* t = plain.Host.Triangles.data() + 3 * f;
    const double x =
      (plain.Host.GetPoint(t[0])[0] + plain.Host.GetPoint(t[1])[0] + plain.Host.GetPoint(t[2])[0]) /
      3.0;
    detection.FaceRegions.push_back(x < 0.0 ? 1 : 2);
  }
  const auto stages = RemeshTestStages::Run(input, detection);
  EXPECT_EQ(stages.Features.NumberOfRegionEdges, 4);
  EXPECT_EQ(stages.Patches.NumberOfPatches, 2);
  EXPECT_EQ(stages.Features.NumberOfCorners, 6); // four square corners + two T-junctions
}

TEST(RemeshFeatureDetection, UserEdgesMakeLines)
{
  auto input = RemeshTestShapes::OpenSquare(4);
  vtkRemeshFeatureDetection detection;
  const auto plain = RemeshTestStages::Run(input);
  // The first interior edge found: an internal line (one patch on both sides).
  for (vtkIdType e = 0; e < plain.Host.GetNumberOfEdges(); ++e)
  {
    if (plain.Host.EdgeFaces.GetRowSize(e) == 2)
    {
      detection.UserEdges.push_back(plain.Host.Edges[e]);
      break;
    }
  }
  detection.UserEdges.push_back({ { 0, 9999 } }); // matches no edge
  const auto stages = RemeshTestStages::Run(input, detection);
  EXPECT_EQ(stages.Features.NumberOfUserEdges, 1);
  EXPECT_EQ(stages.Features.UnmatchedUserSegments, 1);
}

TEST(RemeshFeatureDetection, ClosedRimsWithoutCornersGetOneEach)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::CappedCylinder(32));
  EXPECT_EQ(stages.Features.Lines.size(), 2u);
  EXPECT_EQ(stages.Features.NumberOfCorners, 2);
  for (const auto& line : stages.Features.Lines)
  {
    EXPECT_TRUE(line.Closed);
    EXPECT_EQ(line.Edges.size(), 32u);
    EXPECT_TRUE(stages.Features.CornerReasons[line.Vertices.front()] & vtkRemeshCornerLoopSeed);
  }
}

TEST(RemeshFeatureDetection, SharpTurnOfABoundaryIsACorner)
{
  // L-shaped prism: the 270-degree inner vertical edge is a ridge too, every
  // profile vertex is a corner (three ridges meet), 6 + 6 = 12 corners.
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::LShape());
  EXPECT_EQ(stages.Features.NumberOfCorners, 12);
  EXPECT_EQ(stages.Features.NumberOfRidgeEdges, 18);
  EXPECT_EQ(stages.Features.Lines.size(), 18u);
  EXPECT_EQ(stages.Patches.NumberOfPatches, 8);
}

TEST(RemeshFeatureDetection, TouchingTetrahedraHaveANonManifoldVertex)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::TetrahedraTouchingAtAVertex());
  EXPECT_EQ(stages.Features.NumberOfNonManifoldVertices, 1);
  EXPECT_TRUE(stages.Features.CornerReasons[0] & vtkRemeshCornerNonManifold);
}

TEST(RemeshFeatureDetection, ATurnScaleKeepsTurnsThatLastAndDropsJags)
{
  // A jagged boundary: every point but the square's four corners turns by
  // 77 degrees at the point, and hardly at all over 0.04 each side. What
  // stays: the square's corners, and jag points whose window reaches round
  // one of them (within 0.04: the remesher merges those as short lines).
  const auto square = RemeshTestShapes::SquareWithJaggedBoundary(100, 0.004);
  vtkRemeshFeatureDetection detection;
  EXPECT_GT(RemeshTestStages::Run(square, detection).Features.NumberOfCorners, 350);
  detection.TurnScale = 0.04;
  const auto stages = RemeshTestStages::Run(square, detection);
  EXPECT_LT(stages.Features.NumberOfCorners, 40);
  int squareCorners = 0;
  for (vtkIdType v = 0; v < stages.Host.GetNumberOfPoints(); ++v)
  {
    if (!stages.Features.IsCorner(v))
    {
      continue;
    }
    const double* x = stages.Host.GetPoint(v);
    const double dx = 0.5 - std::abs(x[0]), dy = 0.5 - std::abs(x[1]);
    EXPECT_LT(std::hypot(dx, dy), 0.05) << x[0] << " " << x[1];
    squareCorners += std::hypot(dx, dy) < 1e-9 ? 1 : 0;
  }
  EXPECT_EQ(squareCorners, 4);
}

TEST(RemeshFeatureDetection, AStretchMeasuresAnglesInTheInputsSpace)
{
  // A fold of 35 degrees squeezed 3 times along z turns by 13 degrees
  // only; with the map, its angle is the input's again.
  auto fold = RemeshTestShapes::Fold(35.0);
  const double z[3] = { 0.0, 0.0, 1.0 };
  const vtkRemeshStretch stretch(3.0, z);
  auto squeezed = stretch.Mapped(fold, stretch.Squeeze);
  vtkRemeshFeatureDetection detection;
  EXPECT_EQ(RemeshTestStages::Run(squeezed, detection).Features.NumberOfRidgeEdges, 0);
  detection.Stretch = stretch.Squeeze;
  EXPECT_EQ(RemeshTestStages::Run(squeezed, detection).Features.NumberOfRidgeEdges, 1);
}
