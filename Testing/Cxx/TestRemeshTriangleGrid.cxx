// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshTriangleGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
struct Triangulation
{
  std::vector<double> Points;
  std::vector<vtkIdType> Triangles;
};

// The surface of the box [0, nx] x [0, ny] x [0, nz] times `scale` plus
// `offset`, squares split in two: its faces lie on the planes of many grids.
Triangulation Box(int nx, int ny, int nz, double scale, double offset)
{
  Triangulation box;
  const int n[3] = { nx, ny, nz };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side)
    {
      const vtkIdType first = static_cast<vtkIdType>(box.Points.size() / 3);
      for (int j = 0; j <= n[v]; ++j)
      {
        for (int i = 0; i <= n[u]; ++i)
        {
          double x[3];
          x[axis] = side * n[axis];
          x[u] = i;
          x[v] = j;
          for (double& c : x)
          {
            c = offset + scale * c;
          }
          box.Points.insert(box.Points.end(), x, x + 3);
        }
      }
      for (int j = 0; j < n[v]; ++j)
      {
        for (int i = 0; i < n[u]; ++i)
        {
          const vtkIdType a = first + j * (n[u] + 1) + i, b = a + 1, c = a + n[u] + 1, d = c + 1;
          box.Triangles.insert(box.Triangles.end(), { a, b, d, a, d, c });
        }
      }
    }
  }
  return box;
}

// A unit sphere of nu x nv quads with its radius jittered by `noise`.
Triangulation NoisySphere(int nu, int nv, double noise, std::mt19937& random)
{
  Triangulation sphere;
  std::uniform_real_distribution<double> jitter(-noise, noise);
  const double pi = std::acos(-1.0);
  for (int j = 0; j <= nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double theta = 2 * pi * i / nu, phi = pi * j / nv, r = 1.0 + jitter(random);
      sphere.Points.insert(sphere.Points.end(),
        { r * std::sin(phi) * std::cos(theta), r * std::sin(phi) * std::sin(theta),
          r * std::cos(phi) });
    }
  }
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const vtkIdType a = j * nu + i, b = j * nu + (i + 1) % nu, c = a + nu, d = b + nu;
      sphere.Triangles.insert(sphere.Triangles.end(), { a, b, d, a, d, c });
    }
  }
  return sphere;
}

double BruteForce(const Triangulation& surface, const double x[3])
{
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < surface.Triangles.size(); t += 3)
  {
    double closest[3], bary[3];
    best = std::min(best,
      vtkRemeshHostLocator::ClosestPointOnTriangle(x,
        surface.Points.data() + 3 * surface.Triangles[t],
        surface.Points.data() + 3 * surface.Triangles[t + 1],
        surface.Points.data() + 3 * surface.Triangles[t + 2],
        closest,
        bary));
  }
  return best;
}

// Points on, near and far from the surface, including on its grid planes.
void ExpectExact(const Triangulation& surface,
  vtkIdType minimumCells,
  std::mt19937& random,
  double scale = 1.0,
  double offset = 0.0)
{
  vtkRemeshTriangleGrid grid;
  grid.MinimumCells = minimumCells;
  grid.Build(surface.Points, surface.Triangles, {}, 0.0);
  vtkRemeshTriangleGrid::Scratch scratch;
  std::uniform_real_distribution<double> box(-3.0, 8.0);
  std::uniform_real_distribution<double> weight(0.0, 1.0);
  std::uniform_int_distribution<std::size_t> pick(0, surface.Triangles.size() / 3 - 1);
  for (int q = 0; q < 600; ++q)
  {
    double x[3];
    if (q % 3 == 0)
    {
      for (double& c : x)
      {
        c = offset + scale * box(random);
      }
    }
    else
    {
      // Just off a random triangle, or (every third) exactly on it.
      const std::size_t t = pick(random);
      double u = weight(random), v = weight(random);
      if (u + v > 1)
      {
        u = 1 - u;
        v = 1 - v;
      }
      const double* a = surface.Points.data() + 3 * surface.Triangles[3 * t];
      const double* b = surface.Points.data() + 3 * surface.Triangles[3 * t + 1];
      const double* c = surface.Points.data() + 3 * surface.Triangles[3 * t + 2];
      const double off = q % 3 == 1 ? 0.0 : 0.05 * scale * (weight(random) - 0.5);
      for (int k = 0; k < 3; ++k)
      {
        x[k] = (1 - u - v) * a[k] + u * b[k] + v * c[k] + off;
      }
    }
    const vtkRemeshTriangleGrid::Closest found = grid.FindClosest(x, scratch);
    ASSERT_GE(found.Triangle, 0);
    EXPECT_NEAR(found.Distance, BruteForce(surface, x), 1e-12 * scale)
      << "query " << q << " at " << x[0] << ", " << x[1] << ", " << x[2] << " with "
      << grid.GetNumberOfCells() << " cells of " << grid.CellSize;
  }
}
} // namespace

TEST(RemeshTriangleGrid, ClosestPointIsExactOnAxisAlignedFacesOnGridPlanes)
{
  // Grid planes fall on the faces for some scales and cell counts only, and
  // rounding then decides: several of each.
  std::mt19937 random(7);
  for (double scale : { 1.0, 0.1, 0.013, 3.7 })
  {
    for (double offset : { 0.0, 0.37, -12.1 })
    {
      const Triangulation box = Box(4, 2, 1, scale, offset);
      for (vtkIdType minimumCells : { 0, 100, 5000, 100000 })
      {
        ExpectExact(box, minimumCells, random, scale, offset);
      }
    }
  }
}

TEST(RemeshTriangleGrid, ClosestPointIsExactOnANoisySphere)
{
  std::mt19937 random(11);
  const Triangulation sphere = NoisySphere(24, 12, 0.05, random);
  for (vtkIdType minimumCells : { 0, 20000 })
  {
    ExpectExact(sphere, minimumCells, random);
  }
}

TEST(RemeshTriangleGrid, EveryTriangleIsInTheCellsItsPointsLieIn)
{
  // Skipped triangles stay out; every other one is listed by each cell that
  // holds one of its corners.
  std::mt19937 random(3);
  const Triangulation sphere = NoisySphere(16, 8, 0.02, random);
  std::vector<char> skip(sphere.Triangles.size() / 3, 0);
  skip[5] = 1;
  vtkRemeshTriangleGrid grid;
  grid.Build(sphere.Points, sphere.Triangles, skip, 0.0);
  EXPECT_EQ(grid.TriangleCellOffsets[6], grid.TriangleCellOffsets[5]);
  for (std::size_t t = 0; t < skip.size(); ++t)
  {
    if (skip[t])
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      const double* x = sphere.Points.data() + 3 * sphere.Triangles[3 * t + k];
      const vtkIdType cell = grid.Index(0, x[0]) +
        grid.Dimensions[0] * (grid.Index(1, x[1]) + grid.Dimensions[1] * grid.Index(2, x[2]));
      const auto first = grid.CellTriangles.begin() + grid.CellOffsets[cell];
      const auto last = grid.CellTriangles.begin() + grid.CellOffsets[cell + 1];
      EXPECT_TRUE(std::binary_search(first, last, static_cast<vtkIdType>(t))) << "triangle " << t;
    }
  }
}
