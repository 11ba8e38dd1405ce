// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "vtkRemeshHostPreparation.h"
#include "vtkRemeshHostSurface.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
vtkRemeshHostSurface Build(vtkPolyData* input, bool repair = true)
{
  vtkRemeshHostSurface::Options options;
  options.RepairOrientation = repair;
  return vtkRemeshHostSurface::Build(vtkRemeshHostPreparation().Execute(input), options);
}
}

TEST(RemeshHostSurface, CubeHasEighteenEdgesOfTwoFacesEach)
{
  const auto host = Build(RemeshTestShapes::TriangulatedCube());
  EXPECT_EQ(host.GetNumberOfEdges(), 18);
  for (vtkIdType e = 0; e < host.GetNumberOfEdges(); ++e)
  {
    EXPECT_EQ(host.EdgeFaces.GetRowSize(e), 2);
    EXPECT_LT(host.Edges[e][0], host.Edges[e][1]);
  }
  EXPECT_EQ(host.InconsistentEdges, 0);
  for (vtkIdType f = 0; f < host.GetNumberOfFaces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const auto& ends = host.Edges[host.FaceEdges[3 * f + k]];
      const vtkIdType a = host.Triangles[3 * f + k], b = host.Triangles[3 * f + (k + 1) % 3];
      EXPECT_TRUE((ends[0] == a && ends[1] == b) || (ends[0] == b && ends[1] == a));
    }
  }
}

TEST(RemeshHostSurface, FaceNormalsAreUnitAndAreasSumToTheSurfaceArea)
{
  const auto host = Build(RemeshTestShapes::TriangulatedCube());
  double area = 0;
  for (vtkIdType f = 0; f < host.GetNumberOfFaces(); ++f)
  {
    const double* n = host.GetFaceNormal(f);
    EXPECT_NEAR(n[0] * n[0] + n[1] * n[1] + n[2] * n[2], 1.0, 1e-12);
    area += host.FaceAreas[f];
  }
  EXPECT_NEAR(area, 6.0, 1e-12);
}

TEST(RemeshHostSurface, RepairsAFlippedFace)
{
  auto input = RemeshTestShapes::WithCellReversed(RemeshTestShapes::Sphere(), 5);
  const auto host = Build(input);
  EXPECT_EQ(host.InconsistentEdges, 3);
  EXPECT_EQ(host.ReorientedFaces, 1);
  EXPECT_EQ(host.NonOrientableEdges, 0);
  EXPECT_TRUE(host.FaceFlipped[5]);

  const auto kept = Build(input, false);
  EXPECT_EQ(kept.ReorientedFaces, 0);
  EXPECT_EQ(kept.NonOrientableEdges, 3);
}

TEST(RemeshHostSurface, ThreeFacesOnOneEdge)
{
  const auto host = Build(RemeshTestShapes::ThreeFacesOnOneEdge());
  const vtkIdType edge = host.FindEdge(0, 1);
  ASSERT_GE(edge, 0);
  EXPECT_EQ(host.EdgeFaces.GetRowSize(edge), 3);
  EXPECT_EQ(host.FindEdge(2, 3), -1);
}
