// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshTriangleGrid.h"

#include "vtkRemeshHostLocator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

//------------------------------------------------------------------------------
vtkIdType vtkRemeshTriangleGrid::Index(int axis, double x) const
{
  const double cell = std::floor((x - this->Origin[axis]) / this->CellSize);
  if (!(cell > 0.0)) // also NaN
  {
    return 0;
  }
  const vtkIdType last = this->Dimensions[axis] - 1;
  return cell >= static_cast<double>(last) ? last : static_cast<vtkIdType>(cell);
}

//------------------------------------------------------------------------------
// The cells that triangle t's box overlaps and its plane crosses (the plane
// within half a cell, in the L1 bound of the normal, of the cell's centre).
// Every point of the triangle lies in one of these cells.
template <typename Visit>
void vtkRemeshTriangleGrid::ForCellsOf(vtkIdType t, double slack, Visit&& visit) const
{
  const Box& box = this->Boxes[t];
  vtkIdType low[3], high[3];
  for (int axis = 0; axis < 3; ++axis)
  {
    low[axis] = this->Index(axis, box[2 * axis]);
    high[axis] = this->Index(axis, box[2 * axis + 1]);
  }
  const double* xyz = this->Points->data();
  const vtkIdType* ids = this->Triangles->data() + 3 * t;
  const double* a = xyz + 3 * ids[0];
  const double* b = xyz + 3 * ids[1];
  const double* c = xyz + 3 * ids[2];
  const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double normal[3] = { ab[1] * ac[2] - ab[2] * ac[1],
    ab[2] * ac[0] - ab[0] * ac[2],
    ab[0] * ac[1] - ab[1] * ac[0] };
  // A hair more than half a cell: a plane on a cell face (axis-aligned CAD
  // faces on a grid plane) stays in the cells on both sides despite rounding.
  const double half = 0.5 * this->CellSize * (1.0 + 1e-9) + slack;
  const double reach = half * (std::abs(normal[0]) + std::abs(normal[1]) + std::abs(normal[2]));
  for (vtkIdType k = low[2]; k <= high[2]; ++k)
  {
    for (vtkIdType j = low[1]; j <= high[1]; ++j)
    {
      for (vtkIdType i = low[0]; i <= high[0]; ++i)
      {
        const double center[3] = { this->Origin[0] + (i + 0.5) * this->CellSize - a[0],
          this->Origin[1] + (j + 0.5) * this->CellSize - a[1],
          this->Origin[2] + (k + 0.5) * this->CellSize - a[2] };
        const double distance =
          normal[0] * center[0] + normal[1] * center[1] + normal[2] * center[2];
        if (std::abs(distance) <= reach)
        {
          visit(i + this->Dimensions[0] * (j + this->Dimensions[1] * k));
        }
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkRemeshTriangleGrid::Build(const std::vector<double>& points,
  const std::vector<vtkIdType>& triangles,
  const std::vector<char>& skip,
  double slack)
{
  this->Points = &points;
  this->Triangles = &triangles;
  const vtkIdType numberOfTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  const auto skipped = [&](vtkIdType t) { return !skip.empty() && skip[t]; };

  this->Boxes.resize(numberOfTriangles);
  double bounds[6] = { VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  double extentSum = 0;
  vtkIdType used = 0;
  for (vtkIdType t = 0; t < numberOfTriangles; ++t)
  {
    Box& box = this->Boxes[t];
    for (int axis = 0; axis < 3; ++axis)
    {
      const double x0 = points[3 * triangles[3 * t] + axis];
      const double x1 = points[3 * triangles[3 * t + 1] + axis];
      const double x2 = points[3 * triangles[3 * t + 2] + axis];
      box[2 * axis] = std::min({ x0, x1, x2 }) - slack;
      box[2 * axis + 1] = std::max({ x0, x1, x2 }) + slack;
    }
    if (skipped(t))
    {
      continue;
    }
    for (int axis = 0; axis < 3; ++axis)
    {
      bounds[2 * axis] = std::min(bounds[2 * axis], box[2 * axis]);
      bounds[2 * axis + 1] = std::max(bounds[2 * axis + 1], box[2 * axis + 1]);
    }
    extentSum += std::max({ box[1] - box[0], box[3] - box[2], box[5] - box[4] });
    ++used;
  }
  if (used == 0)
  {
    std::fill(std::begin(bounds), std::end(bounds), 0.0);
  }
  const double diagonal = std::max(1e-300,
    std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
      (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
      (bounds[5] - bounds[4]) * (bounds[5] - bounds[4])));
  // About the mean triangle extent, grown until the grid has few enough
  // cells; with more queries than triangles, shrunk while it has few enough.
  const double maximumCells =
    this->CellsPerTriangle * std::max<vtkIdType>({ used, this->MinimumCells, 1 });
  const auto cellsAlong = [&](int axis, double size)
  { return std::max(1.0, std::ceil((bounds[2 * axis + 1] - bounds[2 * axis]) / size)); };
  const auto numberOfCells = [&](double size)
  { return cellsAlong(0, size) * cellsAlong(1, size) * cellsAlong(2, size); };
  this->CellSize = std::max(used ? extentSum / used : diagonal, 1e-9 * diagonal);
  if (this->MinimumCells > used)
  {
    while (this->CellSize > 1e-6 * diagonal && numberOfCells(this->CellSize / 1.25) <= maximumCells)
    {
      this->CellSize /= 1.25;
    }
  }
  while (numberOfCells(this->CellSize) > maximumCells)
  {
    this->CellSize *= 1.25;
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    this->Origin[axis] = bounds[2 * axis];
    this->Dimensions[axis] = static_cast<vtkIdType>(cellsAlong(axis, this->CellSize));
  }

  // Triangle -> cells in three passes: count, offsets, fill.
  this->TriangleCellOffsets.assign(numberOfTriangles + 1, 0);
  For(this->Serial,
    numberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        vtkIdType count = 0;
        if (!skipped(t))
        {
          this->ForCellsOf(t, slack, [&](vtkIdType) { ++count; });
        }
        this->TriangleCellOffsets[t + 1] = count;
      }
    });
  std::partial_sum(this->TriangleCellOffsets.begin(),
    this->TriangleCellOffsets.end(),
    this->TriangleCellOffsets.begin());
  this->TriangleCells.resize(this->TriangleCellOffsets.back());
  For(this->Serial,
    numberOfTriangles,
    [&](vtkIdType begin, vtkIdType end)
    {
      for (vtkIdType t = begin; t < end; ++t)
      {
        if (!skipped(t))
        {
          vtkIdType next = this->TriangleCellOffsets[t];
          this->ForCellsOf(t, slack, [&](vtkIdType cell) { this->TriangleCells[next++] = cell; });
        }
      }
    });

  // Cell -> triangles by a counting sort, so each cell lists its triangles in ascending order.
  this->CellOffsets.assign(this->GetNumberOfCells() + 1, 0);
  for (vtkIdType cell : this->TriangleCells)
  {
    ++this->CellOffsets[cell + 1];
  }
  std::partial_sum(this->CellOffsets.begin(), this->CellOffsets.end(), this->CellOffsets.begin());
  this->CellTriangles.resize(this->TriangleCells.size());
  std::vector<vtkIdType> next(this->CellOffsets.begin(), this->CellOffsets.end() - 1);
  for (vtkIdType t = 0; t < numberOfTriangles; ++t)
  {
    for (vtkIdType k = this->TriangleCellOffsets[t]; k < this->TriangleCellOffsets[t + 1]; ++k)
    {
      this->CellTriangles[next[this->TriangleCells[k]]++] = t;
    }
  }
  if (!this->KeepBoxes)
  {
    std::vector<Box>().swap(this->Boxes);
  }
}

//------------------------------------------------------------------------------
vtkRemeshTriangleGrid::Closest vtkRemeshTriangleGrid::FindClosest(
  const double x[3], Scratch& scratch) const
{
  Closest best;
  if (this->CellTriangles.empty())
  {
    return best;
  }
  best.Distance = std::numeric_limits<double>::infinity();
  const std::size_t numberOfTriangles = this->Triangles->size() / 3;
  if (scratch.Seen.size() != numberOfTriangles)
  {
    scratch.Seen.assign(numberOfTriangles, 0);
    scratch.Stamp = 0;
  }
  if (++scratch.Stamp == 0)
  {
    std::fill(scratch.Seen.begin(), scratch.Seen.end(), 0);
    scratch.Stamp = 1;
  }
  const double* xyz = this->Points->data();
  const vtkIdType* ids = this->Triangles->data();
  const auto visit = [&](vtkIdType cell)
  {
    for (vtkIdType k = this->CellOffsets[cell]; k < this->CellOffsets[cell + 1]; ++k)
    {
      const vtkIdType t = this->CellTriangles[k];
      if (scratch.Seen[t] == scratch.Stamp)
      {
        continue;
      }
      scratch.Seen[t] = scratch.Stamp;
      double closest[3], bary[3];
      const double distance = vtkRemeshHostLocator::ClosestPointOnTriangle(x,
        xyz + 3 * ids[3 * t],
        xyz + 3 * ids[3 * t + 1],
        xyz + 3 * ids[3 * t + 2],
        closest,
        bary);
      if (distance < best.Distance)
      {
        best.Triangle = t;
        best.Distance = distance;
        std::copy(closest, closest + 3, best.X);
        std::copy(bary, bary + 3, best.Bary);
      }
    }
  };

  // Shells of cells at Chebyshev distance r from the point's cell, nearest first.
  vtkIdType center[3], largest = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    center[axis] = this->Index(axis, x[axis]);
    largest = std::max({ largest, center[axis], this->Dimensions[axis] - 1 - center[axis] });
  }
  const vtkIdType nx = this->Dimensions[0], ny = this->Dimensions[1], nz = this->Dimensions[2];
  for (vtkIdType r = 0; r <= largest; ++r)
  {
    const vtkIdType lo[3] = { center[0] - r, center[1] - r, center[2] - r };
    const vtkIdType hi[3] = { center[0] + r, center[1] + r, center[2] + r };
    for (vtkIdType k = std::max<vtkIdType>(lo[2], 0); k <= std::min(hi[2], nz - 1); ++k)
    {
      const bool shellK = k == lo[2] || k == hi[2];
      for (vtkIdType j = std::max<vtkIdType>(lo[1], 0); j <= std::min(hi[1], ny - 1); ++j)
      {
        const vtkIdType row = nx * (j + ny * k);
        if (shellK || j == lo[1] || j == hi[1])
        {
          for (vtkIdType i = std::max<vtkIdType>(lo[0], 0); i <= std::min(hi[0], nx - 1); ++i)
          {
            visit(row + i);
          }
        }
        else
        {
          if (lo[0] >= 0)
          {
            visit(row + lo[0]);
          }
          if (hi[0] < nx && hi[0] != lo[0])
          {
            visit(row + hi[0]);
          }
        }
      }
    }
    // Every triangle not seen lies wholly in cells outside the block, beyond
    // one of its faces that is not on the grid's boundary.
    double outside = std::numeric_limits<double>::infinity();
    for (int axis = 0; axis < 3; ++axis)
    {
      if (lo[axis] > 0)
      {
        outside = std::min(outside, x[axis] - (this->Origin[axis] + lo[axis] * this->CellSize));
      }
      if (hi[axis] < this->Dimensions[axis] - 1)
      {
        outside =
          std::min(outside, this->Origin[axis] + (hi[axis] + 1) * this->CellSize - x[axis]);
      }
    }
    if (best.Distance <= outside)
    {
      break;
    }
  }
  return best;
}
