// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"
#include "vtkRemeshSizeFromGeometry.h"
#include "vtkRemeshSizingField.h"

#include "vtkDiskSource.h"
#include "vtkNew.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
std::shared_ptr<const vtkRemeshSizeGrid> SizesOf(
  const RemeshTestStages& stages, double h, vtkRemeshSizeFromGeometry::Counts& counts)
{
  return vtkRemeshSizeFromGeometry().Execute(
    stages.Host, stages.Features, stages.Patches, std::vector<char>(), h, counts);
}

// A flat annulus, inner radius 0.2, outer 1 (boundary circles of 64 segments).
vtkSmartPointer<vtkPolyData> Annulus()
{
  vtkNew<vtkDiskSource> disk;
  disk->SetInnerRadius(0.2);
  disk->SetOuterRadius(1.0);
  disk->SetCircumferentialResolution(64);
  disk->SetRadialResolution(16);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(disk->GetOutputPort());
  triangles->Update();
  vtkSmartPointer<vtkPolyData> result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(triangles->GetOutput());
  return result;
}

double RatioAt(const vtkRemeshSizeGrid& grid, double x, double y, double z)
{
  const double p[3] = { x, y, z };
  return grid.Ratio(p);
}
}

TEST(RemeshSizeFromGeometry, AFlatSquareAsksForTheTargetEverywhere)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::OpenSquare(8));
  vtkRemeshSizeFromGeometry::Counts counts;
  EXPECT_EQ(SizesOf(stages, 0.3, counts), nullptr);
  EXPECT_EQ(counts.CurvatureSources + counts.LineSources, 0);
}

TEST(RemeshSizeFromGeometry, ASphereCoarserThanItsRadiusGetsTheTurnAngle)
{
  // Radius 0.5, h = 0.5: an edge may turn the surface by 20 degrees, so the
  // size is 0.5 * 20 deg in radians = 0.35 h; with h = 0.05 nothing asks
  // for less than h.
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::Sphere(64, 32));
  vtkRemeshSizeFromGeometry::Counts counts;
  const auto grid = SizesOf(stages, 0.5, counts);
  ASSERT_NE(grid, nullptr);
  EXPECT_GT(counts.CurvatureSources, 0);
  double low = 1.0, high = 0.0;
  for (int k = 0; k < 200; ++k)
  {
    const double theta = 0.37 * k, z = -0.45 + 0.9 * k / 199.0;
    const double r = std::sqrt(0.25 - z * z);
    const double ratio = RatioAt(*grid, r * std::cos(theta), r * std::sin(theta), z);
    low = std::min(low, ratio);
    high = std::max(high, ratio);
  }
  EXPECT_GT(low, 0.25);
  EXPECT_LT(high, 0.45);
  EXPECT_EQ(SizesOf(stages, 0.05, counts), nullptr);
}

TEST(RemeshSizeFromGeometry, ABentLineKeepsItsChordsCloseAndTheSizeGrowsBackGraded)
{
  // The inner circle (radius 0.2) with h = 0.4: chords within h/20 of it ask
  // for sqrt(8 * 0.05 * 0.2 / 0.4) = 0.45 h; the outer circle (radius 1)
  // asks for h. Away from the inner circle the size grows by at most 0.3 per
  // h of distance, and is back to h well before the outer one.
  const auto stages = RemeshTestStages::Run(Annulus());
  vtkRemeshSizeFromGeometry::Counts counts;
  const double h = 0.4;
  const auto grid = SizesOf(stages, h, counts);
  ASSERT_NE(grid, nullptr);
  EXPECT_EQ(counts.CurvatureSources, 0); // flat
  EXPECT_GT(counts.LineSources, 0);
  const double inner = RatioAt(*grid, 0.2, 0.0, 0.0);
  EXPECT_GT(inner, 0.35);
  EXPECT_LT(inner, 0.55);
  double previous = inner;
  for (double radius = 0.25; radius < 1.0; radius += 0.05)
  {
    const double ratio = RatioAt(*grid, 0.0, radius, 0.0);
    EXPECT_LE(ratio, inner + 0.3 * (radius - 0.2) / h + 0.05) << "at radius " << radius;
    EXPECT_GE(ratio, previous - 0.05) << "at radius " << radius;
    previous = ratio;
  }
  EXPECT_GT(RatioAt(*grid, -0.98, 0.0, 0.0), 0.97);
}

TEST(RemeshSizeFromGeometry, TheFieldScalesWithTheTargetAndKeepsItsClamps)
{
  const auto stages = RemeshTestStages::Run(Annulus());
  vtkRemeshSizeFromGeometry::Counts counts;
  vtkRemeshSizingField size;
  size.TargetSize = 0.4;
  size.Grid = SizesOf(stages, size.TargetSize, counts);
  ASSERT_NE(size.Grid, nullptr);
  const double at[3] = { 0.2, 0.0, 0.0 };
  const double full = size.Size(at);
  EXPECT_LT(full, 0.25);
  EXPECT_DOUBLE_EQ(size.Size(nullptr), 0.4);
  EXPECT_DOUBLE_EQ(size.LargestSize(), 0.4);
  EXPECT_NEAR(size.SmallestSize(), 0.4 * counts.SmallestRatio, 1e-12);
  vtkRemeshSizingField half = size; // a retry at a smaller target
  half.TargetSize *= 0.5;
  EXPECT_NEAR(half.Size(at), 0.5 * full, 1e-12);
  half.MinimumSize = 0.15;
  EXPECT_DOUBLE_EQ(half.Size(at), 0.15);
}
