// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestChecks.h"
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshLineDiscretization.h"
#include "vtkRemeshPatchMeshing.h"
#include "vtkRemeshSizingField.h"
#include "vtkRemeshVisibility.h"

#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

namespace
{
vtkRemeshVisibility Built(const RemeshTestStages& stages, double h)
{
  vtkRemeshVisibility visibility;
  visibility.Build(stages.Host, stages.Features, stages.Patches, std::vector<char>(), h);
  return visibility;
}

double MedianRate(const vtkRemeshVisibility& visibility, vtkIdType faces)
{
  std::vector<double> rates;
  for (vtkIdType f = 0; f < faces; ++f)
  {
    rates.push_back(visibility.TurnRate(f));
  }
  std::nth_element(rates.begin(), rates.begin() + rates.size() / 2, rates.end());
  return rates[rates.size() / 2];
}

// A torus of ring radius 1 and tube radius `tube`, finely tessellated.
vtkSmartPointer<vtkPolyData> Tube(double tube)
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(tube);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(200);
  source->SetVResolution(60);
  source->GenerateTextureCoordinatesOff();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(source->GetOutputPort());
  triangles->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(triangles->GetOutput());
  return result;
}

struct Fronts
{
  double MeanQuality = 0.0;
  vtkIdType Retries = 0;
  bool Ok = false;
};

// Every patch meshed by the fronts alone (no improvement), with or without
// the angle of visibility from the curvature.
Fronts MeshWith(vtkPolyData* input, double h, bool fromCurvature)
{
  const RemeshTestStages stages = RemeshTestStages::Run(input);
  vtkRemeshSizingField size;
  size.TargetSize = h;
  vtkRemeshMeshPoints points;
  const vtkRemeshLinePoints lines = vtkRemeshLineDiscretization().Execute(
    stages.Host, stages.Features, stages.Patches, size, points);
  std::vector<std::unique_ptr<vtkRemeshHostLocator>> owned;
  std::vector<vtkRemeshHostLocator*> locators;
  for (vtkIdType patch = 0; patch < stages.Patches.NumberOfPatches; ++patch)
  {
    owned.emplace_back(new vtkRemeshHostLocator(stages.Host, stages.Patches, patch));
    owned.back()->WalkAcceptance = 0.5 * h;
    owned.back()->EdgeLine = &stages.Features.EdgeLine;
    locators.push_back(owned.back().get());
  }
  const vtkRemeshVisibility visibility = Built(stages, h);
  vtkRemeshPatchMeshing meshing;
  meshing.Visibility = fromCurvature ? &visibility : nullptr;
  std::vector<vtkIdType> triangles, trianglePatch;
  const vtkRemeshPatchMeshing::Result result = meshing.Execute(
    stages.Host,
    stages.Features,
    stages.Patches,
    lines,
    size,
    locators,
    points,
    triangles,
    trianglePatch,
    [](double) { return false; },
    [](vtkIdType, const std::string&, bool) {});
  Fronts fronts;
  fronts.Ok = result.Status.Ok && result.Local.Patches == 0 && !triangles.empty();
  fronts.Retries = result.Front.Retries;
  const std::size_t count = triangles.size() / 3;
  for (std::size_t t = 0; t < count; ++t)
  {
    fronts.MeanQuality += RemeshTestChecks::TriangleQuality(points.GetPoint(triangles[3 * t]),
                            points.GetPoint(triangles[3 * t + 1]),
                            points.GetPoint(triangles[3 * t + 2])) /
                          count;
  }
  return fronts;
}
}

TEST(RemeshVisibility, AFlatSquareHasNoTurnAndTheFixedAngles)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::OpenSquare(8));
  const vtkRemeshVisibility visibility = Built(stages, 0.3);
  for (vtkIdType f = 0; f < stages.Host.GetNumberOfFaces(); ++f)
  {
    EXPECT_EQ(visibility.TurnRate(f), 0.0);
    EXPECT_EQ(visibility.Angle(f, 10.0, false), visibility.Floor);
    EXPECT_EQ(visibility.Angle(f, 10.0, true), visibility.Relaxed);
  }
  EXPECT_EQ(visibility.TurnRate(-1), 0.0);
  EXPECT_EQ(visibility.Angle(-1, 1.0, false), 70.0);
}

TEST(RemeshVisibility, TheTurnRateIsTheCurvature)
{
  // A sphere of radius 0.5 turns by 2 radians per unit length, and a tube
  // of radius 0.1 by 10 round it (the largest turn counts); the estimate,
  // the largest between neighbouring groups, is within a factor of two.
  const auto sphere = RemeshTestStages::Run(RemeshTestShapes::Sphere(96, 48));
  const double onSphere = MedianRate(Built(sphere, 0.1), sphere.Host.GetNumberOfFaces());
  EXPECT_GT(onSphere, 1.5);
  EXPECT_LT(onSphere, 4.0);
  const auto tube = RemeshTestStages::Run(Tube(0.1));
  const vtkRemeshVisibility visibility = Built(tube, 0.05);
  const double onTube = MedianRate(visibility, tube.Host.GetNumberOfFaces());
  EXPECT_GT(onTube, 7.0);
  EXPECT_LT(onTube, 20.0);
  // Margin + the turn over the reach, within the floor and the ceiling.
  const double rate = visibility.TurnRate(0);
  ASSERT_GT(rate, 5.0);
  EXPECT_EQ(visibility.Angle(0, 0.5 / rate, false), visibility.Floor); // 20 + 28.6
  EXPECT_NEAR(visibility.Angle(0, 0.9 / rate, false), 20.0 + 51.5662, 1e-3);
  EXPECT_EQ(visibility.Angle(0, 2.0 / rate, false), visibility.Ceiling); // 20 + 114.6
  EXPECT_EQ(visibility.Angle(0, 2.0 / rate, true), visibility.Relaxed);
}

TEST(RemeshVisibility, FrontsOnATubeNarrowerThanTheSizeMakeBetterTriangles)
{
  // A tube of radius 0.25 meshed at h = 0.4: the normals of neighbours one
  // size apart differ by 90 degrees. With the fixed angle of 70 degrees
  // fewer of the points round the tube are seen on a side's first tries.
  const auto tube = Tube(0.25);
  const Fronts fixed = MeshWith(tube, 0.4, false);
  const Fronts curved = MeshWith(tube, 0.4, true);
  ASSERT_TRUE(fixed.Ok);
  ASSERT_TRUE(curved.Ok);
  std::cout << "fixed: mean q " << fixed.MeanQuality << ", " << fixed.Retries
            << " retries; from the curvature: mean q " << curved.MeanQuality << ", "
            << curved.Retries << " retries\n";
  EXPECT_GT(curved.MeanQuality, fixed.MeanQuality + 0.005); // measured 0.885 -> 0.904
}
