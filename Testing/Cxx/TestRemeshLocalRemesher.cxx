// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestChecks.h"
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"
#include "vtkDiscreteSurfaceRemesher.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshVector.h"

#include "vtkNew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace
{
using Vec = vtkRemeshVector;
using Meshed = RemeshTestLocal::LocalMesh;
using RemeshTestLocal::MeshLocally;

Vec PointOf(const Meshed& meshed, vtkIdType id)
{
  return Vec(meshed.Points.GetPoint(id));
}

// Checks every stated property of a local mesh with target size h.
void ExpectGoodLocalMesh(const Meshed& meshed, double h, double band, double smallestAngle)
{
  ASSERT_TRUE(meshed.Problem.empty()) << meshed.Problem;
  ASSERT_FALSE(meshed.Triangles.empty());
  const auto& host = meshed.Stages.Host;
  // Every point where its host face and barycentric coordinates say.
  for (vtkIdType p = 0; p < meshed.Points.GetNumberOfPoints(); ++p)
  {
    const vtkIdType* corners = host.Triangles.data() + 3 * meshed.Points.HostFace[p];
    Vec x(0, 0, 0);
    for (int k = 0; k < 3; ++k)
    {
      x = x + Vec(host.GetPoint(corners[k])) * meshed.Points.Bary[3 * p + k];
    }
    EXPECT_LT((x - PointOf(meshed, p)).Norm(), 1e-9 * h) << "point " << p;
  }
  // Edge lengths, smallest angle, and no triangle facing away from the host.
  std::unordered_set<std::uint64_t> seen;
  std::size_t inBand = 0;
  double smallest = 180.0;
  for (std::size_t t = 0; t < meshed.Triangles.size() / 3; ++t)
  {
    const vtkIdType* ids = meshed.Triangles.data() + 3 * t;
    const Vec corners[3] = { PointOf(meshed, ids[0]), PointOf(meshed, ids[1]),
      PointOf(meshed, ids[2]) };
    for (int k = 0; k < 3; ++k)
    {
      const Vec u = corners[(k + 1) % 3] - corners[k], w = corners[(k + 2) % 3] - corners[k];
      smallest = std::min(smallest, std::atan2(u.Cross(w).Norm(), u.Dot(w)) * 180.0 / M_PI);
      const vtkIdType a = std::min(ids[k], ids[(k + 1) % 3]), b = std::max(ids[k], ids[(k + 1) % 3]);
      if (seen.insert((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint64_t>(b)).second)
      {
        const double length = u.Norm();
        inBand += length >= h / std::sqrt(2.0) && length <= h * std::sqrt(2.0) ? 1 : 0;
      }
    }
    const Vec centroid = (corners[0] + corners[1] + corners[2]) * (1.0 / 3.0);
    auto& locator = *meshed.Locators[meshed.TrianglePatch[t]];
    const vtkRemeshHostPoint under = locator.Project(&centroid.x, -1);
    const Vec normal = (corners[1] - corners[0]).Cross(corners[2] - corners[0]);
    EXPECT_GT(normal.Dot(Vec(locator.FaceNormal(under.Face))), 0.0) << "triangle " << t;
  }
  EXPECT_GE(static_cast<double>(inBand) / static_cast<double>(seen.size()), band);
  EXPECT_GE(smallest, smallestAngle);
}
}

TEST(RemeshLocalRemesher, MeshesEveryPatchOfCoarseShapesOntoTheHost)
{
  // Patches of a capped cylinder (side, two caps) and a sphere: boundary
  // exactly the discretised lines, topology of the patch, size in band.
  ExpectGoodLocalMesh(*MeshLocally(RemeshTestShapes::CappedCylinder(16), 0.08), 0.08, 0.93, 25.0);
  ExpectGoodLocalMesh(*MeshLocally(RemeshTestShapes::Sphere(16, 8), 0.1), 0.1, 0.93, 25.0);
}

TEST(RemeshLocalRemesher, RemeshesATubeOfEndToEndSlivers)
{
  // Every host face spans the whole tube: nothing of the host's shape can
  // be kept, all of it must be split, swapped and smoothed away.
  ExpectGoodLocalMesh(*MeshLocally(RemeshTestShapes::SliverTube(24, 8.0), 0.3), 0.3, 0.93, 25.0);
}

TEST(DiscreteSurfaceRemesher, SliverTubeGivesAValidMesh)
{
  vtkSmartPointer<vtkPolyData> tube = RemeshTestShapes::SliverTube(24, 8.0);
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(tube);
  remesher->SetTargetEdgeLength(0.3);
  const RemeshTestChecks::Run result = RemeshTestChecks::Update(remesher);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  ASSERT_GT(result.Mesh->GetNumberOfCells(), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  // Two rims of length 2 pi, kept as boundary edges of about h.
  const vtkIdType rims = RemeshTestChecks::CountBoundaryEdges(result.Mesh);
  EXPECT_GE(rims, 2 * 18);
  EXPECT_LE(rims, 2 * 26);
  EXPECT_GE(RemeshTestChecks::Count(result.Mesh, "EdgesInBand"), 0.85);
}
