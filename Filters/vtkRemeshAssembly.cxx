// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Assembly of the new mesh and surface-to-surface interpolation (§5).
 *
 * A new point lies at barycentric coordinates (w0, w1, w2) of a host face
 * whose corners stand for input points i0, i1, i2: every point array is
 * interpolated as w0 v(i0) + w1 v(i1) + w2 v(i2), which reproduces any field
 * that is linear over the input's faces exactly. Cell arrays are copied from
 * the input cell the triangle's host face came from.
 */
#include "vtkRemeshAssembly.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshHostSurface.h"

#include <algorithm>
#include <cmath>
#include <map>

//------------------------------------------------------------------------------
void vtkRemeshAssembly::Execute(vtkPolyData* input,
  const vtkRemeshPreparedSurface& prepared,
  const vtkRemeshHostSurface& host,
  const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& triangles,
  const std::vector<vtkIdType>& trianglePatch,
  const std::vector<vtkIdType>& triangleHost,
  vtkPolyData* output) const
{
  const vtkIdType numberOfPoints = points.GetNumberOfPoints();
  const vtkIdType numberOfTriangles = static_cast<vtkIdType>(triangles.size() / 3);

  vtkNew<vtkPoints> coordinates;
  coordinates->SetDataType(this->PointsDouble ? VTK_DOUBLE : VTK_FLOAT);
  coordinates->SetNumberOfPoints(numberOfPoints);
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    coordinates->SetPoint(p, points.GetPoint(p));
  }
  output->SetPoints(coordinates);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(numberOfTriangles, 3 * numberOfTriangles);
  for (vtkIdType t = 0; t < numberOfTriangles; ++t)
  {
    polys->InsertNextCell(3, triangles.data() + 3 * t);
  }
  output->SetPolys(polys);

  // Point data: barycentric interpolation on the host face.
  vtkPointData* inPoints = input->GetPointData();
  if (inPoints->GetNumberOfArrays() > 0)
  {
    vtkPointData* outPoints = output->GetPointData();
    outPoints->InterpolateAllocate(inPoints, numberOfPoints);
    vtkNew<vtkIdList> ids;
    ids->SetNumberOfIds(3);
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      const vtkIdType face = points.HostFace[p];
      double weights[3] = { points.Bary[3 * p], points.Bary[3 * p + 1], points.Bary[3 * p + 2] };
      for (int k = 0; k < 3; ++k)
      {
        ids->SetId(k, prepared.PointToInputPoint[host.Triangles[3 * face + k]]);
      }
      outPoints->InterpolatePoint(inPoints, p, ids, weights);
    }
  }

  // Cell data: from the input cell under each triangle.
  vtkCellData* inCells = input->GetCellData();
  if (inCells->GetNumberOfArrays() > 0)
  {
    vtkCellData* outCells = output->GetCellData();
    outCells->CopyAllocate(inCells, numberOfTriangles);
    for (vtkIdType t = 0; t < numberOfTriangles; ++t)
    {
      outCells->CopyData(inCells, prepared.FaceToInputCell[triangleHost[t]], t);
    }
  }

  if (this->GeneratePatchIds)
  {
    vtkNew<vtkIntArray> patchIds;
    patchIds->SetName("PatchId");
    patchIds->SetNumberOfTuples(numberOfTriangles);
    for (vtkIdType t = 0; t < numberOfTriangles; ++t)
    {
      patchIds->SetValue(t, static_cast<int>(trianglePatch[t]));
    }
    output->GetCellData()->AddArray(patchIds);
  }
  if (this->GenerateHostFaceIds)
  {
    vtkNew<vtkIdTypeArray> cellHost;
    cellHost->SetName("HostFaceId");
    cellHost->SetNumberOfTuples(numberOfTriangles);
    std::copy(triangleHost.begin(), triangleHost.end(), cellHost->GetPointer(0));
    output->GetCellData()->AddArray(cellHost);
    vtkNew<vtkIdTypeArray> pointHost;
    pointHost->SetName("HostFaceId");
    pointHost->SetNumberOfTuples(numberOfPoints);
    std::copy(points.HostFace.begin(), points.HostFace.end(), pointHost->GetPointer(0));
    output->GetPointData()->AddArray(pointHost);
    vtkNew<vtkDoubleArray> bary;
    bary->SetName("HostBarycentric");
    bary->SetNumberOfComponents(3);
    bary->SetNumberOfTuples(numberOfPoints);
    std::copy(points.Bary.begin(), points.Bary.end(), bary->GetPointer(0));
    output->GetPointData()->AddArray(bary);
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshAssembly::DropUnusedPoints(vtkRemeshMeshPoints& points,
  std::vector<vtkIdType>& triangles,
  std::vector<vtkIdType>* newIds)
{
  const vtkIdType n = points.GetNumberOfPoints();
  std::vector<vtkIdType> newId(n, -1);
  for (vtkIdType id : triangles)
  {
    newId[id] = 0;
  }
  vtkRemeshMeshPoints kept;
  for (vtkIdType p = 0; p < n; ++p)
  {
    if (newId[p] == 0)
    {
      newId[p] = kept.Add(points.GetPoint(p),
        points.HostFace[p],
        points.Bary.data() + 3 * p,
        points.Kind[p],
        points.Owner[p]);
    }
  }
  for (vtkIdType& id : triangles)
  {
    id = newId[id];
  }
  const vtkIdType removed = n - kept.GetNumberOfPoints();
  points = std::move(kept);
  if (newIds)
  {
    *newIds = std::move(newId);
  }
  return removed;
}

//------------------------------------------------------------------------------
std::vector<std::array<vtkIdType, 2>> vtkRemeshAssembly::Edges(
  const std::vector<vtkIdType>& triangles)
{
  // Larger ends grouped by the smaller end: a point has a few edges, so each
  // group is sorted and made unique on its own (sorting all 3T half-edges,
  // or a node-based map, cost more than the rest of the assembly).
  vtkIdType points = 0;
  for (vtkIdType id : triangles)
  {
    points = std::max(points, id + 1);
  }
  std::vector<vtkIdType> offsets(static_cast<std::size_t>(points + 1), 0);
  const std::size_t count = triangles.size() / 3;
  for (std::size_t t = 0; t < count; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++offsets[std::min(triangles[3 * t + k], triangles[3 * t + (k + 1) % 3]) + 1];
    }
  }
  for (vtkIdType p = 0; p < points; ++p)
  {
    offsets[p + 1] += offsets[p];
  }
  std::vector<vtkIdType> ends(3 * count);
  {
    std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < count; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = triangles[3 * t + k], b = triangles[3 * t + (k + 1) % 3];
        ends[fill[std::min(a, b)]++] = std::max(a, b);
      }
    }
  }
  std::vector<std::array<vtkIdType, 2>> edges;
  edges.reserve(3 * count / 2 + 1);
  for (vtkIdType p = 0; p < points; ++p)
  {
    const auto first = ends.begin() + offsets[p], last = ends.begin() + offsets[p + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it)
    {
      if (it == first || *it != *(it - 1))
      {
        edges.push_back({ { p, *it } });
      }
    }
  }
  return edges;
}

//------------------------------------------------------------------------------
std::vector<char> vtkRemeshAssembly::InNarrowCornerSector(const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& triangles,
  const vtkRemeshLinePoints& lines,
  double degrees)
{
  const vtkIdType n = static_cast<vtkIdType>(triangles.size() / 3);
  std::vector<char> narrow(static_cast<std::size_t>(n), 0);
  vtkRemeshEdgeSet lineEdges;
  for (const auto& line : lines.Points)
  {
    for (std::size_t i = 0; i + 1 < line.size(); ++i)
    {
      lineEdges.Insert(vtkRemeshEdgeSet::UndirectedKey(line[i], line[i + 1]));
    }
  }
  // The triangles round each corner point, with their angle there.
  std::map<vtkIdType, std::vector<std::pair<vtkIdType, double>>> around;
  for (vtkIdType t = 0; t < n; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType v = triangles[3 * t + k];
      if (points.Kind[v] != vtkRemeshPointKind::Corner)
      {
        continue;
      }
      const double* x = points.GetPoint(v);
      const double* a = points.GetPoint(triangles[3 * t + (k + 1) % 3]);
      const double* b = points.GetPoint(triangles[3 * t + (k + 2) % 3]);
      double u[3] = { a[0] - x[0], a[1] - x[1], a[2] - x[2] };
      double w[3] = { b[0] - x[0], b[1] - x[1], b[2] - x[2] };
      double c[3];
      vtkMath::Cross(u, w, c);
      around[v].emplace_back(t, std::atan2(vtkMath::Norm(c), vtkMath::Dot(u, w)) * 180.0 / vtkMath::Pi());
    }
  }
  std::vector<std::size_t> parent;
  for (const auto& corner : around)
  {
    const vtkIdType v = corner.first;
    const auto& fan = corner.second;
    parent.resize(fan.size());
    for (std::size_t i = 0; i < fan.size(); ++i)
    {
      parent[i] = i;
    }
    auto root = [&](std::size_t i)
    {
      while (parent[i] != i)
      {
        i = parent[i] = parent[parent[i]];
      }
      return i;
    };
    // Triangles of the fan that share an edge from v that is no line edge
    // (and no third triangle) are in one sector.
    std::map<vtkIdType, std::vector<std::size_t>> byOther;
    for (std::size_t i = 0; i < fan.size(); ++i)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType other = triangles[3 * fan[i].first + k];
        if (other != v)
        {
          byOther[other].push_back(i);
        }
      }
    }
    for (const auto& edge : byOther)
    {
      if (edge.second.size() == 2 &&
        !lineEdges.Contains(vtkRemeshEdgeSet::UndirectedKey(v, edge.first)))
      {
        parent[root(edge.second[0])] = root(edge.second[1]);
      }
    }
    std::map<std::size_t, double> sector;
    for (std::size_t i = 0; i < fan.size(); ++i)
    {
      sector[root(i)] += fan[i].second;
    }
    for (std::size_t i = 0; i < fan.size(); ++i)
    {
      if (sector[root(i)] < degrees)
      {
        narrow[fan[i].first] = 1;
      }
    }
  }
  return narrow;
}

//------------------------------------------------------------------------------
vtkRemeshAssembly::Quality vtkRemeshAssembly::Measure(const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& triangles,
  double h,
  const std::vector<char>* forcedFlags)
{
  Quality quality;
  const vtkIdType n = static_cast<vtkIdType>(triangles.size() / 3);
  quality.Triangles = n;
  if (n == 0)
  {
    return quality;
  }
  double sum = 0.0;
  quality.MinimumQuality = 1.0;
  quality.MinimumAngle = 180.0;
  vtkIdType low = 0;
  quality.MinimumAngleAwayFromCorners = 180.0;
  quality.MaximumAngleAwayFromCorners = 0.0;
  quality.MinimumAngleUnforced = 180.0;
  const std::vector<char> none;
  const std::vector<char>& forced = forcedFlags ? *forcedFlags : none;
  for (vtkIdType t = 0; t < n; ++t)
  {
    const double* x[3];
    for (int k = 0; k < 3; ++k)
    {
      x[k] = points.GetPoint(triangles[3 * t + k]);
    }
    double l2[3], u[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        u[k][c] = x[(k + 1) % 3][c] - x[k][c];
      }
      l2[k] = u[k][0] * u[k][0] + u[k][1] * u[k][1] + u[k][2] * u[k][2];
    }
    const double cross[3] = { u[0][1] * u[2][2] - u[0][2] * u[2][1],
      u[0][2] * u[2][0] - u[0][0] * u[2][2],
      u[0][0] * u[2][1] - u[0][1] * u[2][0] };
    const double area =
      0.5 * std::sqrt(cross[0] * cross[0] + cross[1] * cross[1] + cross[2] * cross[2]);
    const double denominator = l2[0] + l2[1] + l2[2];
    const double q = denominator > 0.0 ? 4.0 * std::sqrt(3.0) * area / denominator : 0.0;
    sum += q;
    quality.MinimumQuality = std::min(quality.MinimumQuality, q);
    low += q < 0.5 ? 1 : 0;
    double smallest = 180.0, largest = 0.0;
    bool atCorner = false;
    for (int k = 0; k < 3; ++k)
    {
      atCorner = atCorner || points.Kind[triangles[3 * t + k]] == vtkRemeshPointKind::Corner;
      // Angle at corner k between edges k (to k+1) and k+2 reversed (to k-1).
      const double* e1 = u[k];
      const double e2[3] = { -u[(k + 2) % 3][0], -u[(k + 2) % 3][1], -u[(k + 2) % 3][2] };
      const double c[3] = {
        e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]
      };
      const double angle = std::atan2(std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]),
                             e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) *
                           180.0 / 3.14159265358979323846;
      quality.MinimumAngle = std::min(quality.MinimumAngle, angle);
      quality.MaximumAngle = std::max(quality.MaximumAngle, angle);
      smallest = std::min(smallest, angle);
      largest = std::max(largest, angle);
    }
    if (!atCorner)
    {
      quality.MinimumAngleAwayFromCorners = std::min(quality.MinimumAngleAwayFromCorners, smallest);
      quality.MaximumAngleAwayFromCorners = std::max(quality.MaximumAngleAwayFromCorners, largest);
    }
    const bool isForced = static_cast<std::size_t>(t) < forced.size() && forced[t];
    if (!isForced)
    {
      quality.MinimumAngleUnforced = std::min(quality.MinimumAngleUnforced, smallest);
    }
    if (smallest < 25.0)
    {
      ++quality.SmallAngleTriangles;
      quality.SmallAngleTrianglesAtCorners += atCorner ? 1 : 0;
      quality.SmallAngleTrianglesForced += isForced ? 1 : 0;
    }
  }
  quality.MeanQuality = sum / static_cast<double>(n);
  quality.LowQualityFraction = static_cast<double>(low) / static_cast<double>(n);
  const std::vector<std::array<vtkIdType, 2>> edges = Edges(triangles);
  vtkIdType inBand = 0;
  for (const auto& edge : edges)
  {
    const double* a = points.GetPoint(edge[0]);
    const double* b = points.GetPoint(edge[1]);
    const double length = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                    (b[2] - a[2]) * (b[2] - a[2]));
    inBand += (length >= h / std::sqrt(2.0) && length <= h * std::sqrt(2.0)) ? 1 : 0;
  }
  quality.EdgesInBand =
    edges.empty() ? 0.0 : static_cast<double>(inBand) / static_cast<double>(edges.size());
  return quality;
}
