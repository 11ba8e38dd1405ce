// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshMoveGuard.h"
#include "vtkRemeshTypes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace
{
// Two 6 x 6 triangulated unit squares, at z = 0 and z = 0.1, each point on
// host face 0; and a triangle standing through both (an intersection that
// no move makes).
void TwoSheets(vtkRemeshMeshPoints& points, std::vector<vtkIdType>& triangles)
{
  const int n = 6;
  const double bary[3] = { 1, 0, 0 };
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    const vtkIdType first = points.GetNumberOfPoints();
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const double x[3] = { static_cast<double>(i) / n, static_cast<double>(j) / n, 0.1 * sheet };
        points.Add(x, 0, bary, vtkRemeshPointKind::Interior, sheet);
      }
    }
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType a = first + j * (n + 1) + i;
        triangles.insert(triangles.end(), { a, a + 1, a + n + 2, a, a + n + 2, a + n + 1 });
      }
    }
  }
  const double post[3][3] = { { 0.9, 0.9, -0.2 }, { 0.95, 0.9, -0.2 }, { 0.92, 0.9, 0.3 } };
  const vtkIdType first = points.GetNumberOfPoints();
  for (const auto& x : post)
  {
    points.Add(x, 0, bary, vtkRemeshPointKind::Interior, 2);
  }
  triangles.insert(triangles.end(), { first, first + 1, first + 2 });
}
}

TEST(RemeshMoveGuard, PutsBackOnlyTheMovesThatMadeTrianglesIntersect)
{
  vtkRemeshMeshPoints points;
  std::vector<vtkIdType> triangles;
  TwoSheets(points, triangles);
  const vtkRemeshMeshPoints before = points;
  std::vector<char> moved(static_cast<std::size_t>(points.GetNumberOfPoints()), 0);
  // An inner point of the lower sheet pushed through the upper one, with a
  // new host face; another slid a little in its plane.
  const vtkIdType through = 3 * 7 + 3, slid = 1 * 7 + 1;
  points.X[3 * through + 2] = 0.2;
  points.HostFace[through] = 5;
  points.Bary[3 * through] = 0.5;
  points.X[3 * slid] += 0.03;
  moved[through] = moved[slid] = 1;

  // The caller puts back what it keeps with a point (as the remesher does).
  std::vector<vtkIdType> putBack;
  auto restore = [&](vtkIdType p)
  {
    putBack.push_back(p);
    points.HostFace[p] = before.HostFace[p];
    std::copy(
      before.Bary.begin() + 3 * p, before.Bary.begin() + 3 * p + 3, points.Bary.begin() + 3 * p);
  };
  const vtkRemeshMoveGuard::Counts counts =
    vtkRemeshMoveGuard().Execute(before.X, triangles, moved, points.X, restore);
  EXPECT_GT(counts.Pairs, 0);
  EXPECT_EQ(counts.Restored, 1);
  EXPECT_EQ(putBack, std::vector<vtkIdType>{ through });
  EXPECT_EQ(moved[through], 0);
  EXPECT_EQ(points.X[3 * through + 2], 0.0);
  EXPECT_EQ(points.HostFace[through], 0);
  EXPECT_EQ(points.Bary[3 * through], 1.0);
  EXPECT_EQ(moved[slid], 1);
  EXPECT_DOUBLE_EQ(points.X[3 * slid], 1.0 / 6.0 + 0.03);

  // Nothing moved: nothing to do, the standing triangle's crossings stay.
  std::vector<char> none(moved.size(), 0);
  const vtkRemeshMoveGuard::Counts idle =
    vtkRemeshMoveGuard().Execute(before.X, triangles, none, points.X, restore);
  EXPECT_EQ(idle.Pairs, 0);
  EXPECT_EQ(idle.Restored, 0);
  EXPECT_EQ(putBack.size(), 1u);
}
