// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestChecks.h"
#include "RemeshTestShapes.h"
#include "vtkSurfaceFeatureRecovery.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkFloatArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkSMPTools.h"

#include <gtest/gtest.h>

#include <limits>
#include <sstream>

namespace
{
struct Result
{
  vtkSmartPointer<vtkPolyData> Surface;
  vtkSmartPointer<vtkPolyData> Lines;
  int Errors = 0;
  int Warnings = 0;
  std::string Message;
  double Count(const char* name) const { return RemeshTestChecks::Count(this->Surface, name); }
};

Result Recover(vtkPolyData* input, double featureAngle = 30.0, const char* region = nullptr)
{
  vtkNew<vtkSurfaceFeatureRecovery> filter;
  vtkNew<RemeshTestChecks::MessageCounter> messages;
  messages->Watch(filter);
  messages->Watch(filter->GetExecutive());
  filter->SetInputData(input);
  filter->SetFeatureAngle(featureAngle);
  filter->SetRegionArrayName(region);
  filter->Update();
  Result result;
  result.Surface = vtkSmartPointer<vtkPolyData>::New();
  result.Surface->DeepCopy(filter->GetOutput(0));
  result.Lines = vtkSmartPointer<vtkPolyData>::New();
  result.Lines->DeepCopy(filter->GetOutput(1));
  result.Errors = messages->Errors;
  result.Warnings = messages->Warnings;
  result.Message = messages->First;
  return result;
}

void ExpectCounts(const Result& result, double lines, double corners, double patches)
{
  EXPECT_EQ(result.Count("NumberOfLines"), lines);
  EXPECT_EQ(result.Count("NumberOfCorners"), corners);
  EXPECT_EQ(result.Count("NumberOfPatches"), patches);
  EXPECT_EQ(RemeshTestChecks::CheckDecomposition(result.Surface, result.Lines), "");
  EXPECT_EQ(result.Errors, 0) << result.Message;
}
}

TEST(SurfaceFeatureRecovery, CubeHasTwelveLinesEightCornersSixPatches)
{
  const auto result = Recover(RemeshTestShapes::Cube());
  ExpectCounts(result, 12, 8, 6);
  EXPECT_EQ(result.Surface->GetNumberOfPoints(), 8);
  EXPECT_EQ(result.Surface->GetNumberOfPolys(), 12);
  EXPECT_EQ(result.Lines->GetNumberOfLines(), 12);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Surface));
}

TEST(SurfaceFeatureRecovery, CappedCylinderHasTwoClosedRimsAndThreePatches)
{
  const auto result = Recover(RemeshTestShapes::CappedCylinder(32));
  ExpectCounts(result, 2, 2, 3);
  EXPECT_EQ(result.Count("ClosedLines"), 2);
}

TEST(SurfaceFeatureRecovery, SphereHasNoLineAndOnePatch)
{
  ExpectCounts(Recover(RemeshTestShapes::Sphere()), 0, 0, 1);
}

TEST(SurfaceFeatureRecovery, OpenSquareHasOneBoundaryLoop)
{
  const auto result = Recover(RemeshTestShapes::OpenSquare(4));
  ExpectCounts(result, 4, 4, 1);
  EXPECT_EQ(result.Count("BoundaryLoops"), 1);
  EXPECT_EQ(result.Count("BoundaryEdges"), 16);
}

TEST(SurfaceFeatureRecovery, ThreeFacesOnOneEdgeMakeANonManifoldLine)
{
  const auto result = Recover(RemeshTestShapes::ThreeFacesOnOneEdge());
  EXPECT_EQ(result.Count("NonManifoldEdges"), 1);
  EXPECT_EQ(result.Count("NumberOfPatches"), 3);
  EXPECT_EQ(RemeshTestChecks::CheckDecomposition(result.Surface, result.Lines), "");
  vtkDataArray* kinds = result.Lines->GetCellData()->GetArray("LineKind");
  ASSERT_NE(kinds, nullptr);
  int nonManifold = 0;
  for (vtkIdType i = 0; i < kinds->GetNumberOfTuples(); ++i)
  {
    nonManifold += kinds->GetTuple1(i) == 3 ? 1 : 0;
  }
  EXPECT_EQ(nonManifold, 1);
}

TEST(SurfaceFeatureRecovery, RegionArrayBordersBecomeLines)
{
  auto input = RemeshTestShapes::OpenSquare(4); // 16 quads, row-major
  vtkNew<vtkIntArray> labels;
  labels->SetName("Region");
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    labels->InsertNextValue(c % 4 < 2 ? 7 : 9);
  }
  input->GetCellData()->AddArray(labels);
  const auto result = Recover(input, 30.0, "Region");
  EXPECT_EQ(result.Count("RegionEdges"), 4);
  EXPECT_EQ(result.Count("NumberOfPatches"), 2);
  EXPECT_EQ(RemeshTestChecks::CheckDecomposition(result.Surface, result.Lines), "");
  // The labels are carried to the output cells.
  vtkDataArray* carried = result.Surface->GetCellData()->GetArray("Region");
  ASSERT_NE(carried, nullptr);
  vtkDataArray* patches = result.Surface->GetCellData()->GetArray("PatchId");
  for (vtkIdType c = 0; c < result.Surface->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(carried->GetTuple1(c) == 7, patches->GetTuple1(c) == patches->GetTuple1(0));
  }
}

TEST(SurfaceFeatureRecovery, MissingRegionArrayIsAnError)
{
  const auto result = Recover(RemeshTestShapes::Cube(), 30.0, "NoSuchArray");
  EXPECT_GE(result.Errors, 1);
  EXPECT_NE(result.Message.find("NoSuchArray"), std::string::npos);
  EXPECT_EQ(result.Surface->GetNumberOfCells(), 0);
}

TEST(SurfaceFeatureRecovery, SameCountsAfterRotationAndScaling)
{
  for (auto shape : { RemeshTestShapes::Cube(),
         RemeshTestShapes::CappedCylinder(32),
         RemeshTestShapes::LShape(),
         RemeshTestShapes::Torus() })
  {
    const auto reference = Recover(shape);
    for (double scale : { 1e-6, 1e6 })
    {
      const auto result = Recover(RemeshTestShapes::RotatedAndScaled(shape, scale));
      for (const char* name : { "NumberOfLines",
             "NumberOfCorners",
             "NumberOfPatches",
             "HostPoints",
             "HostTriangles",
             "RidgeEdges",
             "BoundaryLoops" })
      {
        EXPECT_EQ(result.Count(name), reference.Count(name)) << name << " at scale " << scale;
      }
    }
  }
}

TEST(SurfaceFeatureRecovery, SameResultWithOneAndAllThreads)
{
  auto input = RemeshTestShapes::Sphere(200, 100);
  vtkSMPTools::Initialize(1);
  const auto one = Recover(input, 10.0);
  vtkSMPTools::Initialize(0);
  const auto all = Recover(input, 10.0);
  ASSERT_EQ(one.Surface->GetNumberOfCells(), all.Surface->GetNumberOfCells());
  for (const char* name : { "NumberOfLines", "NumberOfCorners", "NumberOfPatches" })
  {
    EXPECT_EQ(one.Count(name), all.Count(name)) << name;
  }
  vtkDataArray* a = one.Surface->GetCellData()->GetArray("PatchId");
  vtkDataArray* b = all.Surface->GetCellData()->GetArray("PatchId");
  for (vtkIdType c = 0; c < a->GetNumberOfTuples(); ++c)
  {
    ASSERT_EQ(a->GetTuple1(c), b->GetTuple1(c)) << "cell " << c;
  }
}

TEST(SurfaceFeatureRecovery, EmptyInputGivesEmptyOutputWithoutMessages)
{
  vtkNew<vtkPolyData> empty;
  const auto result = Recover(empty);
  EXPECT_EQ(result.Surface->GetNumberOfCells(), 0);
  EXPECT_EQ(result.Errors + result.Warnings, 0);
}

TEST(SurfaceFeatureRecovery, OnlyDegenerateFacesIsAnError)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  points->InsertNextPoint(2, 0, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType collinear[3] = { 0, 1, 2 };
  polys->InsertNextCell(3, collinear);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(polys);
  const auto result = Recover(input);
  EXPECT_GE(result.Errors, 1);
  EXPECT_NE(result.Message.find("degenerate"), std::string::npos) << result.Message;
  EXPECT_EQ(result.Surface->GetNumberOfCells(), 0);
}

TEST(SurfaceFeatureRecovery, VerticesAndLinesArePutAsideWithAWarning)
{
  auto input = RemeshTestShapes::TriangulatedCube();
  vtkNew<vtkCellArray> lines;
  const vtkIdType segment[2] = { 0, 6 };
  lines->InsertNextCell(2, segment);
  input->SetLines(lines);
  const auto result = Recover(input);
  EXPECT_EQ(result.Warnings, 1);
  EXPECT_EQ(result.Count("SkippedLines"), 1);
  EXPECT_EQ(result.Count("NumberOfPatches"), 6);
  // Cell data maps to the right input cells although the line comes first.
  vtkDataArray* inputCell = result.Surface->GetCellData()->GetArray("InputCellId");
  ASSERT_NE(inputCell, nullptr);
  EXPECT_EQ(inputCell->GetTuple1(0), 1);
}

TEST(SurfaceFeatureRecovery, CarriesPointAndCellDataOver)
{
  auto input = RemeshTestShapes::Cube();
  vtkNew<vtkDoubleArray> height;
  height->SetName("Height");
  for (vtkIdType p = 0; p < input->GetNumberOfPoints(); ++p)
  {
    height->InsertNextValue(input->GetPoint(p)[2]);
  }
  input->GetPointData()->AddArray(height);
  const auto result = Recover(input);
  vtkDataArray* carried = result.Surface->GetPointData()->GetArray("Height");
  ASSERT_NE(carried, nullptr);
  for (vtkIdType p = 0; p < result.Surface->GetNumberOfPoints(); ++p)
  {
    EXPECT_DOUBLE_EQ(carried->GetTuple1(p), result.Surface->GetPoint(p)[2]);
  }
  EXPECT_NE(result.Surface->GetPointData()->GetArray("Corner"), nullptr);
}

TEST(SurfaceFeatureRecovery, NonFinitePointsAreDroppedWithAWarningThatCountsThem)
{
  auto input = RemeshTestShapes::Sphere();
  input->GetPoints()->SetPoint(3, std::numeric_limits<double>::infinity(), 0, 0);
  const auto result = Recover(input);
  EXPECT_EQ(result.Warnings, 1);
  EXPECT_NE(result.Message.find("1 input point"), std::string::npos) << result.Message;
  EXPECT_EQ(result.Count("NonFinitePoints"), 1);
  EXPECT_GT(result.Surface->GetNumberOfCells(), 0);
}

TEST(SurfaceFeatureRecovery, UserFeatureEdgesFromTheSecondInput)
{
  auto input = RemeshTestShapes::OpenSquare(2); // points on a 3 x 3 grid
  vtkNew<vtkPolyData> user;
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, -0.5, 0);
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(0, 0.5, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType polyline[3] = { 0, 1, 2 };
  lines->InsertNextCell(3, polyline);
  user->SetPoints(points);
  user->SetLines(lines);
  vtkNew<vtkSurfaceFeatureRecovery> filter;
  filter->SetInputData(input);
  filter->SetFeatureEdgesData(user);
  filter->Update();
  EXPECT_EQ(RemeshTestChecks::Count(filter->GetOutput(), "UserEdges"), 2);
  EXPECT_EQ(RemeshTestChecks::Count(filter->GetOutput(), "NumberOfPatches"), 2);
}

TEST(SurfaceFeatureRecovery, AbortLeavesTheOutputEmpty)
{
  vtkNew<vtkSurfaceFeatureRecovery> filter;
  filter->SetInputData(RemeshTestShapes::Sphere());
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(filter.Get());
  abort->SetCallback([](vtkObject*, unsigned long, void* client, void*)
    { static_cast<vtkSurfaceFeatureRecovery*>(client)->SetAbortExecute(1); });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
}

TEST(SurfaceFeatureRecovery, ParametersRoundTripAndArePrinted)
{
  vtkNew<vtkSurfaceFeatureRecovery> filter;
  EXPECT_EQ(filter->GetFeatureAngle(), 30.0);
  EXPECT_EQ(filter->GetCornerAngle(), 45.0);
  filter->SetFeatureAngle(400.0); // clamped
  EXPECT_EQ(filter->GetFeatureAngle(), 180.0);
  filter->SetCornerAngle(-3.0);
  EXPECT_EQ(filter->GetCornerAngle(), 0.0);
  filter->SetRelativeMergeTolerance(1e-5);
  EXPECT_EQ(filter->GetRelativeMergeTolerance(), 1e-5);
  filter->DetectRidgesOff();
  EXPECT_FALSE(filter->GetDetectRidges());
  filter->MergePointsOff();
  EXPECT_FALSE(filter->GetMergePoints());
  filter->RepairOrientationOff();
  EXPECT_FALSE(filter->GetRepairOrientation());
  filter->SetRegionArrayName("Labels");
  EXPECT_STREQ(filter->GetRegionArrayName(), "Labels");
  std::ostringstream text;
  filter->Print(text);
  for (const char* name : { "FeatureAngle",
         "CornerAngle",
         "DetectRidges",
         "MergePoints",
         "RelativeMergeTolerance",
         "RepairOrientation",
         "RegionArrayName" })
  {
    EXPECT_NE(text.str().find(name), std::string::npos) << name;
  }
}
