// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "vtkRemeshStretch.h"

#include "vtkCellData.h"
#include "vtkIntArray.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(RemeshStretch, SqueezeAndUnsqueezeAreInverseAndActAlongTheDirectionOnly)
{
  const double direction[3] = { 1.0, 2.0, 2.0 }; // any length
  const vtkRemeshStretch stretch(4.0, direction);
  ASSERT_TRUE(stretch.Valid);
  ASSERT_TRUE(stretch.Active());
  const double d[3] = { 1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0 };
  // Along d: a quarter; across: unchanged; and back.
  double along[3] = { d[0], d[1], d[2] };
  vtkRemeshStretch::Apply(stretch.Squeeze, along);
  double across[3] = { 2.0 / 3.0, 1.0 / 3.0, -2.0 / 3.0 }; // orthogonal to d
  const double before[3] = { across[0], across[1], across[2] };
  vtkRemeshStretch::Apply(stretch.Squeeze, across);
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_NEAR(along[c], 0.25 * d[c], 1e-15);
    EXPECT_NEAR(across[c], before[c], 1e-15);
  }
  double x[3] = { 0.3, -1.7, 2.9 };
  vtkRemeshStretch::Apply(stretch.Squeeze, x);
  vtkRemeshStretch::Apply(stretch.Unsqueeze, x);
  EXPECT_NEAR(x[0], 0.3, 1e-14);
  EXPECT_NEAR(x[1], -1.7, 1e-14);
  EXPECT_NEAR(x[2], 2.9, 1e-14);
}

TEST(RemeshStretch, NoStretchAtFactorOneAndNoneAlongAZeroDirection)
{
  const double x[3] = { 1.0, 0.0, 0.0 };
  const vtkRemeshStretch none(1.0, x);
  EXPECT_TRUE(none.Valid);
  EXPECT_FALSE(none.Active());
  auto square = RemeshTestShapes::OpenSquare(2);
  EXPECT_EQ(none.Mapped(square, none.Squeeze).Get(), square.Get()); // the input itself
  const double zero[3] = { 0.0, 0.0, 0.0 };
  const vtkRemeshStretch invalid(2.0, zero);
  EXPECT_FALSE(invalid.Valid);
  EXPECT_FALSE(invalid.Active());
}

TEST(RemeshStretch, AMappedSurfaceKeepsItsCellsAndDataInDoublePrecision)
{
  auto square = RemeshTestShapes::OpenSquare(3);
  vtkNew<vtkIntArray> labels;
  labels->SetName("Label");
  labels->SetNumberOfTuples(square->GetNumberOfCells());
  labels->Fill(7);
  square->GetCellData()->AddArray(labels);
  const double x[3] = { 1.0, 0.0, 0.0 };
  const vtkRemeshStretch stretch(2.0, x);
  auto mapped = stretch.Mapped(square, stretch.Squeeze);
  ASSERT_NE(mapped.Get(), square.Get());
  EXPECT_EQ(mapped->GetPoints()->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(mapped->GetNumberOfCells(), square->GetNumberOfCells());
  EXPECT_NE(mapped->GetCellData()->GetArray("Label"), nullptr);
  for (vtkIdType p = 0; p < square->GetNumberOfPoints(); ++p)
  {
    const double* a = square->GetPoint(p);
    const double* b = mapped->GetPoint(p);
    EXPECT_NEAR(b[0], 0.5 * a[0], 1e-7);
    EXPECT_NEAR(b[1], a[1], 1e-7);
  }
  // The input is left as it was.
  EXPECT_NEAR(square->GetBounds()[1], 0.5, 1e-7);
}
