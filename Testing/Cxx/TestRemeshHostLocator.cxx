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
