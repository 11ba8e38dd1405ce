// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestChecks.h"
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"
#include "vtkDiscreteSurfaceRemesher.h"
#include "vtkRemeshFidelity.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshSurfaceRecovery.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTriangle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <vector>

namespace
{
const int Modes[] = { vtkDiscreteSurfaceRemesher::RECOVERY_NONE,
  vtkDiscreteSurfaceRemesher::RECOVERY_CLOSEST_POINT,
  vtkDiscreteSurfaceRemesher::RECOVERY_QUADRATIC,
  vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC };

using Remeshed = RemeshTestChecks::Run;

Remeshed Remesh(vtkPolyData* input, double h, int mode, double featureAngle = 30.0)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(input);
  remesher->SetTargetEdgeLength(h);
  remesher->SetFeatureAngle(featureAngle);
  remesher->SetRecoveryMode(mode);
  remesher->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  return RemeshTestChecks::Update(remesher);
}

// Largest | |x| - radius | over the points (a sphere about the origin).
double MaxSphereDistance(vtkPolyData* mesh, double radius)
{
  double largest = 0.0;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = mesh->GetPoint(p);
    largest =
      std::max(largest, std::abs(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) - radius));
  }
  return largest;
}

// Triangles of `moved` whose normal points against that of the same triangle
// of `reference` (same connectivity: recovery moves points only).
vtkIdType CountFlips(vtkPolyData* reference, vtkPolyData* moved)
{
  vtkIdType flips = 0;
  for (vtkIdType c = 0; c < moved->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    moved->GetCellPoints(c, n, ids);
    double normals[2][3];
    vtkPolyData* meshes[2] = { reference, moved };
    for (int m = 0; m < 2; ++m)
    {
      double a[3], b[3], x[3];
      meshes[m]->GetPoint(ids[0], x);
      meshes[m]->GetPoint(ids[1], a);
      meshes[m]->GetPoint(ids[2], b);
      const double u[3] = { a[0] - x[0], a[1] - x[1], a[2] - x[2] };
      const double v[3] = { b[0] - x[0], b[1] - x[1], b[2] - x[2] };
      normals[m][0] = u[1] * v[2] - u[2] * v[1];
      normals[m][1] = u[2] * v[0] - u[0] * v[2];
      normals[m][2] = u[0] * v[1] - u[1] * v[0];
    }
    flips += normals[0][0] * normals[1][0] + normals[0][1] * normals[1][1] +
                   normals[0][2] * normals[1][2] <=
                 0.0
               ? 1
               : 0;
  }
  return flips;
}

// A new point placed on the host at x (its host face found by projection).
vtkIdType AddInterior(vtkRemeshMeshPoints& points,
  vtkRemeshHostLocator& locator,
  double x,
  double y,
  double z)
{
  const double query[3] = { x, y, z };
  const vtkRemeshHostPoint on = locator.Project(query, -1);
  return points.Add(on.X, on.Face, on.Bary, vtkRemeshPointKind::Interior, locator.GetPatch());
}

// The largest move, from `none` to `moved` (same points), of the points of
// the rounded slab's cap outlines on its straight sides (y = +-1, |x| < 4,
// z = 0 or 1), and how many there are.
double StraightSideMove(vtkPolyData* none, vtkPolyData* moved, vtkIdType& count)
{
  double largest = 0.0;
  count = 0;
  for (vtkIdType p = 0; p < moved->GetNumberOfPoints(); ++p)
  {
    const double* y = none->GetPoint(p);
    const double* x = moved->GetPoint(p);
    const bool rim = std::abs(y[2]) < 1e-9 || std::abs(y[2] - 1.0) < 1e-9;
    if (rim && std::abs(y[0]) < 4.0 && std::abs(std::abs(y[1]) - 1.0) < 1e-9)
    {
      ++count;
      largest = std::max(largest, std::abs(x[1] - y[1]) + std::abs(x[2] - y[2]));
    }
  }
  return largest;
}
}

TEST(RemeshSurfaceRecovery, CoarseSphereComesCloserToTheTrueSphere)
{
  // 16 segments around (edge ~0.2 on radius 0.5), new edges 4x shorter.
  auto sphere = RemeshTestShapes::Sphere(16, 9);
  const double h = 2.0 * 3.14159265358979 * 0.5 / 16.0 / 4.0;
  double distance[4];
  Remeshed results[4];
  for (int mode : Modes)
  {
    results[mode] = Remesh(sphere, h, mode, 60.0);
    ASSERT_EQ(results[mode].Errors, 0) << results[mode].Message;
    ASSERT_GT(results[mode].Mesh->GetNumberOfCells(), 500);
    distance[mode] = MaxSphereDistance(results[mode].Mesh, 0.5);
    EXPECT_EQ(CountFlips(results[0].Mesh, results[mode].Mesh), 0) << "mode " << mode;
    EXPECT_EQ(results[mode].Count("RecoveryUndonePoints"), 0) << "mode " << mode;
  }
  // Without recovery the points keep the facets' error (~ e^2 / 8R).
  EXPECT_GT(distance[0], 0.005);
  EXPECT_GE(distance[0] / distance[2], 4.0) << distance[0] << " / " << distance[2];
  EXPECT_GE(distance[0] / distance[3], 8.0) << distance[0] << " / " << distance[3];
  // Measured ~100 at this resolution; a drop below 30 is a regression.
  EXPECT_GE(distance[0] / distance[3], 30.0);
  EXPECT_GT(results[3].Count("RecoveryMovedPoints"), 0.5 * results[3].Mesh->GetNumberOfPoints());
  // The output left the host's facets by about the facets' error.
  EXPECT_GT(results[3].Count("DistanceMaxOutToIn"), 0.5 * distance[0]);
  // (Without recovery the new triangles cut across the host's creases, by
  // less than the points of the recovered mesh stand off the facets.)
  EXPECT_LT(results[0].Count("DistanceMaxOutToIn"), results[3].Count("DistanceMaxOutToIn"));
}

TEST(RemeshSurfaceRecovery, ConvergesFasterThanTheFacetsUnderRefinement)
{
  // dmax(none) ~ e^2, dmax(cubic) ~ e^4 measured: doubling the resolution
  // divides the cubic error by well over 4 (order > 2).
  double none[2], cubic[2];
  const int resolutions[2] = { 16, 32 };
  for (int i = 0; i < 2; ++i)
  {
    auto sphere = RemeshTestShapes::Sphere(resolutions[i], resolutions[i] / 2 + 1);
    const double h = 2.0 * 3.14159265358979 * 0.5 / resolutions[i] / 4.0;
    none[i] = MaxSphereDistance(Remesh(sphere, h, 0, 60.0).Mesh, 0.5);
    cubic[i] = MaxSphereDistance(Remesh(sphere, h, 3, 60.0).Mesh, 0.5);
  }
  const double orderNone = std::log2(none[0] / none[1]);
  const double orderCubic = std::log2(cubic[0] / cubic[1]);
  EXPECT_GT(orderNone, 1.5);
  EXPECT_LT(orderNone, 2.5);
  EXPECT_GT(orderCubic, 3.0) << cubic[0] << " -> " << cubic[1];
}

TEST(RemeshSurfaceRecovery, FlatPatchStaysExactlyFlatInEveryMode)
{
  auto square = RemeshTestShapes::OpenSquare(4);
  for (int mode : Modes)
  {
    const auto result = Remesh(square, 0.08, mode);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    ASSERT_GT(result.Mesh->GetNumberOfPoints(), 50);
    for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
    {
      ASSERT_EQ(result.Mesh->GetPoint(p)[2], 0.0) << "mode " << mode << " point " << p;
    }
    EXPECT_EQ(result.Count("RecoveryUndonePoints"), 0);
  }
}

TEST(RemeshSurfaceRecovery, CubeCornersAndFacesDoNotMove)
{
  auto cube = RemeshTestShapes::TriangulatedCube();
  const Remeshed reference = Remesh(cube, 0.1, 0);
  for (int mode : Modes)
  {
    const auto result = Remesh(cube, 0.1, mode);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    int corners = 0;
    ASSERT_EQ(result.Mesh->GetNumberOfPoints(), reference.Mesh->GetNumberOfPoints());
    for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
    {
      const double* x = result.Mesh->GetPoint(p);
      const double* y = reference.Mesh->GetPoint(p);
      ASSERT_TRUE(x[0] == y[0] && x[1] == y[1] && x[2] == y[2])
        << "mode " << mode << " point " << p;
      // At a corner of the unit cube exactly when on three face planes.
      int planes = 0;
      for (int c = 0; c < 3; ++c)
      {
        planes += (x[c] == 0.0 || x[c] == 1.0) ? 1 : 0;
      }
      corners += planes == 3 ? 1 : 0;
    }
    EXPECT_EQ(corners, 8) << "mode " << mode;
    EXPECT_EQ(result.Count("RecoveryMovedPoints"), 0) << "mode " << mode;
    EXPECT_EQ(CountFlips(reference.Mesh, result.Mesh), 0);
    EXPECT_LT(result.Count("DistanceMaxOutToIn"), 1e-12);
    EXPECT_LT(result.Count("DistanceMaxInToOut"), 1e-12);
  }
}

TEST(RemeshSurfaceRecovery, CylinderRimsStayInTheirPlanesAndNearTheCircle)
{
  // vtkCylinderSource: axis y, rims at y = +-0.5, radius 0.5; 12 segments
  // (feature angle 60: the side is one patch, the rims are its only lines).
  auto cylinder = RemeshTestShapes::CappedCylinder(12);
  const double h = 2.0 * 3.14159265358979 * 0.5 / 12.0 / 4.0;
  double rim[4] = { 0, 0, 0, 0 };
  int counted[4] = { 0, 0, 0, 0 };
  const Remeshed reference = Remesh(cylinder, h, 0, 60.0);
  for (int mode : Modes)
  {
    const auto result = Remesh(cylinder, h, mode, 60.0);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_EQ(CountFlips(reference.Mesh, result.Mesh), 0) << "mode " << mode;
    // Rim points: used by the triangles of two patches (side and cap).
    vtkDataArray* patches = result.Mesh->GetCellData()->GetArray("PatchId");
    ASSERT_NE(patches, nullptr);
    std::vector<double> low(result.Mesh->GetNumberOfPoints(), VTK_DOUBLE_MAX);
    std::vector<double> high(result.Mesh->GetNumberOfPoints(), -1.0);
    for (vtkIdType c = 0; c < result.Mesh->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      result.Mesh->GetCellPoints(c, n, ids);
      for (vtkIdType k = 0; k < n; ++k)
      {
        low[ids[k]] = std::min(low[ids[k]], patches->GetTuple1(c));
        high[ids[k]] = std::max(high[ids[k]], patches->GetTuple1(c));
      }
    }
    for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
    {
      if (high[p] <= low[p])
      {
        continue;
      }
      const double* x = result.Mesh->GetPoint(p);
      // A rim point stays exactly in its cap's plane (the float input's rim
      // plane, which is exactly +-0.5).
      EXPECT_EQ(std::abs(x[1]), 0.5) << "mode " << mode << " point " << p;
      rim[mode] = std::max(rim[mode], std::abs(std::sqrt(x[0] * x[0] + x[2] * x[2]) - 0.5));
      ++counted[mode];
    }
  }
  EXPECT_GE(counted[0], 24);
  EXPECT_EQ(counted[3], counted[0]);
  EXPECT_GT(rim[0], 0.005);
  EXPECT_GE(rim[0] / rim[2], 8.0) << rim[0] << " / " << rim[2];
  EXPECT_GE(rim[0] / rim[3], 8.0) << rim[0] << " / " << rim[3];
}

TEST(RemeshSurfaceRecovery, RecoveredSurfaceIsWatertightAndInterpolatesTheHost)
{
  auto sphere = RemeshTestShapes::Sphere(12, 7);
  vtkRemeshFeatureDetection detection;
  detection.FeatureAngle = 60.0;
  const auto stages = RemeshTestStages::Run(sphere, detection);
  const vtkRemeshSurfaceRecovery::Surface surface(stages.Host, stages.Features);
  const auto& host = stages.Host;
  double largestGap = 0.0, largestCornerError = 0.0;
  for (vtkIdType f = 0; f < host.GetNumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      double bary[3] = { 0, 0, 0 }, x[3];
      bary[k] = 1.0;
      surface.EvaluateCubic(f, bary, x);
      const double* corner = host.GetPoint(host.Triangles[3 * f + k]);
      for (int c = 0; c < 3; ++c)
      {
        largestCornerError = std::max(largestCornerError, std::abs(x[c] - corner[c]));
      }
      // The point at 30% along edge k, seen from both of its faces.
      const vtkIdType twin = host.Twins[3 * f + k];
      if (twin < 0)
      {
        continue;
      }
      const vtkIdType g = twin / 3;
      const int j = static_cast<int>(twin % 3); // g runs from its corner j+1 to j
      double mine[3] = { 0, 0, 0 }, theirs[3] = { 0, 0, 0 };
      mine[k] = 0.7;
      mine[(k + 1) % 3] = 0.3;
      theirs[(j + 1) % 3] = 0.7;
      theirs[j] = 0.3;
      for (int quadratic = 0; quadratic < 2; ++quadratic)
      {
        double a[3], b[3];
        if (quadratic)
        {
          surface.EvaluateQuadratic(f, mine, a);
          surface.EvaluateQuadratic(g, theirs, b);
        }
        else
        {
          surface.EvaluateCubic(f, mine, a);
          surface.EvaluateCubic(g, theirs, b);
        }
        largestGap = std::max(largestGap,
          std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                    (a[2] - b[2]) * (a[2] - b[2])));
      }
    }
  }
  EXPECT_LT(largestCornerError, 1e-12);
  EXPECT_LT(largestGap, 1e-12);
}

TEST(RemeshSurfaceRecovery, MoveThatWouldFlipATriangleIsUndone)
{
  // Host: the plane z = 0 with a vertex at the origin (grid step 0.25).
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::OpenSquare(4));
  for (int flipping = 0; flipping < 2; ++flipping)
  {
    vtkRemeshHostLocator locator(stages.Host, stages.Patches, 0);
    vtkRemeshMeshPoints points;
    // S lies 0.025 above the host vertex (0, 0); the edge PQ runs at y = 0.02
    // (snapping S onto the vertex puts it below PQ: a flip) or y = -0.05.
    const double y = flipping ? 0.02 : -0.05;
    const vtkIdType p = AddInterior(points, locator, -0.1, y, 0.0);
    const vtkIdType q = AddInterior(points, locator, 0.1, y, 0.0);
    const vtkIdType s = AddInterior(points, locator, 0.0, 0.025, 0.0);
    const std::vector<vtkIdType> triangles = { p, q, s };
    vtkRemeshSurfaceRecovery recovery;
    recovery.RecoveryMode = vtkRemeshSurfaceRecovery::Mode::ClosestPoint;
    recovery.ClosestPointFraction = 1.0;
    const std::vector<double> bary = points.Bary;
    const auto counts =
      recovery.Execute(stages.Host, stages.Features, stages.Patches, triangles, points);
    EXPECT_EQ(points.Bary, bary); // host face and barycentrics stay as they were
    if (flipping)
    {
      EXPECT_EQ(counts.Moved, 0);
      EXPECT_EQ(counts.Undone, 1);
      EXPECT_EQ(counts.BadTriangles, 1);
      EXPECT_EQ(points.GetPoint(s)[1], 0.025);
    }
    else
    {
      EXPECT_EQ(counts.Moved, 1);
      EXPECT_EQ(counts.Undone, 0);
      EXPECT_EQ(points.GetPoint(s)[0], 0.0);
      EXPECT_EQ(points.GetPoint(s)[1], 0.0);
    }
  }
}

TEST(RemeshSurfaceRecovery, ClosestPointSnapsToAFineInput)
{
  // A fine sphere (edge ~0.05 on radius 0.5) remeshed at h ~ 0.2: points move
  // onto host vertices, which lie on the true sphere.
  auto sphere = RemeshTestShapes::Sphere(64, 32);
  const auto none = Remesh(sphere, 0.2, 0);
  const auto snapped = Remesh(sphere, 0.2, vtkDiscreteSurfaceRemesher::RECOVERY_CLOSEST_POINT);
  ASSERT_EQ(snapped.Errors, 0) << snapped.Message;
  EXPECT_GT(snapped.Count("RecoveryMovedPoints"), 0.3 * snapped.Mesh->GetNumberOfPoints());
  EXPECT_EQ(CountFlips(none.Mesh, snapped.Mesh), 0);
  // Moved points sit on host vertices: their distance to the host is ~0,
  // and the mean distance to the true sphere drops.
  double meanNone = 0.0, meanSnapped = 0.0;
  for (vtkIdType p = 0; p < none.Mesh->GetNumberOfPoints(); ++p)
  {
    const double* a = none.Mesh->GetPoint(p);
    const double* b = snapped.Mesh->GetPoint(p);
    meanNone += std::abs(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) - 0.5);
    meanSnapped += std::abs(std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]) - 0.5);
  }
  EXPECT_LT(meanSnapped, 0.8 * meanNone);
  // Every point that moved now sits on an input vertex (float input).
  vtkIdType moved = 0;
  for (vtkIdType p = 0; p < none.Mesh->GetNumberOfPoints(); ++p)
  {
    const double* a = none.Mesh->GetPoint(p);
    const double* b = snapped.Mesh->GetPoint(p);
    if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2])
    {
      continue;
    }
    ++moved;
    double nearest = VTK_DOUBLE_MAX;
    for (vtkIdType v = 0; v < sphere->GetNumberOfPoints(); ++v)
    {
      const double* x = sphere->GetPoint(v);
      nearest = std::min(nearest,
        (x[0] - b[0]) * (x[0] - b[0]) + (x[1] - b[1]) * (x[1] - b[1]) +
          (x[2] - b[2]) * (x[2] - b[2]));
    }
    EXPECT_LT(std::sqrt(nearest), 1e-6) << "point " << p;
  }
  EXPECT_EQ(moved, snapped.Count("RecoveryMovedPoints"));
}

TEST(RemeshSurfaceRecovery, InvalidModeIsAnErrorAndKeepsTheMode)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  vtkNew<RemeshTestChecks::MessageCounter> messages;
  messages->Watch(remesher);
  remesher->SetRecoveryModeToCubic();
  EXPECT_EQ(remesher->GetRecoveryMode(), vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC);
  remesher->SetRecoveryMode(7);
  remesher->SetRecoveryMode(-1);
  EXPECT_EQ(messages->Errors, 2);
  EXPECT_EQ(remesher->GetRecoveryMode(), vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC);
  remesher->SetRecoveryModeToQuadratic();
  EXPECT_EQ(remesher->GetRecoveryMode(), vtkDiscreteSurfaceRemesher::RECOVERY_QUADRATIC);
  remesher->SetRecoveryModeToClosestPoint();
  EXPECT_EQ(remesher->GetRecoveryMode(), vtkDiscreteSurfaceRemesher::RECOVERY_CLOSEST_POINT);
  remesher->SetRecoveryModeToNone();
  EXPECT_EQ(remesher->GetRecoveryMode(), vtkDiscreteSurfaceRemesher::RECOVERY_NONE);
  remesher->MeasureFidelityOff();
  std::ostringstream printed;
  remesher->Print(printed);
  EXPECT_NE(printed.str().find("RecoveryMode: None"), std::string::npos);
  EXPECT_NE(printed.str().find("MeasureFidelity: Off"), std::string::npos);
}

TEST(RemeshSurfaceRecovery, WithoutFidelityNoDistancesAreWritten)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(RemeshTestShapes::TriangulatedCube());
  remesher->SetRelativeEdgeLength(0.2);
  remesher->MeasureFidelityOff();
  remesher->Update();
  EXPECT_EQ(RemeshTestChecks::Count(remesher->GetOutput(), "DistanceMaxOutToIn"), -1);
  EXPECT_EQ(RemeshTestChecks::Count(remesher->GetOutput(), "RecoveryMovedPoints"), 0);
}

TEST(RemeshFidelity, MeasuresAShiftAndAMissingHalf)
{
  const auto stages = RemeshTestStages::Run(RemeshTestShapes::TriangulatedCube());
  const auto& host = stages.Host;
  vtkRemeshMeshPoints points;
  for (vtkIdType v = 0; v < host.GetNumberOfPoints(); ++v)
  {
    const double bary[3] = { 1, 0, 0 };
    points.Add(host.GetPoint(v), 0, bary, vtkRemeshPointKind::Corner, v);
  }
  const vtkRemeshFidelity fidelity;
  // The host itself: distance 0 both ways.
  auto same = fidelity.Execute(host, points, host.Triangles, 0.1);
  EXPECT_LT(same.MaxOutToIn, 1e-12);
  EXPECT_LT(same.MaxInToOut, 1e-12);
  EXPECT_EQ(same.SamplesOutToIn, 8 + 4 * 12);
  EXPECT_EQ(same.SamplesInToOut, 8 + 4 * 12);
  // Shifted by 0.01 along z: the top face is 0.01 off, both ways.
  vtkRemeshMeshPoints shifted = points;
  for (vtkIdType v = 0; v < shifted.GetNumberOfPoints(); ++v)
  {
    shifted.X[3 * v + 2] += 0.01;
  }
  auto shift = fidelity.Execute(host, shifted, host.Triangles, 0.1);
  EXPECT_NEAR(shift.MaxOutToIn, 0.01, 1e-9);
  EXPECT_NEAR(shift.MaxInToOut, 0.01, 1e-9);
  EXPECT_GT(shift.MeanOutToIn, 0.0);
  EXPECT_NEAR(shift.Relative(shift.MaxOutToIn), 0.1, 1e-8);
  // Half of the faces: close out to in, far in to out.
  const std::vector<vtkIdType> half(host.Triangles.begin(), host.Triangles.begin() + 18);
  auto part = fidelity.Execute(host, points, half, 0.1);
  EXPECT_LT(part.MaxOutToIn, 1e-12);
  EXPECT_GT(part.MaxInToOut, 0.3);
}

TEST(RemeshFidelity, SameFiguresWithOneAndAllThreads)
{
  auto sphere = RemeshTestShapes::Sphere(24, 13);
  const double h = 0.04;
  vtkSMPTools::Initialize(1);
  const auto one = Remesh(sphere, h, vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC, 60.0);
  vtkSMPTools::Initialize(0);
  const auto all = Remesh(sphere, h, vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC, 60.0);
  ASSERT_EQ(one.Errors + all.Errors, 0) << one.Message << all.Message;
  for (const char* name : { "DistanceMaxOutToIn",
         "DistanceMeanOutToIn",
         "DistanceMaxInToOut",
         "DistanceMeanInToOut",
         "DistanceSamples",
         "RecoveryMovedPoints" })
  {
    EXPECT_GE(one.Count(name), 0.0) << name;
    EXPECT_EQ(one.Count(name), all.Count(name)) << name;
  }
  ASSERT_EQ(one.Mesh->GetNumberOfPoints(), all.Mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < one.Mesh->GetNumberOfPoints(); ++p)
  {
    const double* a = one.Mesh->GetPoint(p);
    const double* b = all.Mesh->GetPoint(p);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << p;
  }
}

TEST(RemeshSurfaceRecovery, LongFlatFaceNextToAFineFilletStaysFlat)
{
  // The vertex normals and line tangents where the flat part meets the
  // fillet lean towards the fillet's short facets; the flat part's long
  // edges must not bend into a bump (measured: 0.12 high without the limit
  // on the chord-tangent angles, 0.24 also without the end rule of the
  // boundary lines), while the fillet comes out round.
  auto strip = RemeshTestShapes::StripWithFillet();
  for (int mode : { 2, 3 })
  {
    const auto result = Remesh(strip, 0.25, mode);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    double flat = 0.0, fillet = 0.0, filletNone = 0.0;
    const auto none = Remesh(strip, 0.25, 0);
    ASSERT_EQ(none.Mesh->GetNumberOfPoints(), result.Mesh->GetNumberOfPoints());
    for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
    {
      const double* x = result.Mesh->GetPoint(p);
      const double* y = none.Mesh->GetPoint(p);
      if (x[0] < 9.5)
      {
        flat = std::max(flat, std::abs(x[2]));
      }
      else if (x[0] > 10.2)
      {
        // (The fillet's first facet, next to the flat part, is held straight:
        // the normal at the junction cannot tell a fillet from a bend.)
        // Distance to the fillet's circle about (x, z) = (10, 1).
        fillet = std::max(fillet, std::abs(std::hypot(x[0] - 10.0, x[2] - 1.0) - 1.0));
        filletNone = std::max(filletNone, std::abs(std::hypot(y[0] - 10.0, y[2] - 1.0) - 1.0));
      }
    }
    EXPECT_LT(flat, 1e-6) << "mode " << mode;
    EXPECT_GT(filletNone, 0.002);
    EXPECT_LT(fillet, 0.5 * filletNone) << "mode " << mode;
  }
}

TEST(RemeshSurfaceRecovery, FlatQuadBetweenFilletsStaysFlat)
{
  // All four corners of the flat quad get normals tilted by the fillets
  // (towards -x at one end, +x at the other), so its diagonal would bend up
  // like a low arch (measured: 0.32 high without the chord-error limit,
  // 0.017 with it).
  // The tessellation's own chord error (the fillet facets' sagitta, 0.017)
  // holds it down.
  auto plate = RemeshTestShapes::PlateBetweenFillets();
  for (int mode : { 2, 3 })
  {
    const auto result = Remesh(plate, 0.25, mode);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    double flat = 0.0;
    for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
    {
      const double* x = result.Mesh->GetPoint(p);
      if (std::abs(x[0]) < 4.9)
      {
        flat = std::max(flat, std::abs(x[2]));
      }
    }
    EXPECT_LT(flat, 0.05) << "mode " << mode;
  }
}

TEST(RemeshSurfaceRecovery, InternalRidgeStaysACrease)
{
  // The plate's crease is an internal line of its one patch: each side of
  // it keeps its own normal, so the recovered sides meet at an angle at
  // least the crease's own (62 degrees; the triangles on the crease make
  // more, 69, since each spans a stretch of the curved side). Measured: 48
  // without recovery (on the facets), 47 when both sides of the line shared
  // one normal.
  auto plate = RemeshTestShapes::CreasedPlate();
  // Smallest angle between the normals of the two triangles on an edge of
  // the crease where it is full (x = 0, |y| < 0.4).
  auto crease = [](vtkPolyData* mesh)
  {
    mesh->BuildLinks();
    double smallest = 180.0;
    auto normal = [mesh](vtkIdType cell, double n[3])
    {
      vtkIdType count;
      const vtkIdType* ids;
      mesh->GetCellPoints(cell, count, ids);
      vtkTriangle::ComputeNormal(mesh->GetPoints(), 3, ids, n);
    };
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      vtkIdType count;
      const vtkIdType* ids;
      mesh->GetCellPoints(c, count, ids);
      for (int k = 0; k < 3; ++k)
      {
        double p[3], q[3];
        mesh->GetPoint(ids[k], p);
        mesh->GetPoint(ids[(k + 1) % 3], q);
        if (std::abs(p[0]) > 1e-6 || std::abs(q[0]) > 1e-6 || std::abs(p[1]) > 0.4 ||
            std::abs(q[1]) > 0.4)
        {
          continue;
        }
        vtkNew<vtkIdList> cells;
        mesh->GetCellEdgeNeighbors(c, ids[k], ids[(k + 1) % 3], cells);
        if (cells->GetNumberOfIds() != 1)
        {
          continue;
        }
        double n1[3], n2[3];
        normal(c, n1);
        normal(cells->GetId(0), n2);
        const double cosine = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2];
        smallest =
          std::min(smallest, std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180.0 / M_PI);
      }
    }
    return smallest;
  };
  const auto none = Remesh(plate, 0.1, 0);
  ASSERT_EQ(none.Errors, 0) << none.Message;
  const double facets = crease(none.Mesh);
  EXPECT_GT(facets, 40.0);
  for (int mode : { 2, 3 })
  {
    const auto result = Remesh(plate, 0.1, mode);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    const double kept = crease(result.Mesh);
    EXPECT_GT(kept, 60.0) << "mode " << mode;
    EXPECT_GT(kept, facets) << "mode " << mode;
  }
}

TEST(RemeshSurfaceRecovery, StraightRidgeBetweenArcsStaysStraight)
{
  // The slab's cap outlines are lines: each straight side is one edge 8
  // long between arcs of short edges. At its ends the sides' normals,
  // averaged over the wall's arc facets, lean towards the arcs, and the
  // line's curve bowed out by 0.017 (0.07 h) there; the straight edge is now
  // taken as straight. The arcs still come closer to their circles.
  auto slab = RemeshTestShapes::RoundedSlab();
  const auto none = Remesh(slab, 0.25, vtkDiscreteSurfaceRemesher::RECOVERY_NONE);
  ASSERT_EQ(none.Errors, 0) << none.Message;
  for (int mode :
    { vtkDiscreteSurfaceRemesher::RECOVERY_QUADRATIC, vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC })
  {
    const auto result = Remesh(slab, 0.25, mode);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    ASSERT_EQ(none.Mesh->GetNumberOfPoints(), result.Mesh->GetNumberOfPoints());
    vtkIdType onSides = 0, onArcs = 0;
    const double straight = StraightSideMove(none.Mesh, result.Mesh, onSides);
    double arc = 0.0, arcNone = 0.0;
    for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
    {
      const double* y = none.Mesh->GetPoint(p);
      const double* x = result.Mesh->GetPoint(p);
      const bool rim = std::abs(y[2]) < 1e-9 || std::abs(y[2] - 1.0) < 1e-9;
      if (rim && std::abs(y[0]) > 4.3)
      {
        // On an arc's ridge (on its chords: within their sagitta, 0.0086,
        // of the circle): the distance to its circle, before and after.
        const double centre = y[0] > 0.0 ? 4.0 : -4.0;
        const double before = std::abs(std::hypot(y[0] - centre, y[1]) - 1.0);
        if (before > 1e-6 && before < 0.01)
        {
          ++onArcs;
          arcNone = std::max(arcNone, before);
          arc = std::max(arc, std::abs(std::hypot(x[0] - centre, x[1]) - 1.0));
        }
      }
    }
    EXPECT_GT(onSides, 60) << "mode " << mode;
    EXPECT_LT(straight, 1e-9) << "mode " << mode;
    EXPECT_GT(onArcs, 10) << "mode " << mode;
    EXPECT_LT(arc, 0.5 * arcNone) << "mode " << mode;
  }
}

TEST(RemeshSurfaceRecovery, LineOfOneEdgeBetweenCornersStaysStraight)
{
  // With a corner angle of 5 degrees every vertex of the slab's cap
  // outlines is a corner (its arcs turn by 15 degrees per facet), so each
  // straight side is a line of one edge, 8 long, between two corners. The
  // tangent planes of its two sides meet along a direction that leans
  // towards the arcs at its ends (the wall's normals there average the flat
  // side and the first arc facet): the side bowed out by 0.017 (0.07 h)
  // with either mode (measured without this rule; the thin wings' edges of
  // aero/x43_hypervehicle.stl moved 0.53 h off their chords alike). A line
  // of one edge has no inner vertex to say it curves: it stays its chord.
  auto slab = RemeshTestShapes::RoundedSlab();
  auto remesh = [&](int mode)
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(slab);
    remesher->SetTargetEdgeLength(0.25);
    remesher->SetCornerAngle(5.0);
    remesher->SetRecoveryMode(mode);
    remesher->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    return RemeshTestChecks::Update(remesher);
  };
  const auto none = remesh(vtkDiscreteSurfaceRemesher::RECOVERY_NONE);
  ASSERT_EQ(none.Errors, 0) << none.Message;
  for (int mode :
    { vtkDiscreteSurfaceRemesher::RECOVERY_QUADRATIC, vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC })
  {
    const auto result = remesh(mode);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    ASSERT_EQ(none.Mesh->GetNumberOfPoints(), result.Mesh->GetNumberOfPoints());
    EXPECT_GT(result.Count("RecoveryMovedPoints"), 0.0) << "mode " << mode;
    vtkIdType onSides = 0;
    const double straight = StraightSideMove(none.Mesh, result.Mesh, onSides);
    EXPECT_GT(onSides, 60) << "mode " << mode;
    EXPECT_LT(straight, 1e-9) << "mode " << mode;
  }
}
