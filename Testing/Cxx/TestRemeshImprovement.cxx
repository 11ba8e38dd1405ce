// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshImprovement.h"
#include "vtkRemeshTypes.h"

#include <gtest/gtest.h>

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
