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
