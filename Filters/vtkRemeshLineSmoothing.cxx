// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshLineSmoothing.h"

#include "vtkMath.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshLineDiscretization.h"
#include "vtkRemeshVector.h"

#include <algorithm>
#include <cmath>

namespace
{
using Vec = vtkRemeshVector;
} // namespace

//------------------------------------------------------------------------------
vtkIdType vtkRemeshLineSmoothing::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshLinePoints& lines,
  const std::vector<vtkIdType>& triangles,
  vtkRemeshMeshPoints& points,
  std::vector<char>* near) const
{
  // Triangles of each point.
  const vtkIdType n = points.GetNumberOfPoints();
  if (near)
  {
    near->assign(static_cast<std::size_t>(n), 0);
  }
  std::vector<vtkIdType> offsets(static_cast<std::size_t>(n + 1), 0), incident(triangles.size());
  for (vtkIdType id : triangles)
  {
    ++offsets[id + 1];
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    offsets[i + 1] += offsets[i];
  }
  {
    std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < triangles.size() / 3; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        incident[fill[triangles[3 * t + k]]++] = static_cast<vtkIdType>(t);
      }
    }
  }
  const double sineLimit = std::sin(vtkMath::RadiansFromDegrees(this->Angle));
  auto corner = [&](vtkIdType t, int k, vtkIdType moving, const Vec& x)
  {
    const vtkIdType id = triangles[3 * t + k];
    return id == moving ? x : Vec(points.GetPoint(id));
  };
  // The worst sine around `p` with p at x, or -1 if a triangle turns too far.
  // The angle at p's neighbour along the line (`fixedA`, `fixedB`) in a
  // triangle with the segment between them does not change as p slides
  // along a straight line: it counts only where it gets worse (a line that
  // bends), not as it is (at a corner of an acute sector it is the
  // sector's angle, and would otherwise hide every gain).
  auto worstAround = [&](vtkIdType p, const Vec& x, vtkIdType fixedA, vtkIdType fixedB)
  {
    double worst = 1.0;
    const Vec old(points.GetPoint(p));
    for (vtkIdType i = offsets[p]; i < offsets[p + 1]; ++i)
    {
      const vtkIdType t = incident[i];
      const Vec a = corner(t, 0, p, x), b = corner(t, 1, p, x), c = corner(t, 2, p, x);
      const Vec before = (corner(t, 1, p, old) - corner(t, 0, p, old))
                           .Cross(corner(t, 2, p, old) - corner(t, 0, p, old))
                           .Unit();
      const Vec normal = (b - a).Cross(c - a);
      if (normal.Unit().Dot(before) < 0.5)
      {
        return -1.0;
      }
      const Vec v[3] = { a, b, c };
      const Vec o[3] = { corner(t, 0, p, old), corner(t, 1, p, old), corner(t, 2, p, old) };
      auto sine = [](const Vec* x, int k)
      {
        const Vec u = x[(k + 1) % 3] - x[k], w = x[(k + 2) % 3] - x[k];
        const double lengths = u.Norm() * w.Norm();
        return lengths > 0.0 ? u.Cross(w).Norm() / lengths : 0.0;
      };
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType id = triangles[3 * t + k];
        const double here = sine(v, k);
        if ((id == fixedA || id == fixedB) && here >= sine(o, k) - 1e-9)
        {
          continue;
        }
        worst = std::min(worst, here);
      }
    }
    return worst;
  };

  vtkIdType moves = 0;
  for (int sweep = 0; sweep < this->Sweeps; ++sweep)
  {
    for (std::size_t l = 0; l < lines.Points.size(); ++l)
    {
      const auto& ids = lines.Points[l];
      const auto& line = features.Lines[l];
      if (ids.size() < 3)
      {
        continue;
      }
      // Arc length at the host vertices, and of each line point (found on its
      // segment: the points are in order along the line).
      std::vector<double> at(line.Vertices.size(), 0.0);
      for (std::size_t i = 0; i + 1 < line.Vertices.size(); ++i)
      {
        at[i + 1] = at[i] +
          (Vec(host.GetPoint(line.Vertices[i + 1])) - Vec(host.GetPoint(line.Vertices[i]))).Norm();
      }
      std::vector<double> s(ids.size(), 0.0);
      s.back() = at.back();
      std::size_t segment = 0;
      for (std::size_t k = 1; k + 1 < ids.size(); ++k)
      {
        double t;
        segment = vtkRemeshLineDiscretization::FindSegment(
          host, line, points.GetPoint(ids[k]), segment, 1e-12 * (1.0 + at.back()), t);
        const Vec a(host.GetPoint(line.Vertices[segment]));
        const Vec b(host.GetPoint(line.Vertices[segment + 1]));
        s[k] = at[segment] + t * (b - a).Norm();
      }
      // The point at arc length `target` along the line: its segment and
      // parameter t there.
      auto pointAt = [&](double target, std::size_t& segmentOf, double& t)
      {
        segmentOf = static_cast<std::size_t>(
          std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(at.size()) - 2,
            std::max<std::ptrdiff_t>(
              0, std::upper_bound(at.begin(), at.end(), target) - at.begin() - 1)));
        const double span = at[segmentOf + 1] - at[segmentOf];
        t = span > 0.0 ? std::min(1.0, std::max(0.0, (target - at[segmentOf]) / span)) : 0.0;
        const Vec a(host.GetPoint(line.Vertices[segmentOf]));
        const Vec b(host.GetPoint(line.Vertices[segmentOf + 1]));
        return a + (b - a) * t;
      };
      for (std::size_t k = 1; k + 1 < ids.size(); ++k)
      {
        const vtkIdType p = ids[k];
        if (offsets[p + 1] == offsets[p])
        {
          continue;
        }
        const vtkIdType before = ids[k - 1], after = ids[k + 1];
        const double now = worstAround(p, Vec(points.GetPoint(p)), before, after);
        if (!(now < sineLimit))
        {
          continue;
        }
        double bestWorst = now + 1e-3, bestS = -1.0, t = 0.0;
        std::size_t i = 0;
        Vec x(0, 0, 0);
        for (const double f : { 0.35, 0.42, 0.5, 0.58, 0.65 })
        {
          const double target = s[k - 1] + f * (s[k + 1] - s[k - 1]);
          std::size_t candidateSegment;
          double candidateT;
          const Vec candidate = pointAt(target, candidateSegment, candidateT);
          const double worst = worstAround(p, candidate, before, after);
          if (worst > bestWorst)
          {
            bestWorst = worst;
            bestS = target;
            i = candidateSegment;
            t = candidateT;
            x = candidate;
          }
        }
        if (bestS < 0.0)
        {
          continue;
        }
        std::copy(&x.x, &x.x + 3, points.X.begin() + 3 * p);
        vtkRemeshLineDiscretization::LocateOnEdge(host, line.Edges[i], line.Vertices[i], t,
          points.HostFace[p], points.Bary.data() + 3 * p);
        s[k] = bestS;
        ++moves;
        for (vtkIdType j = offsets[p]; near && j < offsets[p + 1]; ++j)
        {
          for (int c = 0; c < 3; ++c)
          {
            (*near)[triangles[3 * incident[j] + c]] = 1;
          }
        }
      }
    }
  }
  return moves;
}
