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
// The samples of a triangulation, by index (none stored): its used vertices
// once, then per triangle the centroid and the points at (2/3, 1/6, 1/6)
// and permutations.
struct Samples
{
  const std::vector<double>& X;
  const std::vector<vtkIdType>& Triangles;
  std::vector<vtkIdType> Used; ///< the vertices the triangles use, ascending

  Samples(const std::vector<double>& xyz, const std::vector<vtkIdType>& triangles)
    : X(xyz)
    , Triangles(triangles)
  {
    std::vector<char> used(xyz.size() / 3, 0);
    for (vtkIdType id : triangles)
    {
      used[id] = 1;
    }
    for (std::size_t p = 0; p < used.size(); ++p)
    {
      if (used[p])
      {
        this->Used.push_back(static_cast<vtkIdType>(p));
      }
    }
  }

  vtkIdType Count() const
  {
    return static_cast<vtkIdType>(this->Used.size() + 4 * (this->Triangles.size() / 3));
  }

  void Get(vtkIdType i, double x[3]) const
  {
    const vtkIdType vertices = static_cast<vtkIdType>(this->Used.size());
    if (i < vertices)
    {
      std::copy_n(this->X.data() + 3 * this->Used[i], 3, x);
      return;
    }
    static const double weights[4][3] = { { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 },
      { 2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0 },
      { 1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0 },
      { 1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0 } };
    const vtkIdType t = (i - vertices) / 4;
    const double* w = weights[(i - vertices) % 4];
    const double* a = this->X.data() + 3 * this->Triangles[3 * t];
    const double* b = this->X.data() + 3 * this->Triangles[3 * t + 1];
    const double* c = this->X.data() + 3 * this->Triangles[3 * t + 2];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = w[0] * a[k] + w[1] * b[k] + w[2] * c[k];
    }
  }
};

//------------------------------------------------------------------------------
// Largest and mean distance of the samples of (xyz, triangles) to the
// triangles (targetPoints, targetTriangles), on a grid built here and freed
// on return. Summed per block of samples in sample order, then the blocks in
// order: the same for any thread count.
void Measure(const std::vector<double>& xyz,
  const std::vector<vtkIdType>& triangles,
  const std::vector<double>& targetPoints,
  const std::vector<vtkIdType>& targetTriangles,
  double& largest,
  double& mean,
  vtkIdType& count)
{
  largest = mean = 0.0;
  count = 0;
  if (triangles.empty() || targetTriangles.empty())
  {
    return;
  }
  // As fine as the samples' triangle count asks: a coarse target queried by
  // a fine triangulation gets cells smaller than its triangles.
  vtkRemeshTriangleGrid target;
  target.MinimumCells = static_cast<vtkIdType>(triangles.size() / 3);
  target.KeepBoxes = false;
  target.Build(targetPoints, targetTriangles, {}, 0.0);
  if (target.CellTriangles.empty())
  {
    return;
  }
  const Samples samples(xyz, triangles);
  count = samples.Count();
  const vtkIdType block = 4096;
  const vtkIdType blocks = (count + block - 1) / block;
  std::vector<double> blockLargest(blocks, 0.0), blockSum(blocks, 0.0);
  vtkSMPThreadLocal<vtkRemeshTriangleGrid::Scratch> scratch;
  vtkSMPTools::For(0,
    blocks,
    [&](vtkIdType begin, vtkIdType end)
    {
      vtkRemeshTriangleGrid::Scratch& local = scratch.Local();
      for (vtkIdType b = begin; b < end; ++b)
      {
        double most = 0.0, sum = 0.0;
        for (vtkIdType i = b * block; i < std::min(count, (b + 1) * block); ++i)
        {
          double x[3];
          samples.Get(i, x);
          const double distance = target.FindClosest(x, local).Distance;
          most = std::max(most, distance);
          sum += distance;
        }
        blockLargest[b] = most;
        blockSum[b] = sum;
      }
    });
  double sum = 0.0;
  for (vtkIdType b = 0; b < blocks; ++b)
  {
    largest = std::max(largest, blockLargest[b]);
    sum += blockSum[b];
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
  // One grid at a time, each freed before the next is built.
  Measure(points.X,
    triangles,
    host.Points,
    host.Triangles,
    result.MaxOutToIn,
    result.MeanOutToIn,
    result.SamplesOutToIn);
  Measure(host.Points,
    host.Triangles,
    points.X,
    triangles,
    result.MaxInToOut,
    result.MeanInToOut,
    result.SamplesInToOut);
  return result;
}
