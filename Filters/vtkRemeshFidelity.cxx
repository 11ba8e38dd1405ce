// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Fidelity of the new mesh to the host (measurement, not a stage).
 *
 * Each side gets a vtkRemeshTriangleGrid; the samples of one side (used
 * vertices once, then per triangle the centroid and three inner points) are
 * queried against the grid of the other, exactly (no search radius). Two
 * sides because one is not enough: a new mesh that covers only part of the
 * host is close to it "out to in" but far "in to out".
 */
#include "vtkRemeshFidelity.h"

#include "vtkRemeshHostSurface.h"
#include "vtkRemeshTriangleGrid.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
//------------------------------------------------------------------------------
// The samples of a triangulation: its used vertices once, then per triangle
// the centroid and the points at (2/3, 1/6, 1/6) and permutations.
std::vector<double> Samples(const std::vector<double>& xyz, const std::vector<vtkIdType>& triangles)
{
  std::vector<double> samples;
  std::vector<char> used(xyz.size() / 3, 0);
  for (vtkIdType id : triangles)
  {
    used[id] = 1;
  }
  for (std::size_t p = 0; p < used.size(); ++p)
  {
    if (used[p])
    {
      samples.insert(samples.end(), xyz.begin() + 3 * p, xyz.begin() + 3 * p + 3);
    }
  }
  static const double weights[4][3] = { { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 },
    { 2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0 },
    { 1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0 },
    { 1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0 } };
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    const double* a = xyz.data() + 3 * triangles[t];
    const double* b = xyz.data() + 3 * triangles[t + 1];
    const double* c = xyz.data() + 3 * triangles[t + 2];
    for (const auto& w : weights)
    {
      for (int k = 0; k < 3; ++k)
      {
        samples.push_back(w[0] * a[k] + w[1] * b[k] + w[2] * c[k]);
      }
    }
  }
  return samples;
}

//------------------------------------------------------------------------------
// Largest and mean distance of the samples of (xyz, triangles) to `target`;
// summed in sample order, so the same for any thread count.
void Measure(const std::vector<double>& xyz,
  const std::vector<vtkIdType>& triangles,
  const vtkRemeshTriangleGrid& target,
  double& largest,
  double& mean,
  vtkIdType& count)
{
  largest = mean = 0.0;
  count = 0;
  if (triangles.empty() || target.CellTriangles.empty())
  {
    return;
  }
  const std::vector<double> samples = Samples(xyz, triangles);
  count = static_cast<vtkIdType>(samples.size() / 3);
  std::vector<double> distances(count, 0.0);
  vtkSMPThreadLocal<vtkRemeshTriangleGrid::Scratch> scratch;
  vtkSMPTools::For(0,
    count,
    1024,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkRemeshTriangleGrid::Scratch& local = scratch.Local();
      for (vtkIdType i = begin; i < end; ++i)
      {
        distances[i] = target.FindClosest(samples.data() + 3 * i, local).Distance;
      }
    });
  double sum = 0.0;
  for (double distance : distances)
  {
    largest = std::max(largest, distance);
    sum += distance;
  }
  mean = sum / static_cast<double>(count);
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshFidelity::Distances vtkRemeshFidelity::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& triangles,
  double h) const
{
  Distances result;
  result.TargetSize = h > 0.0 ? h : 0.0;
  if (triangles.empty() || host.Triangles.empty())
  {
    return result;
  }
  // Each grid as fine as the other side's triangle count asks: a coarse
  // host queried by a fine mesh gets cells smaller than its faces.
  vtkRemeshTriangleGrid hostGrid, meshGrid;
  hostGrid.MinimumCells = static_cast<vtkIdType>(triangles.size() / 3);
  meshGrid.MinimumCells = static_cast<vtkIdType>(host.Triangles.size() / 3);
  hostGrid.Build(host.Points, host.Triangles, {}, 0.0);
  meshGrid.Build(points.X, triangles, {}, 0.0);
  Measure(points.X,
    triangles,
    hostGrid,
    result.MaxOutToIn,
    result.MeanOutToIn,
    result.SamplesOutToIn);
  Measure(host.Points,
    host.Triangles,
    meshGrid,
    result.MaxInToOut,
    result.MeanInToOut,
    result.SamplesInToOut);
  return result;
}
