// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "vtkRemeshHostPreparation.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

TEST(RemeshHostPreparation, MergesTheTwentyFourPointsOfACubeIntoEight)
{
  const auto prepared = vtkRemeshHostPreparation().Execute(RemeshTestShapes::Cube());
  ASSERT_TRUE(prepared.Status.Ok) << prepared.Status.Message;
  EXPECT_EQ(prepared.GetNumberOfPoints(), 8);
  EXPECT_EQ(prepared.Counts.MergedPoints, 16);
  EXPECT_EQ(prepared.GetNumberOfFaces(), 12);
  EXPECT_EQ(prepared.Counts.TriangulatedPolygons, 6);
}

TEST(RemeshHostPreparation, MapsEveryFaceBackToItsInputCell)
{
  const auto prepared = vtkRemeshHostPreparation().Execute(RemeshTestShapes::Cube());
  ASSERT_EQ(prepared.FaceToInputCell.size(), 12u);
  for (std::size_t f = 0; f < 12; ++f)
  {
    EXPECT_EQ(prepared.FaceToInputCell[f], static_cast<vtkIdType>(f / 2));
  }
}

TEST(RemeshHostPreparation, SplitsQuadsAlongTheShorterDiagonal)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(4, 0, 0);
  points->InsertNextPoint(5, 1, 0);
  points->InsertNextPoint(1, 1, 0);
  vtkNew<vtkCellArray> polys;
  const vtkIdType quad[4] = { 0, 1, 2, 3 };
  polys->InsertNextCell(4, quad);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetPolys(polys);
  const auto prepared = vtkRemeshHostPreparation().Execute(input);
  ASSERT_EQ(prepared.GetNumberOfFaces(), 2);
  // Diagonal 1-3 (length ~3.2) is shorter than 0-2 (~5.1): both faces use 1 and 3.
  for (int f = 0; f < 2; ++f)
  {
    int uses = 0;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType id = prepared.PointToInputPoint[prepared.Triangles[3 * f + k]];
      uses += (id == 1 || id == 3) ? 1 : 0;
    }
    EXPECT_EQ(uses, 2);
  }
}

TEST(RemeshHostPreparation, DropsDegenerateAndDuplicateFaces)
{
  auto input = RemeshTestShapes::TriangulatedCube();
  const vtkIdType duplicate[3] = { 2, 0, 1 }; // same vertices as face 0
  const vtkIdType repeated[3] = { 0, 0, 1 };  // repeated vertex
  input->GetPolys()->InsertNextCell(3, duplicate);
  input->GetPolys()->InsertNextCell(3, repeated);
  const vtkIdType middle = input->GetPoints()->InsertNextPoint(0.5, 0, 0);
  const vtkIdType collinear[3] = { 0, middle, 1 }; // zero area
  input->GetPolys()->InsertNextCell(3, collinear);
  const auto prepared = vtkRemeshHostPreparation().Execute(input);
  EXPECT_EQ(prepared.GetNumberOfFaces(), 12);
  EXPECT_EQ(prepared.Counts.DuplicateFaces, 1);
  EXPECT_EQ(prepared.Counts.DegenerateFaces, 2);
  EXPECT_EQ(prepared.GetNumberOfPoints(), 8); // the unused middle point is dropped
}

TEST(RemeshHostPreparation, DropsFacesThatUseNonFinitePoints)
{
  auto input = RemeshTestShapes::TriangulatedCube();
  input->GetPoints()->SetPoint(7, std::numeric_limits<double>::quiet_NaN(), 1, 1);
  const auto prepared = vtkRemeshHostPreparation().Execute(input);
  ASSERT_TRUE(prepared.Status.Ok);
  EXPECT_EQ(prepared.Counts.NonFinitePoints, 1);
  EXPECT_EQ(prepared.Counts.NonFiniteFaces, 4); // point 7 is on four faces
  EXPECT_EQ(prepared.GetNumberOfFaces(), 8);
  for (double x : prepared.Points)
  {
    EXPECT_TRUE(std::isfinite(x));
  }
}

TEST(RemeshHostPreparation, UnrollsTriangleStripsWithAlternatingWinding)
{
  vtkNew<vtkPoints> points;
  for (int i = 0; i < 6; ++i)
  {
    points->InsertNextPoint(i / 2, i % 2, 0);
  }
  vtkNew<vtkCellArray> strips;
  const vtkIdType strip[6] = { 0, 1, 2, 3, 4, 5 };
  strips->InsertNextCell(6, strip);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetStrips(strips);
  const auto prepared = vtkRemeshHostPreparation().Execute(input);
  ASSERT_EQ(prepared.GetNumberOfFaces(), 4);
  EXPECT_EQ(prepared.Counts.TriangulatedStrips, 1);
  // All four triangles face the same way (+z or all -z).
  double first = 0;
  for (int f = 0; f < 4; ++f)
  {
    const double* a = &prepared.Points[3 * prepared.Triangles[3 * f]];
    const double* b = &prepared.Points[3 * prepared.Triangles[3 * f + 1]];
    const double* c = &prepared.Points[3 * prepared.Triangles[3 * f + 2]];
    const double z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    first = f == 0 ? z : first;
    EXPECT_GT(z * first, 0.0);
  }
}

TEST(RemeshHostPreparation, AnInputWithoutFacesIsAnError)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  vtkNew<vtkCellArray> lines;
  const vtkIdType line[2] = { 0, 1 };
  lines->InsertNextCell(2, line);
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetLines(lines);
  const auto prepared = vtkRemeshHostPreparation().Execute(input);
  EXPECT_FALSE(prepared.Status.Ok);
  EXPECT_NE(prepared.Status.Message.find("no polygons"), std::string::npos);
  EXPECT_EQ(prepared.Counts.SkippedLines, 1);
}

TEST(RemeshHostPreparation, MergeToleranceIsRelativeToTheBoundingBox)
{
  for (double scale : { 1e-6, 1.0, 1e6 })
  {
    auto input = RemeshTestShapes::RotatedAndScaled(RemeshTestShapes::Cube(), scale);
    // Nudge one copy of a corner by 1e-8 of the size: still merged.
    double p[3];
    input->GetPoint(0, p);
    p[0] += 1e-8 * scale;
    input->GetPoints()->SetPoint(0, p);
    const auto prepared = vtkRemeshHostPreparation().Execute(input);
    EXPECT_EQ(prepared.GetNumberOfPoints(), 8) << "scale " << scale;
    EXPECT_EQ(prepared.GetNumberOfFaces(), 12) << "scale " << scale;
  }
}

TEST(RemeshHostPreparation, ZeroToleranceMergesOnlyExactlyCoincidentPoints)
{
  auto input = RemeshTestShapes::Cube();
  double p[3];
  input->GetPoint(0, p);
  p[0] += 1e-6; // vtkCubeSource has float points: a smaller nudge would vanish
  input->GetPoints()->SetPoint(0, p);
  vtkRemeshHostPreparation preparation;
  preparation.RelativeMergeTolerance = 0.0;
  EXPECT_EQ(preparation.Execute(input).GetNumberOfPoints(), 9);
  preparation.RelativeMergeTolerance = -1.0; // no merging at all
  EXPECT_EQ(preparation.Execute(input).GetNumberOfPoints(), 24);
}
