// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Line discretisation (Löhner 1996, §3, first step).
 *
 * Passes:
 *   1. segment counts: n = round(integral of ds / h) per line, at least 1
 *      (3 for a closed line); then every patch loop with fewer than three
 *      segments gets more on its longest line;
 *   2. points: corners once, then the inner points of every line at equal
 *      steps of the integral of 1/h, each on a host edge with its parameter.
 */
#include "vtkRemeshLineDiscretization.h"

#include "vtkRemeshHostSurface.h"
#include "vtkRemeshSizingField.h"

#include <algorithm>
#include <cmath>

namespace
{
//------------------------------------------------------------------------------
double Distance(const double* a, const double* b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

//------------------------------------------------------------------------------
// Host face and barycentric coordinates of the point at parameter t along the
// host edge from vertex `from` to vertex `to`.
void LocateOnEdge(const vtkRemeshHostSurface& host,
  vtkIdType edge,
  vtkIdType from,
  double t,
  vtkIdType& face,
  double bary[3])
{
  face = host.EdgeFaces.GetRow(edge)[0];
  const vtkIdType* corners = host.Triangles.data() + 3 * face;
  bary[0] = bary[1] = bary[2] = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    if (corners[k] == from)
    {
      bary[k] += 1.0 - t;
    }
    else if (corners[k] == host.Edges[edge][0] || corners[k] == host.Edges[edge][1])
    {
      bary[k] += t;
    }
  }
}

//------------------------------------------------------------------------------
void LocateAtVertex(const vtkRemeshHostSurface& host,
  vtkIdType vertex,
  vtkIdType& face,
  double bary[3])
{
  face = host.VertexFaces.GetRow(vertex)[0];
  const vtkIdType* corners = host.Triangles.data() + 3 * face;
  for (int k = 0; k < 3; ++k)
  {
    bary[k] = corners[k] == vertex ? 1.0 : 0.0;
  }
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshLinePoints vtkRemeshLineDiscretization::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const vtkRemeshSizingField& size,
  vtkRemeshMeshPoints& points) const
{
  vtkRemeshLinePoints result;
  const std::size_t numberOfLines = features.Lines.size();

  // 1. Segment counts.
  std::vector<vtkIdType> segments(numberOfLines, 1);
  std::vector<double> lengths(numberOfLines, 0.0);
  for (std::size_t l = 0; l < numberOfLines; ++l)
  {
    const auto& line = features.Lines[l];
    double integral = 0.0;
    for (std::size_t i = 0; i + 1 < line.Vertices.size(); ++i)
    {
      const double* a = host.GetPoint(line.Vertices[i]);
      const double* b = host.GetPoint(line.Vertices[i + 1]);
      const double ds = Distance(a, b);
      lengths[l] += ds;
      integral += ds / (0.5 * (size.Size(a) + size.Size(b)));
    }
    segments[l] = std::max<vtkIdType>(line.Closed ? 3 : 1, std::llround(integral));
  }
  for (const auto& patchLoops : patches.Loops)
  {
    for (const auto& loop : patchLoops)
    {
      vtkIdType total = 0;
      std::size_t longest = 0;
      for (const auto& use : loop)
      {
        total += segments[use.Line];
        longest = lengths[use.Line] > lengths[loop[longest].Line] ? &use - loop.data() : longest;
      }
      if (total < 3 && !loop.empty())
      {
        segments[loop[longest].Line] += 3 - total;
      }
    }
  }

  // 2. Points: corners, then the inner points of each line.
  result.CornerPoint.assign(host.GetNumberOfPoints(), -1);
  auto cornerPoint = [&](vtkIdType vertex)
  {
    if (result.CornerPoint[vertex] < 0)
    {
      vtkIdType face;
      double bary[3];
      LocateAtVertex(host, vertex, face, bary);
      result.CornerPoint[vertex] =
        points.Add(host.GetPoint(vertex), face, bary, vtkRemeshPointKind::Corner, vertex);
    }
    return result.CornerPoint[vertex];
  };
  result.Points.resize(numberOfLines);
  for (std::size_t l = 0; l < numberOfLines; ++l)
  {
    const auto& line = features.Lines[l];
    auto& ids = result.Points[l];
    ids.push_back(cornerPoint(line.Vertices.front()));
    // Cumulative integral of 1/h at the line's host vertices.
    std::vector<double> integral(line.Vertices.size(), 0.0);
    for (std::size_t i = 0; i + 1 < line.Vertices.size(); ++i)
    {
      const double* a = host.GetPoint(line.Vertices[i]);
      const double* b = host.GetPoint(line.Vertices[i + 1]);
      integral[i + 1] = integral[i] + Distance(a, b) / (0.5 * (size.Size(a) + size.Size(b)));
    }
    const double step = integral.back() / static_cast<double>(segments[l]);
    std::size_t i = 0;
    for (vtkIdType s = 1; s < segments[l]; ++s)
    {
      const double target = step * static_cast<double>(s);
      while (i + 2 < integral.size() && integral[i + 1] < target)
      {
        ++i;
      }
      const double span = integral[i + 1] - integral[i];
      const double t =
        span > 0.0 ? std::min(1.0, std::max(0.0, (target - integral[i]) / span)) : 0.0;
      const double* a = host.GetPoint(line.Vertices[i]);
      const double* b = host.GetPoint(line.Vertices[i + 1]);
      const double x[3] = {
        a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])
      };
      vtkIdType face;
      double bary[3];
      LocateOnEdge(host, line.Edges[i], line.Vertices[i], t, face, bary);
      ids.push_back(points.Add(x, face, bary, vtkRemeshPointKind::Line, static_cast<vtkIdType>(l)));
    }
    ids.push_back(cornerPoint(line.Vertices.back()));
  }
  return result;
}
