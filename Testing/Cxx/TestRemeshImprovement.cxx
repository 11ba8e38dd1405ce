// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestChecks.h"
#include "RemeshTestShapes.h"
#include "RemeshTestStages.h"
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshImprovement.h"
#include "vtkRemeshTypes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
/// A flat lattice of equilateral triangles, n x n points, one patch.
struct Lattice
{
  explicit Lattice(int n)
    : N(n)
  {
    const double bary[3] = { 1, 0, 0 };
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x[3] = { i + 0.5 * j, 0.5 * std::sqrt(3.0) * j, 0.0 };
        this->Points.Add(x, 0, bary, vtkRemeshPointKind::Interior, 0);
      }
    }
    for (int j = 0; j + 1 < n; ++j)
    {
      for (int i = 0; i + 1 < n; ++i)
      {
        this->Triangles.insert(this->Triangles.end(), { Id(i, j), Id(i + 1, j), Id(i, j + 1) });
        this->Triangles.insert(
          this->Triangles.end(), { Id(i + 1, j), Id(i + 1, j + 1), Id(i, j + 1) });
      }
    }
    this->Patch.assign(this->Triangles.size() / 3, 0);
  }
  vtkIdType Id(int i, int j) const { return static_cast<vtkIdType>(j) * this->N + i; }
  std::vector<int> Valences() const
  {
    std::vector<int> valence(static_cast<std::size_t>(this->N) * this->N, 0);
    for (vtkIdType id : this->Triangles)
    {
      ++valence[id];
    }
    return valence;
  }
  int N;
  vtkRemeshMeshPoints Points;
  std::vector<vtkIdType> Triangles;
  std::vector<vtkIdType> Patch;
};
} // namespace

TEST(RemeshImprovement, AValenceSwapUndoesAFlippedEdgeOfARegularLattice)
{
  // The middle cell's short diagonal (i+1, j) - (i, j+1) turned into its
  // long one: two points of valence 5 and two of 7. The max-min swap would
  // undo it too; the valence swap must, from the counts alone, and leave
  // the regular lattice (every inner point 6, the straight sides 3 or 4
  // as their angles ask) as it is.
  Lattice lattice(7);
  const int i = 3, j = 3;
  const std::size_t cell = 2 * (static_cast<std::size_t>(j) * (lattice.N - 1) + i);
  const vtkIdType a = lattice.Id(i, j), b = lattice.Id(i + 1, j), c = lattice.Id(i, j + 1),
                  d = lattice.Id(i + 1, j + 1);
  const vtkIdType flipped[6] = { a, b, d, a, d, c };
  std::copy(flipped, flipped + 6, lattice.Triangles.begin() + 3 * cell);
  auto before = lattice.Valences();
  EXPECT_EQ(before[b], 5);
  EXPECT_EQ(before[c], 5);
  EXPECT_EQ(before[a], 7);
  EXPECT_EQ(before[d], 7);

  vtkRemeshImprovement improvement;
  vtkRemeshLinePoints lines;
  auto adjacency = vtkRemeshImprovement::BuildAdjacency(lines, lattice.Triangles);
  EXPECT_EQ(
    improvement.SwapForValence(adjacency, lattice.Patch, lattice.Points, lattice.Triangles), 1);
  EXPECT_TRUE(adjacency.Edges.Contains(vtkRemeshEdgeSet::UndirectedKey(b, c)));
  EXPECT_FALSE(adjacency.Edges.Contains(vtkRemeshEdgeSet::UndirectedKey(a, d)));
  const auto after = lattice.Valences();
  for (int jj = 1; jj + 1 < lattice.N; ++jj)
  {
    for (int ii = 1; ii + 1 < lattice.N; ++ii)
    {
      EXPECT_EQ(after[lattice.Id(ii, jj)], 6) << ii << " " << jj;
    }
  }
  // Nothing more to do on the regular lattice.
  EXPECT_EQ(
    improvement.SwapForValence(adjacency, lattice.Patch, lattice.Points, lattice.Triangles), 0);
}

namespace
{
// Mean and smallest of the triangles' quality (RemeshTestChecks::TriangleQuality).
std::pair<double, double> MeanAndWorstQuality(const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& triangles)
{
  double sum = 0.0, worst = 1.0;
  const std::size_t count = triangles.size() / 3;
  for (std::size_t t = 0; t < count; ++t)
  {
    const double q = RemeshTestChecks::TriangleQuality(points.GetPoint(triangles[3 * t]),
      points.GetPoint(triangles[3 * t + 1]),
      points.GetPoint(triangles[3 * t + 2]));
    sum += q;
    worst = std::min(worst, q);
  }
  return { sum / static_cast<double>(count), worst };
}
}

TEST(RemeshImprovement, SmoothingKeepsAMoveThatRaisesTheMeanWhileTheWorstLosesALittle)
{
  // The open unit square meshed at h = 0.1, its inner points then shaken
  // by up to 0.3 h (a fixed pseudo-random sequence) and put back on the
  // host. Moves that only raise the worst triangle around a point stop
  // where each point's worst triangle is as good as its neighbours let it
  // be; with the slack, the points round it still even out the rest
  // (mean q 0.9761 without, 0.9782 with, measured 2026-12-25).
  auto run = [](double slack)
  {
    auto mesh = RemeshTestLocal::MeshLocally(RemeshTestShapes::OpenSquare(4), 0.1);
    EXPECT_TRUE(mesh->Problem.empty()) << mesh->Problem;
    unsigned state = 12345u;
    auto next = [&state]()
    {
      state = state * 1103515245u + 12345u;
      return static_cast<double>((state >> 8) & 0xffff) / 65535.0 - 0.5;
    };
    for (vtkIdType p = 0; p < mesh->Points.GetNumberOfPoints(); ++p)
    {
      if (mesh->Points.Kind[p] != vtkRemeshPointKind::Interior)
      {
        continue;
      }
      double x[3];
      std::copy(mesh->Points.GetPoint(p), mesh->Points.GetPoint(p) + 3, x);
      x[0] += 0.06 * next();
      x[1] += 0.06 * next();
      const vtkRemeshHostPoint at = mesh->Locators[0]->Project(x, mesh->Points.HostFace[p]);
      EXPECT_GE(at.Face, 0);
      std::copy(at.X, at.X + 3, mesh->Points.X.begin() + 3 * p);
      mesh->Points.HostFace[p] = at.Face;
      std::copy(at.Bary, at.Bary + 3, mesh->Points.Bary.begin() + 3 * p);
    }
    const auto shaken = MeanAndWorstQuality(mesh->Points, mesh->Triangles);
    EXPECT_LT(shaken.first, 0.95);
    vtkRemeshImprovement improvement;
    improvement.WorstSlack = slack;
    std::vector<vtkRemeshHostLocator*> locators;
    for (auto& locator : mesh->Locators)
    {
      locators.push_back(locator.get());
    }
    improvement.Execute(
      locators, mesh->LinePoints, mesh->TrianglePatch, mesh->Points, mesh->Triangles);
    // Every point still on the (flat) host.
    for (vtkIdType p = 0; p < mesh->Points.GetNumberOfPoints(); ++p)
    {
      EXPECT_NEAR(mesh->Points.GetPoint(p)[2], 0.0, 1e-12);
    }
    return MeanAndWorstQuality(mesh->Points, mesh->Triangles);
  };
  const auto strict = run(0.0);
  const auto slack = run(vtkRemeshImprovement().WorstSlack);
  EXPECT_GT(slack.first, strict.first + 0.001) << strict.first << " " << slack.first;
  EXPECT_GT(slack.second, vtkRemeshImprovement().SlackFloor);
  EXPECT_GT(slack.second, strict.second - 0.05) << strict.second << " " << slack.second;
}
