// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestChecks.h"
#include "RemeshTestShapes.h"
#include "vtkDiscreteSurfaceRemesher.h"
#include "vtkRemeshSelfIntersection.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellLocator.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFeatureEdges.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkParametricEllipsoid.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace
{
using Remeshed = RemeshTestChecks::Run;

Remeshed Remesh(vtkPolyData* input, double relative, int smoothing = 3)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetSmoothingIterations(smoothing);
  remesher->SetInputData(input);
  remesher->SetRelativeEdgeLength(relative);
  remesher->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  return RemeshTestChecks::Update(remesher);
}

// `input` remeshed at edge length h with its "Region" cell array as lines.
Remeshed RemeshByRegion(vtkPolyData* input, double h)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(input);
  remesher->SetRegionArrayName("Region");
  remesher->SetTargetEdgeLength(h);
  return RemeshTestChecks::Update(remesher);
}

// A remesher of `input` at `relative` with AdaptiveSize on (default
// smoothing), for the caller to set more before Update.
vtkSmartPointer<vtkDiscreteSurfaceRemesher> AdaptiveRemesher(vtkPolyData* input, double relative)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(input);
  remesher->SetRelativeEdgeLength(relative);
  remesher->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  remesher->AdaptiveSizeOn();
  return remesher.Get();
}

// V - E + F of a triangulation.
/// The triangles of a parametric surface at u x v resolution.
vtkSmartPointer<vtkPolyData> Parametric(vtkParametricFunction* function, int u, int v)
{
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(function);
  source->SetUResolution(u);
  source->SetVResolution(v);
  source->GenerateTextureCoordinatesOff();
  source->Update();
  return source->GetOutput();
}

// The distinct values of the cell array "Region" of `mesh` (none without it).
std::set<double> RegionLabels(vtkPolyData* mesh)
{
  std::set<double> labels;
  vtkDataArray* region = mesh->GetCellData()->GetArray("Region");
  for (vtkIdType c = 0; region && c < mesh->GetNumberOfCells(); ++c)
  {
    labels.insert(region->GetTuple1(c));
  }
  return labels;
}

long EulerCharacteristic(vtkPolyData* mesh)
{
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    mesh->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      edges.insert({ std::min(ids[k], ids[(k + 1) % n]), std::max(ids[k], ids[(k + 1) % n]) });
    }
  }
  return static_cast<long>(mesh->GetNumberOfPoints()) - static_cast<long>(edges.size()) +
         static_cast<long>(mesh->GetNumberOfCells());
}

// Mean edge length of the triangles whose centroid satisfies `where`; -1
// where none does.
double MeanEdgeLength(vtkPolyData* mesh, const std::function<bool(const double*)>& where)
{
  double sum = 0.0;
  int count = 0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    double x[3][3], centre[3] = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(ids->GetId(k), x[k]);
      for (int j = 0; j < 3; ++j)
      {
        centre[j] += x[k][j] / 3.0;
      }
    }
    if (!where(centre))
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      sum += std::sqrt(vtkMath::Distance2BetweenPoints(x[k], x[(k + 1) % 3])) / 3.0;
    }
    ++count;
  }
  return count > 0 ? sum / count : -1.0;
}

// The unit square (x in [-0.5, 0.5]) remeshed at 0.15 where the sizes asked
// for run from 0.03 at x = -0.5 to 0.15 at x = 0.5: the mean edge length in
// the left and right fifths.
void ExpectEdgesFollowTheRamp(vtkPolyData* mesh)
{
  const double left = MeanEdgeLength(mesh, [](const double* x) { return x[0] < -0.3; });
  const double right = MeanEdgeLength(mesh, [](const double* x) { return x[0] > 0.3; });
  ASSERT_GT(left, 0.0) << "no triangle in the left fifth";
  ASSERT_GT(right, 0.0) << "no triangle in the right fifth";
  EXPECT_GT(left, 0.025);
  EXPECT_LT(left, 0.06);
  EXPECT_GT(right, 0.1);
  EXPECT_LT(right, 0.16);
}

// Largest distance of the mesh's points to the input surface (the VTK shapes
// have float points: the distance is judged against float precision).
double DistanceToInput(vtkPolyData* mesh, vtkPolyData* input)
{
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(input);
  triangles->Update();
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(triangles->GetOutput());
  locator->BuildLocator();
  double largest = 0.0;
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3], closest[3], d2;
    vtkIdType id;
    int sub;
    mesh->GetPoint(p, x);
    locator->FindClosestPoint(x, closest, cell, id, sub, d2);
    largest = std::max(largest, std::sqrt(d2));
  }
  return largest;
}

void ExpectValidClosedMesh(const Remeshed& result, vtkPolyData* input, long euler)
{
  ASSERT_EQ(result.Errors, 0) << result.Message;
  ASSERT_GT(result.Mesh->GetNumberOfCells(), 0);
  EXPECT_EQ(result.Mesh->GetNumberOfPolys(), result.Mesh->GetNumberOfCells());
  EXPECT_EQ(RemeshTestChecks::CountBoundaryEdges(result.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  EXPECT_EQ(EulerCharacteristic(result.Mesh), euler);
  EXPECT_LT(DistanceToInput(result.Mesh, input), 1e-6);
}
}

TEST(DiscreteSurfaceRemesher, CubeGivesAClosedOrientedMeshOfGoodShape)
{
  auto cube = RemeshTestShapes::Cube();
  const auto result = Remesh(cube, 0.08);
  ExpectValidClosedMesh(result, cube, 2);
  EXPECT_GT(result.Count("MeanQuality"), 0.95);
  EXPECT_GT(result.Count("MinimumAngle"), 15.0);
  EXPECT_GT(result.Count("EdgesInBand"), 0.9);
  EXPECT_EQ(result.Count("NumberOfPatches"), 6);
  // Every triangle lies in one face of the cube (the ridges are kept).
  vtkDataArray* patch = result.Mesh->GetCellData()->GetArray("PatchId");
  ASSERT_NE(patch, nullptr);
  std::set<int> patches;
  for (vtkIdType c = 0; c < patch->GetNumberOfTuples(); ++c)
  {
    patches.insert(static_cast<int>(patch->GetTuple1(c)));
  }
  EXPECT_EQ(patches.size(), 6u);
}

TEST(DiscreteSurfaceRemesher, ATurnedTriangleThatStaysMarksItsSpotAsStuck)
{
  // A noisy sphere at d/50: a front that closes with a triangle turned
  // against the surface, which three repairs round it do not remove, now
  // names that triangle's line points as where it got stuck, so the inner
  // lines there are given up; before, the patch went through every size
  // retry to its host faces (measured: 1 such patch, mean q 0.902, 92.9% of
  // edges in the band; now none, 0.952 and 96.5%, 8 lines given up).
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(RemeshTestShapes::NoisySphere());
  remesher->SetRelativeEdgeLength(0.02);
  remesher->SetMeasureFidelity(false);
  const RemeshTestChecks::Run result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Count("LocalRemeshedPatches"), 0);
  EXPECT_GE(result.Count("DroppedInnerLines"), 1.0);
  EXPECT_GT(result.Count("MeanQuality"), 0.94);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(DiscreteSurfaceRemesher, TheSecondOutputHoldsTheLinesOfTheNewMesh)
{
  // The cube's 12 edges as polylines on the new mesh's points: every
  // segment an edge between two patches of the mesh, ends at the 8
  // corners, and every sharp edge of the mesh on one of them.
  auto cube = RemeshTestShapes::Cube();
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(cube);
  remesher->SetTargetEdgeLength(0.08);
  remesher->Update();
  vtkPolyData* mesh = remesher->GetOutput(0);
  vtkPolyData* lines = remesher->GetOutput(1);
  ASSERT_EQ(lines->GetNumberOfLines(), 12);
  EXPECT_EQ(lines->GetPoints(), mesh->GetPoints());
  EXPECT_EQ(RemeshTestChecks::Count(mesh, "NumberOfMeshLines"), 12.0);
  std::map<std::pair<vtkIdType, vtkIdType>, std::set<int>> edgePatches;
  vtkDataArray* patch = mesh->GetCellData()->GetArray("PatchId");
  ASSERT_NE(patch, nullptr);
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < 3; ++k)
    {
      const vtkIdType a = ids->GetId(k), b = ids->GetId((k + 1) % 3);
      edgePatches[{ std::min(a, b), std::max(a, b) }].insert(static_cast<int>(patch->GetTuple1(c)));
    }
  }
  std::set<std::pair<vtkIdType, vtkIdType>> lineEdges;
  std::set<vtkIdType> ends;
  double length = 0.0;
  vtkDataArray* patchA = lines->GetCellData()->GetArray("PatchA");
  vtkDataArray* patchB = lines->GetCellData()->GetArray("PatchB");
  ASSERT_NE(patchA, nullptr);
  ASSERT_NE(patchB, nullptr);
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    lines->GetCellPoints(c, ids);
    ASSERT_GE(ids->GetNumberOfIds(), 2);
    ends.insert(ids->GetId(0));
    ends.insert(ids->GetId(ids->GetNumberOfIds() - 1));
    const std::set<int> sides{ static_cast<int>(patchA->GetTuple1(c)),
      static_cast<int>(patchB->GetTuple1(c)) };
    for (vtkIdType i = 0; i + 1 < ids->GetNumberOfIds(); ++i)
    {
      const vtkIdType a = ids->GetId(i), b = ids->GetId(i + 1);
      const auto edge = edgePatches.find({ std::min(a, b), std::max(a, b) });
      ASSERT_NE(edge, edgePatches.end()) << "line " << c << " segment " << i << " is no edge";
      EXPECT_EQ(edge->second, sides);
      lineEdges.insert(edge->first);
      double x[3], y[3];
      mesh->GetPoint(a, x);
      mesh->GetPoint(b, y);
      length += std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
    }
  }
  EXPECT_EQ(ends.size(), 8u);
  EXPECT_NEAR(length, 12.0, 1e-9);
  for (const auto& edge : edgePatches)
  {
    if (edge.second.size() == 2)
    {
      EXPECT_EQ(lineEdges.count(edge.first), 1u);
    }
  }
}

TEST(DiscreteSurfaceRemesher, ThePreparationSettingsAndUserLinesReachTheFeatures)
{
  // DetectRidges, MergePoints, RepairOrientation and the feature edges of
  // port 1 were settings of vtkSurfaceFeatureRecovery only: surface-remesh
  // took --no-ridges and --feature-edges and the remesher ignored them.
  auto cube = RemeshTestShapes::Cube();
  auto remesh = [&](const std::function<void(vtkDiscreteSurfaceRemesher*)>& configure)
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(cube);
    remesher->SetRelativeEdgeLength(0.08);
    remesher->SetMeasureFidelity(false);
    configure(remesher);
    return RemeshTestChecks::Update(remesher);
  };
  {
    // No ridges: the closed cube is one patch without lines.
    const auto result = remesh([](vtkDiscreteSurfaceRemesher* r) { r->DetectRidgesOff(); });
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_EQ(result.Count("RidgeEdges"), 0);
    EXPECT_EQ(result.Count("NumberOfLines"), 0);
    EXPECT_EQ(result.Count("NumberOfPatches"), 1);
  }
  {
    // No ridges but a user loop of the four edges of the cube's bottom
    // face: two patches, the bottom and the rest.
    vtkNew<vtkPoints> points;
    for (const auto& p : { std::array<double, 3>{ -0.5, -0.5, -0.5 }, { 0.5, -0.5, -0.5 },
           { 0.5, 0.5, -0.5 }, { -0.5, 0.5, -0.5 } })
    {
      points->InsertNextPoint(p.data());
    }
    vtkNew<vtkCellArray> cells;
    for (vtkIdType i = 0; i < 4; ++i)
    {
      const vtkIdType ids[2] = { i, (i + 1) % 4 };
      cells->InsertNextCell(2, ids);
    }
    vtkNew<vtkPolyData> lines;
    lines->SetPoints(points);
    lines->SetLines(cells);
    const auto result = remesh(
      [&](vtkDiscreteSurfaceRemesher* r)
      {
        r->SetFeatureEdgesData(lines);
        r->DetectRidgesOff();
      });
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_EQ(result.Count("RidgeEdges"), 0);
    EXPECT_EQ(result.Count("UserEdges"), 4);
    EXPECT_EQ(result.Count("NumberOfPatches"), 2);
    EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  }
  {
    // Without merging, the cube's 24 points (4 per face) stay apart: six
    // open faces, each its own component.
    const auto result = remesh([](vtkDiscreteSurfaceRemesher* r) { r->MergePointsOff(); });
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_EQ(result.Count("MergedPoints"), 0);
    EXPECT_EQ(result.Count("Components"), 6);
  }
}

TEST(DiscreteSurfaceRemesher, PatchesMeshedSideBySideGiveTheSameMeshForAnyThreadCount)
{
  // A coarse sphere whose every facet is a patch: more patches than one
  // batch of patches meshed side by side holds, with lines shared by each
  // pair of neighbours.
  auto sphere = RemeshTestShapes::Sphere(12, 8);
  auto remesh = [&]()
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(sphere);
    remesher->SetFeatureAngle(5.0);
    remesher->SetSmallPatchArea(0.0);
    remesher->SetRelativeEdgeLength(0.04);
    remesher->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    return RemeshTestChecks::Update(remesher);
  };
  vtkSMPTools::Initialize(1);
  const auto one = remesh();
  vtkSMPTools::Initialize(0);
  const auto all = remesh();
  ExpectValidClosedMesh(one, sphere, 2);
  EXPECT_GT(one.Count("NumberOfPatches"), 64);
  ASSERT_EQ(one.Mesh->GetNumberOfPoints(), all.Mesh->GetNumberOfPoints());
  ASSERT_EQ(one.Mesh->GetNumberOfCells(), all.Mesh->GetNumberOfCells());
  for (vtkIdType p = 0; p < one.Mesh->GetNumberOfPoints(); ++p)
  {
    double a[3], b[3];
    one.Mesh->GetPoint(p, a);
    all.Mesh->GetPoint(p, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << p;
  }
  for (vtkIdType c = 0; c < one.Mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType na, nb;
    const vtkIdType *ia, *ib;
    one.Mesh->GetCellPoints(c, na, ia);
    all.Mesh->GetCellPoints(c, nb, ib);
    ASSERT_TRUE(na == 3 && nb == 3 && std::equal(ia, ia + 3, ib)) << "cell " << c;
  }
}

TEST(DiscreteSurfaceRemesher, TwoSheetsOnOneRimDoNotTakeTheSameChord)
{
  // A pillow: two sheets over the square [-1, 1]^2, bulging up and down,
  // meeting at a sharp rim. With few points on the rim, both sides of it may
  // take the same chord between two rim points, and four triangles would
  // meet on it. The patches are meshed side by side, so the later one to
  // merge must see the earlier one's chord and mesh again
  // (vtkRemeshAdvancingFront::TakenEdges): at these sizes it does.
  const int n = 6;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> cells;
  auto id = [&](int sheet, int i, int j)
  {
    const bool rim = i == 0 || j == 0 || i == n || j == n;
    return rim ? static_cast<vtkIdType>(j * (n + 1) + i)
               : static_cast<vtkIdType>((n + 1) * (n + 1) * (1 + sheet) + j * (n + 1) + i);
  };
  for (int sheet = -1; sheet <= 1; ++sheet)
  {
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
        points->InsertNextPoint(x, y, 0.3 * (sheet < 0 ? 0.0 : sheet == 0 ? 1.0 : -1.0) *
            (1 - x * x) * (1 - y * y));
      }
    }
  }
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType a = id(sheet, i, j), b = id(sheet, i + 1, j), c = id(sheet, i + 1, j + 1),
                        d = id(sheet, i, j + 1);
        // Diagonals alternate, so that no triangle has its three corners on
        // the rim (the sheets would share it).
        const bool even = (i + j) % 2 == 0;
        const vtkIdType up[2][3] = { { a, b, even ? c : d }, { even ? a : b, c, d } };
        for (const auto& t : up)
        {
          const vtkIdType reversed[3] = { t[0], t[2], t[1] };
          cells->InsertNextCell(3, sheet == 0 ? t : reversed);
        }
      }
    }
  }
  vtkNew<vtkPolyData> pillow;
  pillow->SetPoints(points);
  pillow->SetPolys(cells);
  for (double relative : { 0.35, 0.2, 0.1 })
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(pillow);
    remesher->SetRelativeEdgeLength(relative);
    remesher->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    const auto result = RemeshTestChecks::Update(remesher);
    ExpectValidClosedMesh(result, pillow, 2);
    EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0) << "at " << relative;
    EXPECT_GE(result.Count("NumberOfPatches"), 2);
  }
}

TEST(DiscreteSurfaceRemesher, AbortStopsTheFrontOfOnePatchMidway)
{
  // One patch of about 24 k triangles: progress comes from inside its front
  // (every 1024 triangles), and an abort there stops it.
  auto sphere = RemeshTestShapes::Sphere(48, 24);
  struct Watch
  {
    vtkDiscreteSurfaceRemesher* Filter = nullptr;
    std::vector<double> Seen;
  } watch;
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  watch.Filter = remesher;
  remesher->SetInputData(sphere);
  remesher->SetRelativeEdgeLength(0.01);
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&watch);
  observer->SetCallback(
    [](vtkObject*, unsigned long, void* client, void* data)
    {
      auto* w = static_cast<Watch*>(client);
      const double fraction = *static_cast<double*>(data);
      w->Seen.push_back(fraction);
      if (fraction > 0.2 && fraction < 0.85)
      {
        w->Filter->SetAbortExecute(1);
      }
    });
  remesher->AddObserver(vtkCommand::ProgressEvent, observer);
  remesher->Update();
  EXPECT_EQ(remesher->GetOutput()->GetNumberOfCells(), 0);
  // Reports from inside the front, and none after the abort but the
  // executive's final 1.
  std::size_t inside = 0, after = 0;
  bool stopped = false;
  for (double fraction : watch.Seen)
  {
    inside += fraction > 0.15 && fraction < 0.85 ? 1 : 0;
    after += stopped && fraction < 1.0 ? 1 : 0;
    stopped = stopped || (fraction > 0.2 && fraction < 0.85);
  }
  EXPECT_GE(inside, 1u);
  EXPECT_EQ(after, 0u);
}

TEST(DiscreteSurfaceRemesher, SphereAndTorusKeepTheirGenus)
{
  auto sphere = RemeshTestShapes::Sphere(48, 24);
  ExpectValidClosedMesh(Remesh(sphere, 0.06), sphere, 2);
  auto torus = RemeshTestShapes::Torus();
  ExpectValidClosedMesh(Remesh(torus, 0.04), torus, 0);
}

TEST(DiscreteSurfaceRemesher, ImprovementRaisesShapeAndKeepsPointsOnTheSurface)
{
  // Edge swaps and smoothing on the host: better angles, same topology, every
  // point still on the input, line points untouched (the cube's ridges).
  auto sphere = RemeshTestShapes::Sphere(48, 24);
  const auto raw = Remesh(sphere, 0.05, 0);
  const auto improved = Remesh(sphere, 0.05, 3);
  ExpectValidClosedMesh(raw, sphere, 2);
  ExpectValidClosedMesh(improved, sphere, 2);
  EXPECT_GT(improved.Count("MinimumAngle"), raw.Count("MinimumAngle"));
  EXPECT_GT(improved.Count("MeanQuality"), raw.Count("MeanQuality"));
  EXPECT_GT(improved.Count("MeanQuality"), 0.98);
  EXPECT_GT(improved.Count("MinimumAngle"), 25.0);
  EXPECT_GT(improved.Count("ImprovementSwaps") + improved.Count("ImprovementMoves"), 0.0);
  EXPECT_EQ(raw.Count("ImprovementMoves"), 0.0);

  auto cube = RemeshTestShapes::Cube();
  const auto box = Remesh(cube, 0.08, 5);
  ExpectValidClosedMesh(box, cube, 2);
  EXPECT_GT(box.Count("MinimumAngleAwayFromCorners"), 25.0);
  // The cube's corners are three sectors of 90 degrees: none forces an angle.
  EXPECT_EQ(box.Count("SmallAngleTrianglesForced"), 0.0);
  EXPECT_EQ(box.Count("MinimumAngleUnforced"), box.Count("MinimumAngle"));
  // Every point lies exactly on a face of the cube (moves stay on the host).
  for (vtkIdType p = 0; p < box.Mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    box.Mesh->GetPoint(p, x);
    int onFaces = 0;
    for (int c = 0; c < 3; ++c)
    {
      onFaces += std::fabs(std::fabs(x[c]) - 0.5) < 1e-12 ? 1 : 0;
    }
    EXPECT_GE(onFaces, 1);
  }
}

TEST(DiscreteSurfaceRemesher, FeaturesSmallerThanTheMeshAreNotKept)
{
  // An open square of 40 x 40 quads with one vertex lifted: a spike whose
  // ridges bound an island of a few faces, far below the target size.
  auto square = RemeshTestShapes::OpenSquare(40);
  double x[3];
  const vtkIdType centre = 20 * 41 + 20;
  square->GetPoints()->GetPoint(centre, x);
  x[2] += 0.02;
  square->GetPoints()->SetPoint(centre, x);
  auto run = [&](double area, double dangling)
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(square);
    remesher->SetRelativeEdgeLength(0.08);
    remesher->SetSmallPatchArea(area);
    remesher->SetDanglingLineLength(dangling);
    Remeshed result = RemeshTestChecks::Update(remesher);
    EXPECT_EQ(result.Errors, 0) << result.Message;
    return result;
  };
  const auto kept = run(0.0, 0.0);
  const auto merged = run(0.25, 2.0);
  EXPECT_GT(kept.Count("NumberOfPatches"), 1.0);
  EXPECT_EQ(merged.Count("NumberOfPatches"), 1.0);
  EXPECT_GT(merged.Count("SuppressedRidgeEdges"), 0.0);
  ASSERT_GT(merged.Mesh->GetNumberOfCells(), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(merged.Mesh));
  EXPECT_GT(merged.Count("MeanQuality"), 0.95);
  // The square's own boundary (a boundary line, never suppressed) is kept.
  EXPECT_GT(RemeshTestChecks::CountBoundaryEdges(merged.Mesh), 0);
}

TEST(DiscreteSurfaceRemesher, CappedCylinderKeepsItsRims)
{
  auto cylinder = RemeshTestShapes::CappedCylinder(48);
  const auto result = Remesh(cylinder, 0.06);
  ExpectValidClosedMesh(result, cylinder, 2);
  // Both rim circles (y = +-0.5 for vtkCylinderSource) carry mesh points.
  int top = 0, bottom = 0;
  for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = result.Mesh->GetPoint(p);
    const double r = std::sqrt(x[0] * x[0] + x[2] * x[2]);
    top += (std::abs(x[1] - 0.5) < 1e-9 && std::abs(r - 0.5) < 0.01) ? 1 : 0;
    bottom += (std::abs(x[1] + 0.5) < 1e-9 && std::abs(r - 0.5) < 0.01) ? 1 : 0;
  }
  EXPECT_GE(top, 20);
  EXPECT_GE(bottom, 20);
}

TEST(DiscreteSurfaceRemesher, OpenSquareKeepsItsBoundary)
{
  auto square = RemeshTestShapes::OpenSquare(4);
  const auto result = Remesh(square, 0.08);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  EXPECT_EQ(EulerCharacteristic(result.Mesh), 1);
  EXPECT_GT(RemeshTestChecks::CountBoundaryEdges(result.Mesh), 4);
}

TEST(DiscreteSurfaceRemesher, AOneFaceHoleBetweenTwoCornersStaysOpen)
{
  // The hole's ridge edge and its two-edge path are lines of one segment
  // between the same two corners: the path must keep a point, or the two
  // patches beside it both take the one chord and close the hole.
  auto roof = RemeshTestShapes::RoofWithSliverHole();
  const auto result = Remesh(roof, 1.0 / std::sqrt(36.0));
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_EQ(EulerCharacteristic(result.Mesh), EulerCharacteristic(roof));
  // The hole's three points bound it in the output too.
  std::map<std::pair<vtkIdType, vtkIdType>, int> uses;
  for (vtkIdType c = 0; c < result.Mesh->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    result.Mesh->GetCellPoints(c, n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      ++uses[{ std::min(ids[k], ids[(k + 1) % n]), std::max(ids[k], ids[(k + 1) % n]) }];
    }
  }
  int holeEdges = 0;
  for (const auto& use : uses)
  {
    const double* a = result.Mesh->GetPoint(use.first.first);
    const double* b = result.Mesh->GetPoint(use.first.second);
    const bool nearHole = std::abs(a[1]) < 0.1 && std::abs(b[1]) < 0.1 && a[0] > 0.9 &&
      a[0] < 2.1 && b[0] > 0.9 && b[0] < 2.1;
    holeEdges += (use.second == 1 && nearHole) ? 1 : 0;
  }
  EXPECT_EQ(holeEdges, 3);
}

TEST(DiscreteSurfaceRemesher, AShortLineBetweenTwoCornersGetsItsOwnTriangle)
{
  // The gable's top is a line of 0.05 between two corners of 116.6 degrees;
  // at h = 0.13 to 0.2 its side is the shortest of the front, whose new
  // point then sits 2 L away at an apex of 29 degrees. Level 0's bound of
  // 30 degrees must admit that triangle, or the side takes the next line
  // point at the next level (measured 15.4-21.8 degrees without).
  auto gable = RemeshTestShapes::GableWithShortTop(0.05);
  for (double h : { 0.13, 0.17, 0.2 })
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(gable);
    remesher->SetTargetEdgeLength(h);
    remesher->SetSmoothingIterations(2);
    const auto result = RemeshTestChecks::Update(remesher);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
    EXPECT_EQ(EulerCharacteristic(result.Mesh), 1);
    EXPECT_EQ(result.Count("SmallAngleTrianglesForced"), 0.0) << "h = " << h;
    EXPECT_GT(result.Count("MinimumAngleUnforced"), 25.0) << "h = " << h;
  }
}

TEST(DiscreteSurfaceRemesher, SmoothingAimsAtEquilateralTrianglesInTheirOwnPlanes)
{
  // A thin torus (tube radius 0.25) at h = 0.12 diagonal, about 1.5 tube
  // radii: the triangles round a point tilt far from the host's tangent plane
  // there. The smoothing's ideal apex of each triangle now lies in that
  // triangle's plane; in the tangent plane it made them short across the
  // tube (measured with three rounds of smoothing, before: edges in band
  // 0.812, mean quality 0.918, smallest angle 26.6; after: 0.846, 0.928,
  // 28.7; 156 triangles, so an edge is 0.4% of the band).
  vtkNew<vtkParametricTorus> shape;
  shape->SetRingRadius(1.0);
  shape->SetCrossSectionRadius(0.25);
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(Parametric(shape, 128, 48));
  remesher->SetRelativeEdgeLength(0.12);
  const auto result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(EulerCharacteristic(result.Mesh), 0);
  EXPECT_GT(result.Count("EdgesInBand"), 0.83);
  EXPECT_GT(result.Count("MeanQuality"), 0.922);
  EXPECT_GT(result.Count("MinimumAngle"), 27.5);
}

TEST(DiscreteSurfaceRemesher, SwapsBringTheValencesTowardsSix)
{
  // An ellipsoid (radii 1, 0.5, 0.3) at h = 0.06 diagonal: where fronts
  // meet they leave points of valence 5 and 7 side by side. Swaps that
  // bring the four points of an edge closer to their ideal counts, with the
  // smoothing after them, raise the share of points of valence 6 (measured
  // before: 0.782, mean squared excess 0.218; after: 0.842, 0.158).
  vtkNew<vtkParametricEllipsoid> shape;
  shape->SetXRadius(1.0);
  shape->SetYRadius(0.5);
  shape->SetZRadius(0.3);
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(Parametric(shape, 120, 60));
  remesher->SetRelativeEdgeLength(0.06);
  const auto result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(EulerCharacteristic(result.Mesh), 2);
  std::vector<int> valence(static_cast<std::size_t>(result.Mesh->GetNumberOfPoints()), 0);
  vtkIdType n;
  const vtkIdType* ids;
  auto* polys = result.Mesh->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      ++valence[ids[k]];
    }
  }
  double six = 0.0, excess = 0.0;
  for (int v : valence)
  {
    six += v == 6 ? 1.0 : 0.0;
    excess += (v - 6) * (v - 6);
  }
  six /= static_cast<double>(valence.size());
  excess /= static_cast<double>(valence.size());
  EXPECT_GT(six, 0.82);
  EXPECT_LT(excess, 0.19);
  EXPECT_GT(result.Count("MeanQuality"), 0.98);
}

TEST(DiscreteSurfaceRemesher, LinePointsSlideOutOfAnAcuteSector)
{
  // A region wedge of 10 or 20 degrees at the corner J: the triangle at J
  // keeps the wedge's angle (forced), and the one after it, between the
  // first line points, had an angle not much larger (measured 19.9 at 10
  // degrees and h = 0.25, 24.2 at 20 degrees). Those points slide along
  // their lines now: the angle at J, the same wherever they go, no longer
  // hides what the slide gains for the triangle after it (28.1, 31.4).
  for (const auto& wedge : { std::array<double, 2>{ 10.0, 0.25 },
         std::array<double, 2>{ 20.0, 0.2 },
         std::array<double, 2>{ 20.0, 0.3 } })
  {
    const auto result = RemeshByRegion(RemeshTestShapes::SquareWithWedgeRegion(wedge[0]), wedge[1]);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
    EXPECT_EQ(EulerCharacteristic(result.Mesh), 1);
    EXPECT_EQ(result.Count("SmallAngleTrianglesForced"), 1.0) << wedge[0];
    EXPECT_NEAR(result.Count("MinimumAngle"), wedge[0], 0.5);
    EXPECT_GT(result.Count("MinimumAngleUnforced"), 26.0) << wedge[0] << " " << wedge[1];
  }
}

TEST(DiscreteSurfaceRemesher, ASliverPatchAtAShortLineVanishes)
{
  // A region sliver 0.01 wide at its short side A - B and 0.5 long, at h =
  // 0.4 to 0.6: the short line's merge used to be refused (the sliver's
  // loop would keep two sides), and its needles had 1.1 degrees. Now the
  // sliver vanishes: its two long lines share one segment, across which
  // the square's region is meshed as across an inner line.
  for (double h : { 0.4, 0.5, 0.6 })
  {
    const auto result = RemeshByRegion(RemeshTestShapes::SquareWithSliverRegion(), h);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
    EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
    EXPECT_EQ(EulerCharacteristic(result.Mesh), 1);
    EXPECT_EQ(result.Count("CollapsedShortLines"), 1.0) << h;
    EXPECT_EQ(result.Count("VanishedSliverPatches"), 1.0) << h;
    EXPECT_EQ(result.Count("ShortLineRetries"), 0.0) << h;
    EXPECT_GT(result.Count("MinimumAngle"), 30.0) << h;
    auto* region = result.Mesh->GetCellData()->GetArray("Region");
    ASSERT_NE(region, nullptr);
    for (vtkIdType c = 0; c < result.Mesh->GetNumberOfCells(); ++c)
    {
      EXPECT_EQ(region->GetTuple1(c), 0.0);
    }
  }
}

TEST(DiscreteSurfaceRemesher, TheCornersOfALineFarShorterThanTheMeshBecomeOnePoint)
{
  // Three regions whose lines meet y = 0.5 at two corners 0.003 apart, a
  // thirtieth of h = 0.1: the short line's one segment made needles on both
  // of its patches. Its corners merge (the junction stays), the regions and
  // the conforming boundary stay, and no triangle is a needle.
  auto square = RemeshTestShapes::SquareWithRegionStep(0.003, false);
  for (double length : { 0.0, 0.2 })
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(square);
    remesher->SetRegionArrayName("Region");
    remesher->SetTargetEdgeLength(0.1);
    remesher->SetShortLineLength(length);
    const auto result = RemeshTestChecks::Update(remesher);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
    EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
    EXPECT_EQ(EulerCharacteristic(result.Mesh), 1);
    ASSERT_NE(result.Mesh->GetCellData()->GetArray("Region"), nullptr);
    EXPECT_EQ(RegionLabels(result.Mesh).size(), 3u);
    if (length == 0.0)
    {
      EXPECT_EQ(result.Count("CollapsedShortLines"), 0.0);
      EXPECT_LT(result.Count("MinimumAngle"), 10.0);
      continue;
    }
    EXPECT_EQ(result.Count("CollapsedShortLines"), 1.0);
    EXPECT_GT(result.Count("MinimumAngle"), 25.0);
    EXPECT_LT(result.Count("MaximumAngle"), 130.0);
    // The merged corner is one of the two, and no output point is near the other.
    double nearest[2] = { 1.0, 1.0 };
    for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
    {
      const double* x = result.Mesh->GetPoint(p);
      for (int k = 0; k < 2; ++k)
      {
        nearest[k] = std::min(nearest[k], std::hypot(x[0] - (0.5 + 0.003 * k), x[1] - 0.5));
      }
    }
    EXPECT_LT(std::min(nearest[0], nearest[1]), 1e-6);
    EXPECT_GT(std::max(nearest[0], nearest[1]), 0.002);
  }
}

TEST(DiscreteSurfaceRemesher, TwoShortLinesInARowBothMerge)
{
  // Corners A, B, C 0.004 and 0.007 apart on y = 0.5, a line leaving each,
  // at h = 0.1 (merge length 0.02). AB merges first (into B, the junction);
  // BC was then refused, since B had taken part in a merge, and its segment
  // of 0.007 made needles. Now C comes to B, the point that stays, as it
  // lies within the merge length of it: one point for all three.
  auto square = RemeshTestShapes::SquareWithTwoShortLinesInARow(0.004, 0.007);
  const auto result = RemeshByRegion(square, 0.1);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Count("CollapsedShortLines"), 2.0);
  EXPECT_GT(result.Count("MinimumAngle"), 25.0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_EQ(EulerCharacteristic(result.Mesh), 1);
  ASSERT_NE(result.Mesh->GetCellData()->GetArray("Region"), nullptr);
  EXPECT_EQ(RegionLabels(result.Mesh).size(), 4u);
  // Every output point stays away from A and C but for the merged one at B.
  for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = result.Mesh->GetPoint(p);
    const double toB = std::hypot(x[0] - 0.504, x[1] - 0.5);
    EXPECT_TRUE(toB < 1e-6 || toB > 0.02) << x[0] << " " << x[1];
  }
}

TEST(DiscreteSurfaceRemesher, AShortLineAtTheEndOfAStripAsNarrowStays)
{
  // A strip 0.003 wide ends in a line of that length: merging its corners
  // would close the strip's two lines onto each other at 0 degrees (a patch
  // of no area, which the front fills with flat triangles). The line stays.
  auto square = RemeshTestShapes::SquareWithRegionStep(0.003, true);
  const auto result = RemeshByRegion(square, 0.1);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Count("CollapsedShortLines"), 0.0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_EQ(EulerCharacteristic(result.Mesh), 1);
}

TEST(DiscreteSurfaceRemesher, AChamferFarNarrowerThanTheMeshBecomesOneSharpEdge)
{
  // The chamfer's two 45 degree ridges run 0.028 apart, a seventeenth of
  // h = 0.5: the strip between them took a row of slivers along it
  // (measured without: smallest angle 3.2 degrees, 30.3 with). With a narrow-strip
  // width of 0.1 h one ridge goes, the other is one sharp edge of 90
  // degrees, and both ridges of the input stay within 0.1 h of it.
  auto block = RemeshTestShapes::ChamferedBlock(0.02);
  const double h = 0.5;
  for (double width : { 0.0, 0.1 })
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(block);
    remesher->SetTargetEdgeLength(h);
    remesher->SetNarrowStripWidth(width);
    const auto result = RemeshTestChecks::Update(remesher);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    if (width == 0.0)
    {
      EXPECT_LT(result.Count("MinimumAngleUnforced"), 15.0);
      EXPECT_EQ(result.Count("NarrowStripRidgeEdges"), 0.0);
      continue;
    }
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
    EXPECT_EQ(RemeshTestChecks::CountBoundaryEdges(result.Mesh), 0);
    EXPECT_EQ(EulerCharacteristic(result.Mesh), 2);
    EXPECT_EQ(result.Count("NarrowStripRidgeEdges"), 1.0);
    EXPECT_GT(result.Count("MinimumAngleUnforced"), 25.0);
    EXPECT_LT(result.Count("MaximumAngle"), 130.0);
    // Recall: points along both input ridges near a sharp output edge.
    vtkNew<vtkFeatureEdges> sharp;
    sharp->SetInputData(result.Mesh);
    sharp->SetFeatureAngle(30.0);
    sharp->BoundaryEdgesOff();
    sharp->NonManifoldEdgesOff();
    sharp->ManifoldEdgesOff();
    sharp->Update();
    vtkNew<vtkCellLocator> locator;
    locator->SetDataSet(sharp->GetOutput());
    locator->BuildLocator();
    double farthest = 0.0;
    for (const auto& ridge : { std::array<double, 2>{ 2.0, 0.98 }, { 1.98, 1.0 } })
    {
      for (int i = 0; i <= 40; ++i)
      {
        const double x[3] = { 0.1 * i, ridge[0], ridge[1] };
        double closest[3], d2;
        vtkIdType cell;
        int sub;
        locator->FindClosestPoint(x, closest, cell, sub, d2);
        farthest = std::max(farthest, std::sqrt(d2));
      }
    }
    EXPECT_LT(farthest, 0.1 * h);
  }
}

TEST(DiscreteSurfaceRemesher, RecoveryKeepsARidgeOfLittleMoreThanTheFeatureAngleSharp)
{
  // Two coarse arcs (4 facets 0.5 long, turning down by 30 degrees in all)
  // meet at a ridge that turns by 31 degrees. Remeshed at h = 0.2, the new
  // triangles beside the ridge lie on its facets and meet at 31 degrees; the
  // recovered surface bends them down towards the arcs, and the cubic
  // recovery flattened every one of its 20 ridge edges to 30 degrees or
  // less (measured without the check; 9 of 20 at 33 degrees with arcs of 60).
  // Moves that flatten a ridge on a line are undone.
  std::vector<std::array<double, 2>> profile;
  for (int side : { -1, 1 })
  {
    std::vector<std::array<double, 2>> arc;
    double y = 0.0, z = 0.0;
    for (int k = 0; k < 4; ++k)
    {
      const double slope = vtkMath::RadiansFromDegrees(15.5 + 30.0 * k / 4.0);
      y += 0.5 * std::cos(slope);
      z -= 0.5 * std::sin(slope);
      arc.push_back({ { side * y, z } });
    }
    if (side < 0)
    {
      profile.insert(profile.end(), arc.rbegin(), arc.rend());
      profile.push_back({ { 0.0, 0.0 } });
    }
    else
    {
      profile.insert(profile.end(), arc.begin(), arc.end());
    }
  }
  auto roof = RemeshTestShapes::ExtrudedProfile(profile);
  auto sharpEdges = [](vtkPolyData* mesh)
  {
    vtkNew<vtkFeatureEdges> sharp;
    sharp->SetInputData(mesh);
    sharp->SetFeatureAngle(30.0);
    sharp->BoundaryEdgesOff();
    sharp->NonManifoldEdgesOff();
    sharp->ManifoldEdgesOff();
    sharp->Update();
    return sharp->GetOutput()->GetNumberOfCells();
  };
  vtkIdType withoutRecovery = 0;
  for (int mode : { vtkDiscreteSurfaceRemesher::RECOVERY_NONE,
         vtkDiscreteSurfaceRemesher::RECOVERY_QUADRATIC,
         vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC })
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(roof);
    remesher->SetTargetEdgeLength(0.2);
    remesher->SetRecoveryMode(mode);
    const auto result = RemeshTestChecks::Update(remesher);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    const vtkIdType sharp = sharpEdges(result.Mesh);
    if (mode == vtkDiscreteSurfaceRemesher::RECOVERY_NONE)
    {
      withoutRecovery = sharp;
      EXPECT_EQ(sharp, 20);
      continue;
    }
    EXPECT_EQ(sharp, withoutRecovery) << "mode " << mode;
    EXPECT_GT(result.Count("RecoveryMovedPoints"), 0.0) << "mode " << mode;
  }
}

TEST(DiscreteSurfaceRemesher, ASliverFaceBetweenLinesIsSplitAtTheFootOfItsAltitude)
{
  // The region patch is one face of 146.6 degrees at A between the corners
  // B and C; at h = 2.5 its loop is the chord BC and the line B-A-C opened
  // at A, so the front could only make that one cap (measured without the
  // split: one triangle of 146.6 degrees). BC takes a point at the foot of the altitude
  // from A: two triangles with right angles there.
  auto square = RemeshTestShapes::SquareWithObtuseRegion();
  const auto result = RemeshByRegion(square, 2.5);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  vtkDataArray* region = result.Mesh->GetCellData()->GetArray("Region");
  ASSERT_NE(region, nullptr);
  vtkIdType inRegion = 0;
  double largest = 0.0;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < result.Mesh->GetNumberOfCells(); ++c)
  {
    if (region->GetTuple1(c) != 1.0)
    {
      continue;
    }
    ++inRegion;
    result.Mesh->GetCellPoints(c, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    double x[3][3];
    for (int k = 0; k < 3; ++k)
    {
      result.Mesh->GetPoint(ids->GetId(k), x[k]);
    }
    for (int k = 0; k < 3; ++k)
    {
      double u[3], v[3];
      vtkMath::Subtract(x[(k + 1) % 3], x[k], u);
      vtkMath::Subtract(x[(k + 2) % 3], x[k], v);
      largest = std::max(largest, vtkMath::DegreesFromRadians(vtkMath::AngleBetweenVectors(u, v)));
    }
  }
  EXPECT_EQ(inRegion, 2);
  EXPECT_LT(largest, 95.0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(DiscreteSurfaceRemesher, ALineBesideABentOneDoesNotCrossItsChords)
{
  // The arc of the disc runs 0.02 (or 0.1) outside the circle; at h = 0.5
  // (or 1.3) the circle's chords sag by about h^2 / 8, more than that, and
  // the arc's chords cut into them: the ring between had a boundary that
  // crossed itself (measured before: "Cannot remesh patch 2 (161 host
  // faces): 17 front side(s) could not be closed", and patch 1 for the
  // other). The chords that enclose a point of the other line are split at
  // their host vertex farthest from the chord.
  for (const auto& [gap, h] : { std::pair<double, double>{ 0.02, 0.5 }, { 0.1, 1.3 } })
  {
    auto disc = RemeshTestShapes::DiscWithNarrowArc(gap);
    const RemeshTestChecks::Run result = RemeshByRegion(disc, h);
    ASSERT_EQ(result.Errors, 0) << "gap " << gap << ": " << result.Message;
    EXPECT_GT(result.Count("LineSplitChords"), 0.0) << "gap " << gap;
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh)) << "gap " << gap;
    EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0) << "gap " << gap;
    // Flat: no triangle turned over (all face +z or all -z) and no two
    // triangles overlap.
    const std::vector<double> points = RemeshTestChecks::Coordinates(result.Mesh);
    std::vector<vtkIdType> triangles;
    int up = 0, down = 0;
    for (vtkIdType c = 0; c < result.Mesh->GetNumberOfCells(); ++c)
    {
      vtkIdType n;
      const vtkIdType* ids;
      result.Mesh->GetCellPoints(c, n, ids);
      triangles.insert(triangles.end(), ids, ids + 3);
      const double* a = points.data() + 3 * ids[0];
      const double* b = points.data() + 3 * ids[1];
      const double* d = points.data() + 3 * ids[2];
      const double z = (b[0] - a[0]) * (d[1] - a[1]) - (b[1] - a[1]) * (d[0] - a[0]);
      (z > 0.0 ? up : down) += 1;
    }
    EXPECT_EQ(std::min(up, down), 0) << "gap " << gap;
    EXPECT_EQ(vtkRemeshSelfIntersection().Execute(points, triangles).Pairs, 0) << "gap " << gap;
    // All three regions are in the output.
    std::set<double> patches;
    auto* ids = result.Mesh->GetCellData()->GetArray("PatchId");
    ASSERT_NE(ids, nullptr);
    for (vtkIdType c = 0; c < ids->GetNumberOfTuples(); ++c)
    {
      patches.insert(ids->GetTuple1(c));
    }
    EXPECT_EQ(patches.size(), 3u) << "gap " << gap;
  }
}

TEST(DiscreteSurfaceRemesher, LinesCrowdedFarBelowTheSizeGiveUpInsteadOfRunningForHours)
{
  // The Dini surface's pinched end: at d/100 the front of its big patch
  // looked at every crowded point for each of thousands of sides (measured:
  // no end after 120 s), and its mesh from the host faces split the slivers
  // into 218 000 triangles whose intersection check alone took 79 s. The
  // front now stops at its work limit and the mesh from the host faces at
  // ten times the triangles the patch's area asks for, and the message says
  // so (here an error: nothing else meshes that patch).
  auto dini = RemeshTestShapes::PinchedDini();
  const auto result = Remesh(dini, 0.01, 2);
  const std::string all = result.Message + "\n" + result.Messages;
  EXPECT_NE(all.find("crowd together"), std::string::npos) << all;
  EXPECT_NE(all.find("grew past"), std::string::npos) << all;
  if (result.Errors > 0)
  {
    EXPECT_EQ(result.Mesh->GetNumberOfCells(), 0); // no silently broken output
  }
}

TEST(DiscreteSurfaceRemesher, AMoebiusStripGivesAnErrorThatSaysWhy)
{
  // No orientation of a Moebius strip makes every edge's two faces agree:
  // the edges where the repair leaves them disagreeing are a line (so
  // that parts they separate are meshed each on its own: the truck of
  // defects/), here one inside the strip's only patch, which no mesh with
  // one orientation can follow. The error says so (it said that the
  // front's mesh leaves a fold or a hole).
  auto strip = RemeshTestShapes::MoebiusStrip();
  const auto result = Remesh(strip, 0.05);
  EXPECT_GT(result.Errors, 0);
  EXPECT_NE(result.Message.find("not orientable"), std::string::npos) << result.Message;
  EXPECT_EQ(result.Mesh->GetNumberOfCells(), 0);
}

TEST(DiscreteSurfaceRemesher, ReproducesALinearPointFieldAndCarriesCellData)
{
  auto cube = RemeshTestShapes::Cube();
  vtkNew<vtkDoubleArray> field;
  field->SetName("Linear");
  for (vtkIdType p = 0; p < cube->GetNumberOfPoints(); ++p)
  {
    const double* x = cube->GetPoint(p);
    field->InsertNextValue(2.0 * x[0] + 3.0 * x[1] - x[2] + 1.0);
  }
  cube->GetPointData()->AddArray(field);
  vtkNew<vtkIntArray> label;
  label->SetName("Label");
  for (vtkIdType c = 0; c < cube->GetNumberOfCells(); ++c)
  {
    label->InsertNextValue(static_cast<int>(10 + c));
  }
  cube->GetCellData()->AddArray(label);
  const auto result = Remesh(cube, 0.1);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  vtkDataArray* carried = result.Mesh->GetPointData()->GetArray("Linear");
  ASSERT_NE(carried, nullptr);
  for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
  {
    const double* x = result.Mesh->GetPoint(p);
    EXPECT_NEAR(carried->GetTuple1(p), 2.0 * x[0] + 3.0 * x[1] - x[2] + 1.0, 1e-9);
  }
  // Each patch (a cube face) carries the label of its input cell only.
  vtkDataArray* labels = result.Mesh->GetCellData()->GetArray("Label");
  vtkDataArray* patches = result.Mesh->GetCellData()->GetArray("PatchId");
  ASSERT_NE(labels, nullptr);
  std::map<int, std::set<int>> seen;
  for (vtkIdType c = 0; c < result.Mesh->GetNumberOfCells(); ++c)
  {
    seen[static_cast<int>(patches->GetTuple1(c))].insert(static_cast<int>(labels->GetTuple1(c)));
  }
  for (const auto& entry : seen)
  {
    EXPECT_EQ(entry.second.size(), 1u) << "patch " << entry.first;
  }
}

TEST(DiscreteSurfaceRemesher, EmptyInputGivesEmptyOutput)
{
  vtkNew<vtkPolyData> empty;
  const auto result = Remesh(empty, 0.1);
  EXPECT_EQ(result.Mesh->GetNumberOfCells(), 0);
  EXPECT_EQ(result.Errors, 0);
}

TEST(DiscreteSurfaceRemesher, ParametersRoundTripAndArePrinted)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  EXPECT_EQ(remesher->GetRelativeEdgeLength(), 0.02);
  remesher->SetTargetEdgeLength(0.5);
  EXPECT_EQ(remesher->GetTargetEdgeLength(), 0.5);
  remesher->SetRelativeEdgeLength(5.0); // clamped
  EXPECT_EQ(remesher->GetRelativeEdgeLength(), 1.0);
  remesher->SetFeatureAngle(45.0);
  EXPECT_EQ(remesher->GetFeatureAngle(), 45.0);
  remesher->SetMinimumAngle(100.0); // clamped
  EXPECT_EQ(remesher->GetMinimumAngle(), 60.0);
  remesher->GenerateHostFaceIdsOn();
  EXPECT_TRUE(remesher->GetGenerateHostFaceIds());
  EXPECT_FALSE(remesher->GetAdaptiveSize());
  remesher->AdaptiveSizeOn();
  EXPECT_TRUE(remesher->GetAdaptiveSize());
  EXPECT_EQ(remesher->GetCurvatureAngle(), 20.0);
  remesher->SetCurvatureAngle(0.0); // clamped
  EXPECT_EQ(remesher->GetCurvatureAngle(), 1.0);
  EXPECT_EQ(remesher->GetCornerTurnLength(), 0.0);
  remesher->SetCornerTurnLength(2.0); // clamped
  EXPECT_EQ(remesher->GetCornerTurnLength(), 1.0);
  EXPECT_EQ(remesher->GetChordError(), 0.0);
  remesher->SetChordError(-1.0); // clamped
  EXPECT_EQ(remesher->GetChordError(), 0.0);
  remesher->SetChordError(2.0); // clamped
  EXPECT_EQ(remesher->GetChordError(), 1.0);
  EXPECT_EQ(remesher->GetSizeGradation(), 0.3);
  remesher->SetSizeGradation(10.0); // clamped
  EXPECT_EQ(remesher->GetSizeGradation(), 2.0);
  EXPECT_TRUE(remesher->GetDetectRidges());
  EXPECT_TRUE(remesher->GetMergePoints());
  EXPECT_TRUE(remesher->GetRepairOrientation());
  remesher->SetRelativeMergeTolerance(1.0); // clamped
  EXPECT_EQ(remesher->GetRelativeMergeTolerance(), 0.01);
  std::ostringstream text;
  remesher->Print(text);
  for (const char* name : { "TargetEdgeLength",
         "RelativeEdgeLength",
         "MinimumEdgeLength",
         "MaximumEdgeLength",
         "FeatureAngle",
         "CornerAngle",
         "CornerTurnLength",
         "StretchFactor",
         "StretchDirection",
         "RegionArrayName",
         "MinimumAngle",
         "OutputPointsPrecision",
         "GeneratePatchIds",
         "GenerateHostFaceIds",
         "AdaptiveSize",
         "ChordError",
         "CurvatureAngle",
         "SizeGradation",
         "DetectRidges",
         "MergePoints",
         "RelativeMergeTolerance",
         "RepairOrientation" })
  {
    EXPECT_NE(text.str().find(name), std::string::npos) << name;
  }
}

TEST(DiscreteSurfaceRemesher, AJaggedBoundaryHasNoCornerAtEveryJag)
{
  // A square whose boundary points step 0.004 in and out every 0.01 turn
  // by 77 degrees each, so each was a corner and each boundary line one
  // segment of 0.01: at h = 0.15 the segments stayed and their triangles
  // were needles. Measured over h/4 (CornerTurnLength 0.25) the jags
  // hardly turn: only the four
  // corners of the square are corners, and its four sides are lines.
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(RemeshTestShapes::SquareWithJaggedBoundary(100, 0.004));
  remesher->SetTargetEdgeLength(0.15);
  remesher->SetCornerTurnLength(0.25);
  const auto result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GT(result.Count("DroppedJaggedCorners"), 350.0);
  EXPECT_EQ(result.Count("NumberOfMeshLines"), 4.0);
  EXPECT_GT(result.Count("MinimumAngle"), 30.0);
  EXPECT_GT(result.Count("EdgesInBand"), 0.95);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

namespace
{
// Median over the triangles of their extent along the unit `d` over their
// extent across it.
double MedianStretch(vtkPolyData* mesh, const double d[3])
{
  std::vector<double> along, across;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, ids);
    double low = VTK_DOUBLE_MAX, high = -VTK_DOUBLE_MAX, wide = 0.0;
    for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
    {
      double x[3];
      mesh->GetPoint(ids->GetId(i), x);
      low = std::min(low, vtkMath::Dot(x, d));
      high = std::max(high, vtkMath::Dot(x, d));
      for (vtkIdType j = 0; j < i; ++j)
      {
        double y[3], e[3];
        mesh->GetPoint(ids->GetId(j), y);
        vtkMath::Subtract(x, y, e);
        const double t = vtkMath::Dot(e, d);
        wide = std::max(wide, std::sqrt(std::max(0.0, vtkMath::Dot(e, e) - t * t)));
      }
    }
    along.push_back(high - low);
    across.push_back(wide);
  }
  std::nth_element(along.begin(), along.begin() + along.size() / 2, along.end());
  std::nth_element(across.begin(), across.begin() + across.size() / 2, across.end());
  return along[along.size() / 2] / across[across.size() / 2];
}
} // namespace

TEST(DiscreteSurfaceRemesher, StretchedElementsAreLongerAlongTheStretchDirection)
{
  // The unit square with a linear field, stretched 3 times along x at
  // h = 0.05 across: the triangles are about three times as long along x
  // as without, every point stays on the square, the field is exact at the
  // new points, and the squeezed mesh (where the quality is measured) is
  // as good as an isotropic one.
  auto square = RemeshTestShapes::OpenSquare(10);
  vtkNew<vtkDoubleArray> field;
  field->SetName("Field");
  for (vtkIdType p = 0; p < square->GetNumberOfPoints(); ++p)
  {
    const double* x = square->GetPoint(p);
    field->InsertNextValue(1.0 + x[0] + 2.0 * x[1]);
  }
  square->GetPointData()->AddArray(field);
  const double x[3] = { 1.0, 0.0, 0.0 };
  double ratio[2] = { 0.0, 0.0 };
  for (int stretched = 0; stretched < 2; ++stretched)
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(square);
    remesher->SetTargetEdgeLength(0.05);
    remesher->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    remesher->SetStretchFactor(stretched ? 3.0 : 1.0);
    remesher->SetStretchDirection(2.0, 0.0, 0.0); // any length
    const auto result = RemeshTestChecks::Update(remesher);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    ratio[stretched] = MedianStretch(result.Mesh, x);
    EXPECT_GT(result.Count("MeanQuality"), 0.97);
    EXPECT_GT(result.Count("EdgesInBand"), 0.95);
    EXPECT_EQ(result.Count("StretchFactor"), stretched ? 3.0 : 1.0);
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
    auto* values = result.Mesh->GetPointData()->GetArray("Field");
    ASSERT_NE(values, nullptr);
    for (vtkIdType p = 0; p < result.Mesh->GetNumberOfPoints(); ++p)
    {
      const double* y = result.Mesh->GetPoint(p);
      EXPECT_NEAR(y[2], 0.0, 1e-12);
      EXPECT_LE(std::max(std::abs(y[0]), std::abs(y[1])), 0.5 + 1e-12);
      EXPECT_NEAR(values->GetTuple1(p), 1.0 + y[0] + 2.0 * y[1], 1e-9);
    }
  }
  // Each triangle is three times as long along x as the squeezed one it
  // maps from; the isotropic mesh is another mesh, of other medians
  // (measured: 1.04 and 2.56).
  EXPECT_GT(ratio[1] / ratio[0], 2.2) << ratio[0] << " " << ratio[1];
  EXPECT_LT(ratio[1] / ratio[0], 3.8) << ratio[0] << " " << ratio[1];
  EXPECT_GT(ratio[1], 2.2);
}

TEST(DiscreteSurfaceRemesher, AStretchTakesSourcesAndFeatureEdgesInTheInputsSpace)
{
  // The square (10 x 10 quads, points 0.1 apart) stretched 3 times along x:
  // a size source at (0.4, 0) and a user line along x = 0.2 (on the
  // square's points) are where the
  // input is, not where the squeezed surface has them (x / 3): the source
  // reaches the surface (no warning) and makes edges of its size there,
  // and the line matches host edges and becomes one of the mesh.
  auto square = RemeshTestShapes::OpenSquare(10);
  vtkNew<vtkPoints> linePoints;
  vtkNew<vtkCellArray> lineCells;
  lineCells->InsertNextCell(11);
  for (int k = 0; k <= 10; ++k)
  {
    lineCells->InsertCellPoint(linePoints->InsertNextPoint(0.2, -0.5 + 0.1 * k, 0.0));
  }
  vtkNew<vtkPolyData> line;
  line->SetPoints(linePoints);
  line->SetLines(lineCells);
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(square);
  remesher->SetFeatureEdgesData(line);
  remesher->SetTargetEdgeLength(0.1);
  remesher->SetStretchFactor(3.0);
  remesher->AddSizeSource(0.4, 0.0, 0.0, 0.05, 0.02);
  const auto result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Messages.find("reaches no part"), std::string::npos) << result.Messages;
  EXPECT_GT(result.Count("SizeDataSources"), 0.0);
  EXPECT_EQ(result.Count("UnmatchedUserSegments"), 0.0);
  EXPECT_GT(result.Count("UserEdges"), 0.0);
  EXPECT_EQ(result.Count("NumberOfPatches"), 2.0);
  // The shortest edge at the source is near its size across the stretch.
  double shortest = VTK_DOUBLE_MAX;
  vtkNew<vtkIdList> cell;
  for (vtkIdType c = 0; c < result.Mesh->GetNumberOfCells(); ++c)
  {
    result.Mesh->GetCellPoints(c, cell);
    for (vtkIdType k = 0; k < 3; ++k)
    {
      double a[3], b[3];
      result.Mesh->GetPoint(cell->GetId(k), a);
      result.Mesh->GetPoint(cell->GetId((k + 1) % 3), b);
      if (std::hypot(0.5 * (a[0] + b[0]) - 0.4, 0.5 * (a[1] + b[1])) < 0.05)
      {
        shortest = std::min(shortest, std::sqrt(vtkMath::Distance2BetweenPoints(a, b)));
      }
    }
  }
  EXPECT_LT(shortest, 0.04);
}

TEST(DiscreteSurfaceRemesher, AStretchKeepsTheRidgesOfTheInputsSpace)
{
  // A fold of 35 degrees stretched 3 times along the normal of its plane:
  // squeezed, the fold turns by 13 degrees only and was no ridge there.
  // Its faces' angle is measured in the input's space: the ridge stays a
  // line of the new mesh.
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(RemeshTestShapes::Fold(35.0));
  remesher->SetTargetEdgeLength(0.2);
  remesher->SetStretchFactor(3.0);
  remesher->SetStretchDirection(0.0, 0.0, 1.0);
  const auto result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GT(result.Count("RidgeEdges"), 0.0);
  EXPECT_EQ(result.Count("NumberOfPatches"), 2.0);
  // A zero direction is refused with a message.
  remesher->SetStretchDirection(0.0, 0.0, 0.0);
  const auto zero = RemeshTestChecks::Update(remesher);
  EXPECT_GT(zero.Errors, 0);
  EXPECT_NE(zero.Message.find("stretch direction"), std::string::npos) << zero.Message;
  EXPECT_EQ(zero.Mesh->GetNumberOfCells(), 0);
}

TEST(DiscreteSurfaceRemesher, EdgeLengthBoundsCapTheTargetAndMayNotCross)
{
  // The maximum caps the target: edges of 0.5 asked for on the unit cube,
  // at most 0.2 allowed, give edges round 0.2.
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(RemeshTestShapes::Cube());
  remesher->SetTargetEdgeLength(0.5);
  remesher->SetMaximumEdgeLength(0.2);
  const auto capped = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(capped.Errors, 0) << capped.Message;
  EXPECT_NEAR(capped.Count("TargetEdgeLength"), 0.2, 1e-12);
  EXPECT_GT(capped.Count("EdgesInBand"), 0.9);
  // A minimum above the maximum is refused with a message naming both.
  remesher->SetMinimumEdgeLength(0.3);
  const auto crossed = RemeshTestChecks::Update(remesher);
  EXPECT_GT(crossed.Errors, 0);
  EXPECT_NE(
    crossed.Message.find("minimum edge length 0.3 exceeds the maximum 0.2"), std::string::npos)
    << crossed.Message;
  EXPECT_EQ(crossed.Mesh->GetNumberOfCells(), 0);
}

TEST(DiscreteSurfaceRemesher, SharpEdgeOfAWedgeIsMeshedByTheFront)
{
  // Near the sharp edge the two sides are closer than h: a side must not
  // close onto a point of the boundary loop on the other side (every host
  // face there faces away), or the mesh wraps round the edge and the front
  // cannot close (then the patch went to the local remesher).
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(RemeshTestShapes::TeardropPrism());
  remesher->SetTargetEdgeLength(0.15);
  const RemeshTestChecks::Run result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(RemeshTestChecks::Count(result.Mesh, "LocalRemeshedPatches"), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  EXPECT_GE(RemeshTestChecks::Count(result.Mesh, "MinimumAngle"), 25.0);
  EXPECT_GE(RemeshTestChecks::Count(result.Mesh, "EdgesInBand"), 0.95);
}

TEST(DiscreteSurfaceRemesher, AdaptiveSizeFollowsTheCurvatureOfAThinTorus)
{
  // Tube radius 0.3 at h = 0.15: an edge turns the tube by about 29
  // degrees, three times the 10 allowed here. The adaptive mesh is finer
  // round the tube, follows the input more closely and stays valid.
  auto torus = RemeshTestShapes::Torus();
  const auto uniform = Remesh(torus, 0.04);
  auto remesher = AdaptiveRemesher(torus, 0.04);
  remesher->SetCurvatureAngle(10.0);
  const auto adaptive = RemeshTestChecks::Update(remesher);
  ExpectValidClosedMesh(uniform, torus, 0);
  ExpectValidClosedMesh(adaptive, torus, 0);
  EXPECT_EQ(uniform.Count("SizeAdaptive"), 0.0);
  EXPECT_EQ(adaptive.Count("SizeAdaptive"), 1.0);
  EXPECT_GT(adaptive.Count("SizeCurvatureSources"), 0.0);
  EXPECT_GT(adaptive.Mesh->GetNumberOfCells(), 1.5 * uniform.Mesh->GetNumberOfCells());
  EXPECT_LT(adaptive.Count("DistanceMaxInToOut"), 0.5 * uniform.Count("DistanceMaxInToOut"));
  // The edges follow the size asked for, not the target.
  EXPECT_GT(adaptive.Count("EdgesInLocalBand"), 0.9);
  EXPECT_LT(adaptive.Count("EdgesInBand"), adaptive.Count("EdgesInLocalBand"));
  EXPECT_GT(adaptive.Count("MeanQuality"), 0.95);
  EXPECT_EQ(uniform.Count("EdgesInLocalBand"), uniform.Count("EdgesInBand"));
}

TEST(DiscreteSurfaceRemesher, ChordErrorRefinesOnlyWhereTheUniformMeshCutsTheSurface)
{
  // The thin torus (tube 0.3). At h = 0.15 a triangle leaves the tube by
  // about h^2 / (6 * 0.3) = 0.08 h, within the chord error of 0.1 h: the
  // size stays about uniform (the turn between facets cut by the size
  // grid's cells is measured over less than a facet, so a few sources ask
  // for a little less) and the mesh is about the one without. At
  // h = 0.3 it would leave it by 0.17 h: the size drops round the tube, the
  // mesh follows the input more closely, and with a chord error of 0 it
  // does not (measured: 332 -> 586 triangles, input-to-output distance
  // 0.067 -> 0.046, 99% of edges in the band of the size asked for; at
  // h = 0.15, 1278 and 1268 triangles, smallest size ratio 0.94).
  auto torus = RemeshTestShapes::Torus();
  auto withChord = [&](double relative, double chord)
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(torus);
    remesher->SetRelativeEdgeLength(relative);
    remesher->SetChordError(chord);
    remesher->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
    return RemeshTestChecks::Update(remesher);
  };
  const auto fineUniform = withChord(0.04, 0.0);
  const auto fineChord = withChord(0.04, 0.1);
  ExpectValidClosedMesh(fineChord, torus, 0);
  EXPECT_GT(fineChord.Count("SizeSmallestRatio"), 0.8);
  EXPECT_LT(std::abs(fineChord.Mesh->GetNumberOfCells() - fineUniform.Mesh->GetNumberOfCells()),
    0.05 * fineUniform.Mesh->GetNumberOfCells());
  EXPECT_GT(fineChord.Count("EdgesInBand"), 0.95);

  const auto coarseUniform = withChord(0.08, 0.0);
  const auto coarseChord = withChord(0.08, 0.1);
  ExpectValidClosedMesh(coarseUniform, torus, 0);
  ExpectValidClosedMesh(coarseChord, torus, 0);
  EXPECT_EQ(coarseUniform.Count("SizeCurvatureSources"), 0.0);
  EXPECT_GT(coarseChord.Count("SizeCurvatureSources"), 0.0);
  EXPECT_EQ(coarseChord.Count("SizeAdaptive"), 0.0);
  EXPECT_GT(coarseChord.Mesh->GetNumberOfCells(), 1.2 * coarseUniform.Mesh->GetNumberOfCells());
  EXPECT_LT(coarseChord.Count("DistanceMaxInToOut"), 0.8 * coarseUniform.Count("DistanceMaxInToOut"));
  EXPECT_GT(coarseChord.Count("EdgesInLocalBand"), 0.9);
  EXPECT_GT(coarseChord.Count("MeanQuality"), 0.95);
}

TEST(DiscreteSurfaceRemesher, AdaptiveSizeAndCubicRecoveryTogether)
{
  // The thin torus (ring 1, tube 0.3, 48 x 16 facets) at h = 0.15: the
  // adaptive mesh with cubic recovery lies far closer to the exact torus
  // than the uniform one on the facets (measured with surface-remesh:
  // 0.00015 against 0.0094, the facets' own chord error), and the recovery
  // flips nothing.
  auto torus = RemeshTestShapes::Torus();
  auto farthest = [](vtkPolyData* mesh)
  {
    double worst = 0.0;
    for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
    {
      double x[3];
      mesh->GetPoint(i, x);
      const double ring = std::sqrt(x[0] * x[0] + x[1] * x[1]) - 1.0;
      worst = std::max(worst, std::fabs(std::sqrt(ring * ring + x[2] * x[2]) - 0.3));
    }
    return worst;
  };
  const auto uniform = Remesh(torus, 0.04);
  auto remesher = AdaptiveRemesher(torus, 0.04);
  remesher->SetRecoveryModeToCubic();
  const auto both = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(both.Errors, 0) << both.Message;
  EXPECT_EQ(RemeshTestChecks::CountBoundaryEdges(both.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(both.Mesh));
  EXPECT_EQ(EulerCharacteristic(both.Mesh), 0);
  EXPECT_EQ(both.Count("RecoveryBadTriangles"), 0.0);
  EXPECT_EQ(both.Count("RecoveryIntersectingPairs"), 0.0);
  EXPECT_GT(both.Count("RecoveryMovedPoints"), 0.0);
  EXPECT_LT(farthest(both.Mesh), 0.1 * farthest(uniform.Mesh));
}

TEST(DiscreteSurfaceRemesher, ASizeArrayOnTheInputSetsTheEdgeLengths)
{
  // The unit square (x in [-0.5, 0.5]) asks for 0.03 at its left side and
  // 0.15 at its right, linearly: at a target of 0.15 the new edges follow
  // the array, 3-5 times shorter on the left than on the right.
  auto square = RemeshTestShapes::OpenSquare(60);
  vtkNew<vtkDoubleArray> sizes;
  sizes->SetName("Size");
  for (vtkIdType p = 0; p < square->GetNumberOfPoints(); ++p)
  {
    sizes->InsertNextValue(0.03 + 0.12 * (square->GetPoint(p)[0] + 0.5));
  }
  square->GetPointData()->AddArray(sizes);
  auto remesh = [&](const char* name)
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(square);
    remesher->SetTargetEdgeLength(0.15);
    remesher->SetSizeArrayName(name);
    return RemeshTestChecks::Update(remesher);
  };
  const auto result = remesh("Size");
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GT(result.Count("SizeDataSources"), 100.0);
  ExpectEdgesFollowTheRamp(result.Mesh);
  EXPECT_GT(result.Count("MeanQuality"), 0.95);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));

  // An array the input does not have, or of three components, is an error.
  const auto missing = remesh("NoSuchArray");
  EXPECT_GT(missing.Errors, 0);
  EXPECT_NE(missing.Message.find("NoSuchArray"), std::string::npos) << missing.Message;
  vtkNew<vtkDoubleArray> vectors;
  vectors->SetName("Vectors");
  vectors->SetNumberOfComponents(3);
  vectors->SetNumberOfTuples(square->GetNumberOfPoints());
  vectors->Fill(0.1);
  square->GetPointData()->AddArray(vectors);
  const auto threeComponents = remesh("Vectors");
  EXPECT_GT(threeComponents.Errors, 0);
  EXPECT_NE(threeComponents.Message.find("3 components"), std::string::npos)
    << threeComponents.Message;
  // Values that are not positive ask for nothing, with a warning.
  sizes->SetValue(0, -1.0);
  sizes->Modified();
  const auto negative = remesh("Size");
  EXPECT_EQ(negative.Errors, 0) << negative.Message;
  EXPECT_NE(negative.Messages.find("not positive numbers"), std::string::npos) << negative.Messages;
}

TEST(DiscreteSurfaceRemesher, ABackgroundMeshSetsTheEdgeLengths)
{
  // An image over the square carries the same sizes, 0.03 at x = -0.5 to
  // 0.15 at x = 0.5. The input is coarse (4 x 4 quads, faces 0.25-0.35
  // long): the background is probed at points h/2 apart on its faces, so
  // the sizes inside them count, not only at its 25 vertices.
  auto square = RemeshTestShapes::OpenSquare(4);
  vtkNew<vtkImageData> image;
  image->SetOrigin(-0.6, -0.6, -0.1);
  image->SetSpacing(0.05, 0.05, 0.1);
  image->SetDimensions(25, 25, 3);
  vtkNew<vtkDoubleArray> sizes;
  sizes->SetName("Size");
  for (vtkIdType p = 0; p < image->GetNumberOfPoints(); ++p)
  {
    const double x = std::max(-0.5, std::min(0.5, image->GetPoint(p)[0]));
    sizes->InsertNextValue(0.03 + 0.12 * (x + 0.5));
  }
  image->GetPointData()->AddArray(sizes);
  auto remesh = [&](const char* name)
  {
    vtkNew<vtkDiscreteSurfaceRemesher> remesher;
    remesher->SetInputData(square);
    remesher->SetBackgroundMeshData(image);
    remesher->SetBackgroundArrayName(name);
    remesher->SetTargetEdgeLength(0.15);
    return RemeshTestChecks::Update(remesher);
  };
  const auto result = remesh("Size");
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GT(result.Count("SizeDataSources"), 25.0); // more than the vertices
  EXPECT_EQ(result.Count("SizeBackgroundOutside"), 0.0);
  ExpectEdgesFollowTheRamp(result.Mesh);
  // A background mesh without the array's name, or with a name it does not
  // have, is an error.
  const auto unnamed = remesh(nullptr);
  EXPECT_GT(unnamed.Errors, 0);
  EXPECT_NE(unnamed.Message.find("BackgroundArrayName"), std::string::npos) << unnamed.Message;
  const auto missing = remesh("NoSuchArray");
  EXPECT_GT(missing.Errors, 0);
  EXPECT_NE(missing.Message.find("NoSuchArray"), std::string::npos) << missing.Message;
  // A background far from the surface: a warning, and the target size.
  image->SetOrigin(10.0, 10.0, 10.0);
  image->Modified();
  const auto away = remesh("Size");
  EXPECT_EQ(away.Errors, 0) << away.Message;
  EXPECT_NE(away.Messages.find("covers no part of the surface"), std::string::npos)
    << away.Messages;
  EXPECT_GT(away.Count("SizeBackgroundOutside"), 0.0);
}

TEST(DiscreteSurfaceRemesher, ASizeSourceRefinesRoundItsCentre)
{
  // A source of 0.02 within 0.1 of the square's centre, at a target of
  // 0.15: the edges there are near 0.02-0.04 and grow back with distance.
  auto square = RemeshTestShapes::OpenSquare(4);
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(square);
  remesher->SetTargetEdgeLength(0.15);
  remesher->AddSizeSource(0.0, 0.0, 0.0, 0.1, 0.02);
  EXPECT_EQ(remesher->GetNumberOfSizeSources(), 1);
  const auto result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GT(result.Count("SizeDataSources"), 0.0);
  const double near =
    MeanEdgeLength(result.Mesh, [](const double* x) { return std::hypot(x[0], x[1]) < 0.1; });
  const double far =
    MeanEdgeLength(result.Mesh, [](const double* x) { return std::hypot(x[0], x[1]) > 0.45; });
  ASSERT_GT(near, 0.0);
  ASSERT_GT(far, 0.0);
  EXPECT_LT(near, 0.04);
  EXPECT_GT(far, 0.1);
  // Invalid sources are refused with an error, and the filter keeps the valid one.
  vtkNew<RemeshTestChecks::MessageCounter> messages;
  messages->Watch(remesher);
  remesher->AddSizeSource(0.0, 0.0, 0.0, -1.0, 0.02);
  remesher->AddSizeSource(0.0, 0.0, 0.0, 0.1, 0.0);
  EXPECT_EQ(messages->Errors, 2);
  EXPECT_EQ(remesher->GetNumberOfSizeSources(), 1);
  remesher->RemoveAllSizeSources();
  EXPECT_EQ(remesher->GetNumberOfSizeSources(), 0);
}
