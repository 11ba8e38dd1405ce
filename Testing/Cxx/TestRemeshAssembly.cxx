// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshAssembly.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
// A flat fan round a corner point at the origin: points on the unit circle
// at the given angles (degrees), one triangle between each two in turn and
// between the last and the first.
vtkRemeshMeshPoints Fan(const std::vector<double>& degrees, std::vector<vtkIdType>& triangles)
{
  vtkRemeshMeshPoints points;
  const double bary[3] = { 1, 0, 0 };
  const double origin[3] = { 0, 0, 0 };
  points.Add(origin, 0, bary, vtkRemeshPointKind::Corner, 0);
  for (double angle : degrees)
  {
    const double x[3] = { std::cos(angle * M_PI / 180.0), std::sin(angle * M_PI / 180.0), 0.0 };
    points.Add(x, 0, bary, vtkRemeshPointKind::Interior, 0);
  }
  const vtkIdType n = static_cast<vtkIdType>(degrees.size());
  for (vtkIdType i = 0; i < n; ++i)
  {
    triangles.insert(triangles.end(), { 0, 1 + i, 1 + (i + 1) % n });
  }
  return points;
}
} // namespace

TEST(RemeshAssembly, OnlyANarrowSectorOfACornerForcesItsAngles)
{
  // Lines leave the corner towards the points at 0 and 15 degrees: the
  // sector between them (one triangle of 15 degrees there) cannot have
  // larger angles; the other sector (345 degrees, four more triangles, the
  // last of them 15 degrees wide too) can, so only the first is forced.
  std::vector<vtkIdType> triangles;
  const vtkRemeshMeshPoints points = Fan({ 0.0, 15.0, 120.0, 240.0, 345.0 }, triangles);
  vtkRemeshLinePoints lines;
  lines.Points = { { 0, 1 }, { 0, 2 } };
  const std::vector<char> forced =
    vtkRemeshAssembly::InNarrowCornerSector(points, triangles, lines, 25.0);
  ASSERT_EQ(forced.size(), 5u);
  EXPECT_EQ(forced, (std::vector<char>{ 1, 0, 0, 0, 0 }));

  const vtkRemeshAssembly::Quality quality =
    vtkRemeshAssembly::Measure(points, triangles, 1.0, &forced);
  EXPECT_NEAR(quality.MinimumAngle, 15.0, 1e-9);
  EXPECT_NEAR(quality.MinimumAngleUnforced, 15.0, 1e-9); // the 345-to-0 triangle
  EXPECT_EQ(quality.SmallAngleTriangles, 2);
  EXPECT_EQ(quality.SmallAngleTrianglesAtCorners, 2);
  EXPECT_EQ(quality.SmallAngleTrianglesForced, 1);

  // A line towards the point at 345 degrees too: that 15 degree sector is
  // forced as well, and the unforced triangles' smallest angle is 30 (the
  // isosceles one of 120 degrees at the corner).
  lines.Points.push_back({ 0, 5 });
  const std::vector<char> both =
    vtkRemeshAssembly::InNarrowCornerSector(points, triangles, lines, 25.0);
  EXPECT_EQ(both, (std::vector<char>{ 1, 0, 0, 0, 1 }));
  const vtkRemeshAssembly::Quality again =
    vtkRemeshAssembly::Measure(points, triangles, 1.0, &both);
  EXPECT_NEAR(again.MinimumAngleUnforced, 30.0, 1e-9);
  EXPECT_EQ(again.SmallAngleTrianglesForced, 2);

  // Without the flags no triangle is forced.
  const vtkRemeshAssembly::Quality plain = vtkRemeshAssembly::Measure(points, triangles, 1.0);
  EXPECT_NEAR(plain.MinimumAngleUnforced, plain.MinimumAngle, 1e-12);
}
