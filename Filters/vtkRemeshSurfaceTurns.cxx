// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshSurfaceTurns.h"

#include "vtkRemeshHostSurface.h"
#include "vtkRemeshSizingField.h"
#include "vtkRemeshUnionFind.h"
#include "vtkRemeshVector.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace
{
/// Faces in a group from which it averages a scan's noise (fewer: the
/// facets of a coarse tessellation, whose turns are the geometry).
constexpr int FineGroup = 4;
} // namespace

//------------------------------------------------------------------------------
double vtkRemeshSurfaceTurns::CellWidth(const vtkRemeshHostSurface& host, double h)
{
  double extent = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    extent = std::max(extent, host.Bounds[2 * c + 1] - host.Bounds[2 * c]);
  }
  return std::max(0.5 * h, extent / 2.0e6);
}

//------------------------------------------------------------------------------
vtkRemeshSurfaceTurns::Result vtkRemeshSurfaceTurns::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const std::vector<char>& pruned,
  const double origin[3],
  double cell)
{
  using Vec = vtkRemeshVector;
  Result result;
  auto& turns = result.Turns;
  const vtkIdType numberOfFaces = host.GetNumberOfFaces();
  if (!(cell > 0.0) || numberOfFaces == 0)
  {
    return result;
  }
  auto isLineEdge = [&](vtkIdType e)
  {
    const vtkIdType line = features.EdgeLine[e];
    return line >= 0 && (pruned.empty() || !pruned[line]);
  };
  std::vector<vtkIdType> parent(numberOfFaces);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::uint64_t> faceCell(numberOfFaces);
  std::vector<Vec> centroid(numberOfFaces);
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    Vec x(0, 0, 0);
    for (int k = 0; k < 3; ++k)
    {
      x = x + Vec(host.GetPoint(host.Triangles[3 * f + k])) * (1.0 / 3.0);
    }
    centroid[f] = x;
    long ijk[3];
    for (int c = 0; c < 3; ++c)
    {
      ijk[c] = static_cast<long>(std::floor(((&x.x)[c] - origin[c]) / cell));
    }
    faceCell[f] = vtkRemeshSizeGrid::Key(ijk[0], ijk[1], ijk[2]);
  }
  auto smoothPair = [&](vtkIdType e, vtkIdType& f, vtkIdType& g)
  {
    if (isLineEdge(e) || host.EdgeFaces.GetRowSize(e) != 2)
    {
      return false;
    }
    f = host.EdgeFaces.GetRow(e)[0];
    g = host.EdgeFaces.GetRow(e)[1];
    return patches.FacePatch[f] == patches.FacePatch[g];
  };
  for (vtkIdType e = 0; e < host.GetNumberOfEdges(); ++e)
  {
    vtkIdType f, g;
    if (smoothPair(e, f, g) && faceCell[f] == faceCell[g])
    {
      parent[vtkRemeshFindRoot(parent, f)] = vtkRemeshFindRoot(parent, g);
    }
  }
  std::vector<Vec> normal(numberOfFaces, Vec(0, 0, 0)), where(numberOfFaces, Vec(0, 0, 0));
  std::vector<double> area(numberOfFaces, 0.0);
  std::vector<int> members(numberOfFaces, 0);
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    const vtkIdType root = vtkRemeshFindRoot(parent, f);
    ++members[root];
    const double a = host.FaceAreas[f];
    normal[root] = normal[root] + Vec(host.GetFaceNormal(f)) * a;
    where[root] = where[root] + centroid[f] * a;
    area[root] += a;
  }
  for (vtkIdType e = 0; e < host.GetNumberOfEdges(); ++e)
  {
    vtkIdType f, g;
    if (!smoothPair(e, f, g))
    {
      continue;
    }
    f = vtkRemeshFindRoot(parent, f);
    g = vtkRemeshFindRoot(parent, g);
    if (f == g || !(area[f] > 0.0) || !(area[g] > 0.0))
    {
      continue;
    }
    const Vec m = normal[f].Unit(), n = normal[g].Unit();
    const double phi = std::acos(std::max(-1.0, std::min(1.0, m.Dot(n))));
    if (!(phi > 0.0))
    {
      continue;
    }
    const Vec a(host.GetPoint(host.Edges[e][0])), b(host.GetPoint(host.Edges[e][1]));
    const Vec middle = (a + b) * 0.5;
    const double nearest = 2.0 * std::min((where[f] * (1.0 / area[f]) - middle).Norm(),
                                   (where[g] * (1.0 / area[g]) - middle).Norm());
    const bool fine = members[f] >= FineGroup || members[g] >= FineGroup;
    turns.push_back({ e, f, g, phi, std::max(fine ? 0.5 * cell : 1e-3 * cell, nearest) });
  }
  result.FaceGroup.resize(static_cast<std::size_t>(numberOfFaces));
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    result.FaceGroup[f] = vtkRemeshFindRoot(parent, f);
  }
  return result;
}
