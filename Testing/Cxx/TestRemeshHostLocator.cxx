// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshHostSurface.h"

#include <gtest/gtest.h>

#include <cmath>

TEST(RemeshHostLocator, EachSideOfAnInternalLineHasItsOwnNormal)
{
  // A wedge of two faces of one patch on the edge A-B (a thin part's sharp
  // edge that is an internal line): upper face (A, B, U), lower (B, A, L).
  std::vector<double> points = { 0, 0, 0, 0, 1, 0, -1, 0.5, 0.2, -1, 0.5, -0.2 };
  std::vector<vtkIdType> triangles = { 0, 1, 2, 1, 0, 3 };
  vtkRemeshHostSurface::Options options;
  options.RepairOrientation = false;
  const vtkRemeshHostSurface host = vtkRemeshHostSurface::Build(
    std::move(points), std::move(triangles), { { -1, 0, 0, 1, -0.2, 0.2 } }, options);
  vtkRemeshPatches patches;
  patches.FacePatch = { 0, 0 };
  patches.NumberOfPatches = 1;
  patches.PatchFaces.Offsets = { 0, 2 };
  patches.PatchFaces.Values = { 0, 1 };
  std::vector<vtkIdType> edgeLine(host.GetNumberOfEdges(), -1);
  edgeLine[host.FindEdge(0, 1)] = 0;
  const double atA[3] = { 1, 0, 0 };
  double normal[3];

  // Without the lines: one normal at A for both faces, along the wedge's
  // bisector (+x), square to both faces' own.
  vtkRemeshHostLocator blind(host, patches, 0);
  blind.Normal(0, atA, normal);
  EXPECT_NEAR(normal[0], 1.0, 1e-9);

  // With them: each face's own side.
  vtkRemeshHostLocator locator(host, patches, 0);
  locator.EdgeLine = &edgeLine;
  for (vtkIdType face : { 0, 1 })
  {
    locator.Normal(face, atA, normal);
    const double* own = host.GetFaceNormal(face);
    EXPECT_NEAR(normal[0] * own[0] + normal[1] * own[1] + normal[2] * own[2], 1.0, 1e-9)
      << "face " << face;
  }
}

TEST(RemeshHostLocator, APointAlongAnotherPatchIsToldFromOneAlongItsOwn)
{
  // A thin wall's side (patch 0, the plane y = 0 for z in [0, 1]) meets the
  // strip along its top (patch 1, the plane z = 1 for y in [0, 0.1]) at the
  // edge z = 1, y = 0. A point just above the strip projects onto the wall's
  // top edge but lies along the strip: the wall's locator says so. A point
  // in front of the wall projects inside it; one beside the wall, off its
  // edge but far from the strip, is no nearer the strip than the wall.
  std::vector<double> points = {
    0, 0, 0, // 0
    1, 0, 0, // 1
    1, 0, 1, // 2
    0, 0, 1, // 3
    1, 0.1, 1, // 4
    0, 0.1, 1, // 5
  };
  // Wall faces toward -y, strip toward +z.
  std::vector<vtkIdType> triangles = { 0, 1, 2, 0, 2, 3, 3, 2, 4, 3, 4, 5 };
  vtkRemeshHostSurface::Options options;
  options.RepairOrientation = false;
  const vtkRemeshHostSurface host = vtkRemeshHostSurface::Build(
    std::move(points), std::move(triangles), { { 0, 1, 0, 0.1, 0, 1 } }, options);
  vtkRemeshPatches patches;
  patches.FacePatch = { 0, 0, 1, 1 };
  patches.NumberOfPatches = 2;
  patches.PatchFaces.Offsets = { 0, 2, 4 };
  patches.PatchFaces.Values = { 0, 1, 2, 3 };
  vtkRemeshHostLocator wall(host, patches, 0);

  const double onStrip[3] = { 0.5, 0.05, 1.001 };
  const vtkRemeshHostPoint a = wall.Project(onStrip, -1);
  ASSERT_GE(a.Face, 0);
  EXPECT_NEAR(a.X[2], 1.0, 1e-12); // on the wall's top edge
  EXPECT_TRUE(wall.NearerOtherPatch(onStrip, a));

  const double inFront[3] = { 0.5, -0.05, 0.5 };
  const vtkRemeshHostPoint b = wall.Project(inFront, -1);
  EXPECT_FALSE(wall.NearerOtherPatch(inFront, b));

  const double beside[3] = { 0.5, -0.05, 1.02 }; // off the top, on the wall's side
  const vtkRemeshHostPoint c = wall.Project(beside, -1);
  ASSERT_GE(c.Face, 0);
  EXPECT_FALSE(wall.NearerOtherPatch(beside, c));

  // The strip's own locator: the point above it is along its own patch.
  vtkRemeshHostLocator strip(host, patches, 1);
  const vtkRemeshHostPoint d = strip.Project(onStrip, -1);
  EXPECT_FALSE(strip.NearerOtherPatch(onStrip, d));
}
