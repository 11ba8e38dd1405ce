// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshSelfIntersection.h"

#include <gtest/gtest.h>

TEST(RemeshSelfIntersection, CrossingTrianglesArePairsAndNeighboursAreNot)
{
  // 0-1-2 in z = 0; 3-4-5 stands through it; 0-1-6 shares an edge with the
  // first at 90 degrees; 1-0-7 folds back onto it (coplanar, same side).
  const std::vector<double> points = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0.2, 0.2, -0.5, 0.2, 0.2, 0.5,
    0.8, 0.8, 0.5, 0, 0, 1, 0.5, 0.3, 0 };
  vtkRemeshSelfIntersection check;
  check.KeepAllPairs = true;
  const auto crossing = check.Execute(points, { 0, 1, 2, 3, 4, 5 });
  EXPECT_EQ(crossing.Pairs, 1);
  ASSERT_EQ(crossing.Examples.size(), 1u);
  EXPECT_EQ(crossing.Examples[0], std::make_pair(vtkIdType(0), vtkIdType(1)));
  EXPECT_EQ(check.Execute(points, { 0, 1, 2, 0, 1, 6 }).Pairs, 0);
  EXPECT_EQ(check.Execute(points, { 0, 1, 2, 1, 0, 7 }).Pairs, 1);
  const auto degenerate = check.Execute(points, { 0, 1, 2, 0, 0, 1 });
  EXPECT_EQ(degenerate.Degenerate, 1);
  EXPECT_EQ(degenerate.Pairs, 0);
}

TEST(RemeshSelfIntersection, SerialGivesTheSamePairsAsTheThreads)
{
  // Two 12 x 12 triangulated sheets, one tilted through the other, and a
  // degenerate triangle: the serial check (run inside a parallel loop) must
  // count and list what the threaded one does.
  std::vector<double> points;
  std::vector<vtkIdType> triangles;
  const int n = 12;
  for (int sheet = 0; sheet < 2; ++sheet)
  {
    const vtkIdType first = static_cast<vtkIdType>(points.size() / 3);
    for (int j = 0; j <= n; ++j)
    {
      for (int i = 0; i <= n; ++i)
      {
        const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
        if (sheet == 0)
        {
          points.insert(points.end(), { u, v, 0.0 });
        }
        else
        {
          points.insert(points.end(), { u, 0.1 + 0.8 * v, -0.4 + 0.8 * v + 0.05 * u });
        }
      }
    }
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const vtkIdType a = first + j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
        triangles.insert(triangles.end(), { a, b, d, a, d, c });
      }
    }
  }
  triangles.insert(triangles.end(), { 0, 0, 1 });
  vtkRemeshSelfIntersection threaded, serial;
  threaded.KeepAllPairs = serial.KeepAllPairs = true;
  serial.Serial = true;
  const auto expected = threaded.Execute(points, triangles);
  const auto got = serial.Execute(points, triangles);
  EXPECT_GT(expected.Pairs, 10);
  EXPECT_EQ(got.Pairs, expected.Pairs);
  EXPECT_EQ(got.Examples, expected.Examples);
  EXPECT_EQ(got.Degenerate, 1);
  EXPECT_EQ(got.GridCells, expected.GridCells);
  EXPECT_EQ(got.CellEntries, expected.CellEntries);
}
