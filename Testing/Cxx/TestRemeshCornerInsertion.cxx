// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshCornerInsertion.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

namespace
{
// The unit square as two triangles (0, 1, 2), (0, 2, 3) with its diagonal
// 0-2, an interior point 4 that a triangle may use, and corners to insert:
// 5 inside triangle (0, 1, 2), 6 on the diagonal, 7 at point 4's place.
vtkRemeshMeshPoints Square()
{
  vtkRemeshMeshPoints points;
  const double bary[3] = { 1, 0, 0 };
  const double x[][3] = { { 0, 0, 0 },
    { 1, 0, 0 },
    { 1, 1, 0 },
    { 0, 1, 0 },
    { 0.25, 0.6, 0 },
    { 0.7, 0.2, 0 },
    { 0.5, 0.5, 0 },
    { 0.25, 0.6, 0 } };
  for (int p = 0; p < 8; ++p)
  {
    const auto kind = p < 4 ? vtkRemeshPointKind::Line
                            : (p == 4 ? vtkRemeshPointKind::Interior : vtkRemeshPointKind::Corner);
    points.Add(x[p], 0, bary, kind, 0);
  }
  return points;
}

// Every triangle counter-clockwise seen from +z, and V - E + F.
void ExpectOrientedDisk(const vtkRemeshMeshPoints& points, const std::vector<vtkIdType>& triangles)
{
  std::set<vtkIdType> vertices;
  std::set<std::pair<vtkIdType, vtkIdType>> edges;
  for (std::size_t t = 0; t < triangles.size() / 3; ++t)
  {
    const double* a = points.GetPoint(triangles[3 * t]);
    const double* b = points.GetPoint(triangles[3 * t + 1]);
    const double* c = points.GetPoint(triangles[3 * t + 2]);
    const double z = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    EXPECT_GT(z, 1e-6) << "triangle " << t;
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType u = triangles[3 * t + k], v = triangles[3 * t + (k + 1) % 3];
      vertices.insert(u);
      edges.insert({ std::min(u, v), std::max(u, v) });
    }
  }
  EXPECT_EQ(static_cast<long>(vertices.size()) - static_cast<long>(edges.size()) +
              static_cast<long>(triangles.size() / 3),
    1);
}
}

TEST(RemeshCornerInsertion, InsideATriangleItSplitsItIntoThree)
{
  const auto points = Square();
  std::vector<vtkIdType> triangles = { 0, 1, 2, 0, 2, 3 };
  EXPECT_EQ(vtkRemeshCornerInsertion::Execute(points, { 5 }, 0, triangles), 1);
  EXPECT_EQ(triangles.size(), 12u);
  ExpectOrientedDisk(points, triangles);
  // Used now: a second call leaves it.
  EXPECT_EQ(vtkRemeshCornerInsertion::Execute(points, { 5 }, 0, triangles), 0);
}

TEST(RemeshCornerInsertion, OnAnEdgeItSplitsBothTriangles)
{
  const auto points = Square();
  std::vector<vtkIdType> triangles = { 0, 1, 2, 0, 2, 3 };
  EXPECT_EQ(vtkRemeshCornerInsertion::Execute(points, { 6 }, 0, triangles), 1);
  EXPECT_EQ(triangles.size(), 12u);
  ExpectOrientedDisk(points, triangles);
}

TEST(RemeshCornerInsertion, AtAnInteriorPointItTakesItsPlaceAndOnlyFromFirstOn)
{
  const auto points = Square();
  // Triangle 0 (before `first`) is not the patch's: it keeps point 4.
  std::vector<vtkIdType> triangles = { 0, 1, 4, 0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4 };
  EXPECT_EQ(vtkRemeshCornerInsertion::Execute(points, { 7 }, 1, triangles), 1);
  EXPECT_EQ(triangles[2], 4);
  for (std::size_t i = 3; i < triangles.size(); ++i)
  {
    EXPECT_NE(triangles[i], 4);
  }
  EXPECT_EQ(std::count(triangles.begin(), triangles.end(), 7), 4);
}
