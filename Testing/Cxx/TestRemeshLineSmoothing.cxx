// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"
#include "vtkRemeshLineSmoothing.h"
#include "vtkRemeshVector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
using Vec = vtkRemeshVector;

// Smallest angle (degrees) of the triangles around point p.
double WorstAngleAround(const RemeshTestLocal::LocalMesh& mesh, vtkIdType p)
{
  double worst = 180.0;
  for (std::size_t t = 0; t < mesh.Triangles.size() / 3; ++t)
  {
    const vtkIdType* ids = mesh.Triangles.data() + 3 * t;
    if (ids[0] != p && ids[1] != p && ids[2] != p)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const Vec a(mesh.Points.GetPoint(ids[k]));
      const Vec u = Vec(mesh.Points.GetPoint(ids[(k + 1) % 3])) - a;
      const Vec w = Vec(mesh.Points.GetPoint(ids[(k + 2) % 3])) - a;
      worst = std::min(worst, std::atan2(u.Cross(w).Norm(), u.Dot(w)) * 180.0 / M_PI);
    }
  }
  return worst;
}
}

TEST(RemeshLineSmoothing, ALinePointCrowdingItsNeighbourSlidesBackAlongItsLine)
{
  auto mesh = RemeshTestLocal::MeshLocally(RemeshTestShapes::OpenSquare(4), 0.25);
  ASSERT_TRUE(mesh->Problem.empty()) << mesh->Problem;
  // An inner point of the first line pushed along the line, next to the
  // point before it: the triangles around it become needles.
  const auto& ids = mesh->LinePoints.Points[0];
  ASSERT_GE(ids.size(), 3u);
  const vtkIdType p = ids[1];
  const Vec before(mesh->Points.GetPoint(ids[0])), after(mesh->Points.GetPoint(ids[2]));
  const Vec crowded = before + (after - before) * 0.08;
  auto& locator = *mesh->Locators[0];
  const vtkRemeshHostPoint at = locator.Project(&crowded.x, -1);
  std::copy(at.X, at.X + 3, mesh->Points.X.begin() + 3 * p);
  mesh->Points.HostFace[p] = at.Face;
  std::copy(at.Bary, at.Bary + 3, mesh->Points.Bary.begin() + 3 * p);
  const double worstBefore = WorstAngleAround(*mesh, p);
  ASSERT_LT(worstBefore, 15.0);

  const vtkIdType moves = vtkRemeshLineSmoothing().Execute(mesh->Stages.Host,
    mesh->Stages.Features, mesh->LinePoints, mesh->Triangles, mesh->Points);
  EXPECT_GE(moves, 1);
  EXPECT_GT(WorstAngleAround(*mesh, p), worstBefore + 10.0);
  // Still on its (straight) line, between its neighbours, and where its host
  // face and barycentric coordinates say.
  const Vec x(mesh->Points.GetPoint(p));
  const Vec along = (after - before).Unit();
  EXPECT_LT((x - before - along * (x - before).Dot(along)).Norm(), 1e-12);
  EXPECT_GT((x - before).Dot(along), 0.0);
  EXPECT_LT((x - before).Dot(along), (after - before).Norm());
  const auto& host = mesh->Stages.Host;
  const vtkIdType* corners = host.Triangles.data() + 3 * mesh->Points.HostFace[p];
  Vec y(0, 0, 0);
  for (int k = 0; k < 3; ++k)
  {
    y = y + Vec(host.GetPoint(corners[k])) * mesh->Points.Bary[3 * p + k];
  }
  EXPECT_LT((y - x).Norm(), 1e-12);
}
