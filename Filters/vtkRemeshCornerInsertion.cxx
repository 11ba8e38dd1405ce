// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshCornerInsertion.h"

#include "vtkRemeshHostLocator.h"

#include <algorithm>
#include <array>
#include <limits>

//------------------------------------------------------------------------------
vtkIdType vtkRemeshCornerInsertion::Execute(const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& corners,
  std::size_t first,
  std::vector<vtkIdType>& triangles)
{
  vtkIdType inserted = 0;
  for (const vtkIdType corner : corners)
  {
    if (std::find(triangles.begin() + 3 * first, triangles.end(), corner) != triangles.end())
    {
      continue; // used already
    }
    const std::size_t end = triangles.size() / 3;
    // The closest triangle and the barycentric coordinates there.
    std::size_t best = end;
    double bestDistance = std::numeric_limits<double>::infinity();
    double bary[3] = { 0, 0, 0 };
    const double* x = points.GetPoint(corner);
    for (std::size_t t = first; t < end; ++t)
    {
      double closest[3], weights[3];
      const double distance = vtkRemeshHostLocator::ClosestPointOnTriangle(x,
        points.GetPoint(triangles[3 * t]),
        points.GetPoint(triangles[3 * t + 1]),
        points.GetPoint(triangles[3 * t + 2]),
        closest,
        weights);
      if (distance < bestDistance)
      {
        bestDistance = distance;
        best = t;
        std::copy(weights, weights + 3, bary);
      }
    }
    if (best == end)
    {
      continue;
    }
    vtkIdType* tri = triangles.data() + 3 * best;
    const double tolerance = 1e-6;
    const int heaviest =
      bary[0] >= bary[1] ? (bary[0] >= bary[2] ? 0 : 2) : (bary[1] >= bary[2] ? 1 : 2);
    const int lightest =
      bary[0] <= bary[1] ? (bary[0] <= bary[2] ? 0 : 2) : (bary[1] <= bary[2] ? 1 : 2);
    if (bary[heaviest] > 1.0 - tolerance)
    {
      // At a vertex: the corner takes the place of an interior point.
      const vtkIdType at = tri[heaviest];
      if (points.Kind[at] != vtkRemeshPointKind::Interior)
      {
        continue;
      }
      std::replace(triangles.begin() + 3 * first, triangles.end(), at, corner);
      ++inserted;
      continue;
    }
    if (bary[lightest] < tolerance)
    {
      // On the edge opposite the lightest corner: split both its triangles.
      const vtkIdType a = tri[(lightest + 1) % 3], b = tri[(lightest + 2) % 3];
      const vtkIdType c = tri[lightest];
      std::size_t other = end;
      int opposite = -1;
      for (std::size_t t = first; t < end && other == end; ++t)
      {
        const vtkIdType* u = triangles.data() + 3 * t;
        for (int k = 0; k < 3; ++k)
        {
          if (u[k] == b && u[(k + 1) % 3] == a)
          {
            other = t;
            opposite = (k + 2) % 3;
          }
        }
      }
      tri[0] = a;
      tri[1] = corner;
      tri[2] = c;
      triangles.insert(triangles.end(), { corner, b, c });
      if (other != end)
      {
        vtkIdType* u = triangles.data() + 3 * other;
        const vtkIdType d = u[opposite];
        u[0] = b;
        u[1] = corner;
        u[2] = d;
        triangles.insert(triangles.end(), { corner, a, d });
      }
      ++inserted;
      continue;
    }
    // Inside: three triangles about the corner.
    const vtkIdType a = tri[0], b = tri[1], c = tri[2];
    tri[2] = corner;
    triangles.insert(triangles.end(), { b, c, corner, c, a, corner });
    ++inserted;
  }
  return inserted;
}
