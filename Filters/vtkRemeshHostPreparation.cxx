// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Preparing the host surface.
 *
 * The regridder needs a plain triangulation with shared vertices. Real files
 * are polygon soups (STL), carry quads and n-gons (OBJ, PLY), strips (VTK),
 * repeated or collapsed faces, and coordinates written in float32 so that one
 * vertex shows up as several points a rounding error apart.
 *
 * Passes:
 *   1. triangulate every polygon and strip, remembering the input cell id;
 *   2. merge points: points are bucketed on a grid of cells 64 tolerances
 *      wide and sorted by bucket; inside a bucket a leader clustering merges
 *      each point with the first earlier leader within the tolerance; a point
 *      closer than the tolerance to a bucket face also looks at the leaders of
 *      the buckets across that face, and clusters that meet are united (the
 *      smallest input id represents the cluster, so the result is independent
 *      of the order of work);
 *   3. drop faces with a repeated vertex, a zero area or the vertex set of an
 *      earlier face (found per smallest vertex, so no global sort is needed);
 *   4. compact the points that faces use, numbered in the order of first use.
 */
#include "vtkRemeshHostPreparation.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkRemeshUnionFind.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace
{
//------------------------------------------------------------------------------
struct BucketedPoint
{
  std::uint64_t Key;
  vtkIdType Id;
  bool operator<(const BucketedPoint& other) const
  {
    return this->Key < other.Key || (this->Key == other.Key && this->Id < other.Id);
  }
};

//------------------------------------------------------------------------------
// Stable least-significant-digit radix sort on the 60-bit keys (four passes of
// 15 bits): linear, and ties keep their (ascending id) order.
void RadixSort(std::vector<BucketedPoint>& items)
{
  std::vector<BucketedPoint> buffer(items.size());
  std::vector<std::size_t> histogram(1 << 15);
  for (int pass = 0; pass < 4; ++pass)
  {
    const int shift = 15 * pass;
    std::fill(histogram.begin(), histogram.end(), 0);
    for (const auto& item : items)
    {
      ++histogram[(item.Key >> shift) & 0x7fff];
    }
    std::size_t sum = 0;
    for (auto& count : histogram)
    {
      const std::size_t c = count;
      count = sum;
      sum += c;
    }
    for (const auto& item : items)
    {
      buffer[histogram[(item.Key >> shift) & 0x7fff]++] = item;
    }
    items.swap(buffer);
  }
}

//------------------------------------------------------------------------------
double Distance2(const double* p, const double* q)
{
  const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return dx * dx + dy * dy + dz * dz;
}

//------------------------------------------------------------------------------
// 0 if every id of the cell names a finite point, -1 if one is out of range,
// 1 if one names a point with a NaN or infinite coordinate.
int Usable(const vtkIdType* ids,
  vtkIdType n,
  vtkIdType numberOfPoints,
  const std::vector<char>& finite)
{
  int result = 0;
  for (vtkIdType k = 0; k < n; ++k)
  {
    if (ids[k] < 0 || ids[k] >= numberOfPoints)
    {
      return -1;
    }
    result = finite[ids[k]] ? result : 1;
  }
  return result;
}

//------------------------------------------------------------------------------
// Splits the polygon (ids, n > 3) into triangles appended to `out`.
void TriangulatePolygon(const double* points,
  const vtkIdType* ids,
  vtkIdType n,
  vtkPolygon* polygon,
  vtkIdList* triangleIds,
  std::vector<vtkIdType>& out)
{
  if (n == 4)
  {
    // Split along the shorter diagonal: the better of the two triangle pairs
    // for the (nearly planar) quads that OBJ and PLY files carry.
    const double d02 = Distance2(points + 3 * ids[0], points + 3 * ids[2]);
    const double d13 = Distance2(points + 3 * ids[1], points + 3 * ids[3]);
    const int s = d02 <= d13 ? 0 : 1;
    const vtkIdType a = ids[s], b = ids[s + 1], c = ids[s + 2], d = ids[(s + 3) % 4];
    out.insert(out.end(), { a, b, c, a, c, d });
    return;
  }
  polygon->GetPoints()->SetNumberOfPoints(n);
  polygon->GetPointIds()->SetNumberOfIds(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    polygon->GetPoints()->SetPoint(i, points + 3 * ids[i]);
    polygon->GetPointIds()->SetId(i, i);
  }
  triangleIds->Reset();
  if (polygon->Triangulate(triangleIds) && triangleIds->GetNumberOfIds() == 3 * (n - 2))
  {
    for (vtkIdType i = 0; i < triangleIds->GetNumberOfIds(); ++i)
    {
      out.push_back(ids[triangleIds->GetId(i)]);
    }
    return;
  }
  // Ear cutting fails on self-overlapping polygons; a fan keeps the faces.
  for (vtkIdType i = 1; i + 1 < n; ++i)
  {
    out.insert(out.end(), { ids[0], ids[i], ids[i + 1] });
  }
}

//------------------------------------------------------------------------------
// Per point: the smallest input id of the points it merges with (itself if none).
std::vector<vtkIdType> MergePoints(const std::vector<double>& points,
  const std::vector<char>& finite,
  const std::array<double, 6>& bounds,
  double tolerance)
{
  const vtkIdType n = static_cast<vtkIdType>(points.size() / 3);
  std::vector<vtkIdType> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                                    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                                    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (n == 0 || !(diagonal > 0.0))
  {
    // All points coincide (or there are none): one cluster.
    vtkIdType first = -1;
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (finite[i])
      {
        first = first < 0 ? i : first;
        parent[i] = first;
      }
    }
    return parent;
  }

  // Buckets at least 64 tolerances wide (few points need a neighbour look-up)
  // and at most 2^20 per axis (keys fit 60 bits).
  const double bucket = std::max(64.0 * tolerance, diagonal / 1048575.0);
  const double tolerance2 = tolerance * tolerance;
  const double inverse = 1.0 / bucket;
  auto bucketIndex = [&](double x, int axis)
  {
    // x >= bounds[2 * axis], so truncation is the floor.
    return static_cast<std::uint64_t>(
      std::min(1048575.0, std::max(0.0, (x - bounds[2 * axis]) * inverse)));
  };
  auto makeKey = [](std::uint64_t i, std::uint64_t j, std::uint64_t k)
  { return (i << 40) | (j << 20) | k; };

  std::vector<BucketedPoint> order;
  order.reserve(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (finite[i])
    {
      const double* p = points.data() + 3 * i;
      order.push_back(
        { makeKey(bucketIndex(p[0], 0), bucketIndex(p[1], 1), bucketIndex(p[2], 2)), i });
    }
  }
  RadixSort(order); // ids were pushed ascending, so ties stay ascending

  // Pass 1: leader clustering inside each bucket.
  std::vector<vtkIdType> leaderOf(n, -1);
  std::vector<vtkIdType> leaders; // leaders of all buckets, grouped by bucket
  std::vector<std::uint64_t> bucketKeys;
  std::vector<vtkIdType> bucketStart;
  for (std::size_t begin = 0; begin < order.size();)
  {
    std::size_t end = begin;
    while (end < order.size() && order[end].Key == order[begin].Key)
    {
      ++end;
    }
    const vtkIdType firstLeader = static_cast<vtkIdType>(leaders.size());
    for (std::size_t k = begin; k < end; ++k)
    {
      const vtkIdType id = order[k].Id;
      vtkIdType found = -1;
      for (std::size_t l = firstLeader; l < leaders.size(); ++l)
      {
        if (Distance2(points.data() + 3 * id, points.data() + 3 * leaders[l]) <= tolerance2)
        {
          found = leaders[l];
          break;
        }
      }
      if (found < 0)
      {
        leaders.push_back(id);
        found = id;
      }
      leaderOf[id] = found;
      parent[id] = found; // ids ascend inside a bucket: the leader is the smallest
    }
    bucketKeys.push_back(order[begin].Key);
    bucketStart.push_back(firstLeader);
    begin = end;
  }
  bucketStart.push_back(static_cast<vtkIdType>(leaders.size()));

  // Pass 2: leaders near a bucket face meet the leaders across that face.
  if (tolerance > 0.0)
  {
    for (vtkIdType l = 0; l < static_cast<vtkIdType>(leaders.size()); ++l)
    {
      const vtkIdType id = leaders[l];
      const double* p = points.data() + 3 * id;
      std::int64_t index[3];
      int low[3], high[3];
      for (int axis = 0; axis < 3; ++axis)
      {
        index[axis] = static_cast<std::int64_t>(bucketIndex(p[axis], axis));
        const double local = p[axis] - bounds[2 * axis] - static_cast<double>(index[axis]) * bucket;
        low[axis] = (local <= tolerance && index[axis] > 0) ? -1 : 0;
        high[axis] = (bucket - local <= tolerance && index[axis] < 1048575) ? 1 : 0;
      }
      if (low[0] == 0 && low[1] == 0 && low[2] == 0 && high[0] == 0 && high[1] == 0 && high[2] == 0)
      {
        continue;
      }
      for (int di = low[0]; di <= high[0]; ++di)
      {
        for (int dj = low[1]; dj <= high[1]; ++dj)
        {
          for (int dk = low[2]; dk <= high[2]; ++dk)
          {
            if (di == 0 && dj == 0 && dk == 0)
            {
              continue;
            }
            const std::uint64_t key = makeKey(static_cast<std::uint64_t>(index[0] + di),
              static_cast<std::uint64_t>(index[1] + dj),
              static_cast<std::uint64_t>(index[2] + dk));
            auto it = std::lower_bound(bucketKeys.begin(), bucketKeys.end(), key);
            if (it == bucketKeys.end() || *it != key)
            {
              continue;
            }
            const std::size_t b = static_cast<std::size_t>(it - bucketKeys.begin());
            for (vtkIdType m = bucketStart[b]; m < bucketStart[b + 1]; ++m)
            {
              if (Distance2(p, points.data() + 3 * leaders[m]) <= tolerance2)
              {
                vtkRemeshUnite(parent, id, leaders[m]);
              }
            }
          }
        }
      }
    }
  }
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (finite[i])
    {
      parent[i] = vtkRemeshFindRoot(parent, leaderOf[i]);
    }
  }
  return parent;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshPreparedSurface vtkRemeshHostPreparation::Execute(vtkPolyData* input) const
{
  vtkRemeshPreparedSurface result;
  auto& counts = result.Counts;
  if (!input || !input->GetPoints())
  {
    result.Status = { false, "the input has no points" };
    return result;
  }

  // Points in double, with the finite ones flagged.
  const vtkIdType numberOfInputPoints = input->GetNumberOfPoints();
  counts.InputPoints = numberOfInputPoints;
  counts.InputCells = input->GetNumberOfCells();
  std::vector<double> inputPoints(3 * static_cast<std::size_t>(numberOfInputPoints));
  std::vector<char> finite(numberOfInputPoints, 1);
  {
    vtkPoints* points = input->GetPoints();
    for (vtkIdType i = 0; i < numberOfInputPoints; ++i)
    {
      double* p = inputPoints.data() + 3 * i;
      points->GetPoint(i, p);
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      {
        finite[i] = 0;
        ++counts.NonFinitePoints;
      }
    }
  }

  // 1. Triangulate.
  std::vector<vtkIdType> triangles;
  std::vector<vtkIdType> faceToCell;
  triangles.reserve(3 * static_cast<std::size_t>(input->GetNumberOfPolys()));
  faceToCell.reserve(static_cast<std::size_t>(input->GetNumberOfPolys()));
  const vtkIdType polyOffset = input->GetNumberOfVerts() + input->GetNumberOfLines();
  const vtkIdType stripOffset = polyOffset + input->GetNumberOfPolys();
  counts.SkippedVertices = input->GetNumberOfVerts();
  counts.SkippedLines = input->GetNumberOfLines();
  {
    vtkNew<vtkPolygon> polygon;
    vtkNew<vtkIdList> triangleIds;
    // A cell is used if it has three points or more, all existing and finite.
    auto accept = [&](const vtkIdType* ids, vtkIdType n)
    {
      if (n < 3)
      {
        ++counts.DegenerateFaces;
        return false;
      }
      const int usable = Usable(ids, n, numberOfInputPoints, finite);
      if (usable != 0)
      {
        ++(usable < 0 ? counts.InvalidFaces : counts.NonFiniteFaces);
        return false;
      }
      return true;
    };
    auto it = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      it->GetCurrentCell(n, ids);
      const vtkIdType cell = polyOffset + it->GetCurrentCellId();
      if (!accept(ids, n))
      {
        continue;
      }
      const std::size_t before = triangles.size();
      if (n == 3)
      {
        triangles.insert(triangles.end(), ids, ids + 3);
      }
      else
      {
        TriangulatePolygon(inputPoints.data(), ids, n, polygon, triangleIds, triangles);
        ++counts.TriangulatedPolygons;
      }
      faceToCell.resize(faceToCell.size() + (triangles.size() - before) / 3, cell);
    }
    auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
    for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell())
    {
      vtkIdType n;
      const vtkIdType* ids;
      strips->GetCurrentCell(n, ids);
      const vtkIdType cell = stripOffset + strips->GetCurrentCellId();
      if (!accept(ids, n))
      {
        continue;
      }
      ++counts.TriangulatedStrips;
      for (vtkIdType k = 0; k + 2 < n; ++k)
      {
        // Every other triangle of a strip is wound the other way.
        if (k % 2 == 0)
        {
          triangles.insert(triangles.end(), { ids[k], ids[k + 1], ids[k + 2] });
        }
        else
        {
          triangles.insert(triangles.end(), { ids[k + 1], ids[k], ids[k + 2] });
        }
        faceToCell.push_back(cell);
      }
    }
  }

  counts.InputTriangles = static_cast<vtkIdType>(triangles.size() / 3);

  // Bounds of the points that faces use.
  std::vector<char> used(numberOfInputPoints, 0);
  for (vtkIdType id : triangles)
  {
    used[id] = 1;
  }
  auto& bounds = result.Bounds;
  bounds = { { VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX } };
  bool any = false;
  for (vtkIdType i = 0; i < numberOfInputPoints; ++i)
  {
    if (used[i])
    {
      any = true;
      const double* p = inputPoints.data() + 3 * i;
      for (int a = 0; a < 3; ++a)
      {
        bounds[2 * a] = std::min(bounds[2 * a], p[a]);
        bounds[2 * a + 1] = std::max(bounds[2 * a + 1], p[a]);
      }
    }
  }
  if (!any)
  {
    bounds = { { 0, 0, 0, 0, 0, 0 } };
    result.Status = { false, "the input has no polygons or triangle strips to remesh" };
    return result;
  }
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
                                    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
                                    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  // 2. Merge points (only those faces use take part).
  std::vector<vtkIdType> representative(numberOfInputPoints);
  if (this->RelativeMergeTolerance >= 0.0)
  {
    result.MergeTolerance = this->RelativeMergeTolerance * diagonal;
    std::vector<char> mergeable(numberOfInputPoints);
    for (vtkIdType i = 0; i < numberOfInputPoints; ++i)
    {
      mergeable[i] = finite[i] && used[i];
    }
    representative = MergePoints(inputPoints, mergeable, bounds, result.MergeTolerance);
  }
  else
  {
    std::iota(representative.begin(), representative.end(), 0);
  }
  for (vtkIdType& id : triangles)
  {
    id = representative[id];
  }

  // 3. Drop degenerate faces.
  const vtkIdType numberOfTriangles = static_cast<vtkIdType>(triangles.size() / 3);
  std::vector<char> keep(numberOfTriangles, 1);
  for (vtkIdType f = 0; f < numberOfTriangles; ++f)
  {
    const vtkIdType* t = triangles.data() + 3 * f;
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0])
    {
      keep[f] = 0;
      ++counts.DegenerateFaces;
      continue;
    }
    const double* a = inputPoints.data() + 3 * t[0];
    const double* b = inputPoints.data() + 3 * t[1];
    const double* c = inputPoints.data() + 3 * t[2];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = {
      u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
    };
    const double twiceArea2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    const double longest2 = std::max({ Distance2(a, b), Distance2(b, c), Distance2(c, a) });
    const double tolerance = this->RelativeAreaTolerance * longest2;
    if (twiceArea2 <= tolerance * tolerance)
    {
      keep[f] = 0;
      ++counts.DegenerateFaces;
    }
  }

  // Duplicates: bucket the kept faces by their smallest vertex, compare sets.
  {
    auto sortedFace = [&](vtkIdType f)
    {
      std::array<vtkIdType, 3> t{
        { triangles[3 * f], triangles[3 * f + 1], triangles[3 * f + 2] }
      };
      if (t[0] > t[1])
      {
        std::swap(t[0], t[1]);
      }
      if (t[1] > t[2])
      {
        std::swap(t[1], t[2]);
      }
      if (t[0] > t[1])
      {
        std::swap(t[0], t[1]);
      }
      return t;
    };
    std::vector<vtkIdType> offsets(numberOfInputPoints + 1, 0);
    for (vtkIdType f = 0; f < numberOfTriangles; ++f)
    {
      if (keep[f])
      {
        ++offsets[sortedFace(f)[0] + 1];
      }
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<vtkIdType> bucketFaces(offsets.back());
    {
      std::vector<vtkIdType> fill(offsets.begin(), offsets.end() - 1);
      for (vtkIdType f = 0; f < numberOfTriangles; ++f)
      {
        if (keep[f])
        {
          bucketFaces[fill[sortedFace(f)[0]]++] = f;
        }
      }
    }
    for (vtkIdType v = 0; v < numberOfInputPoints; ++v)
    {
      // Buckets are tiny (the faces whose smallest vertex is v).
      for (vtkIdType i = offsets[v] + 1; i < offsets[v + 1]; ++i)
      {
        const vtkIdType f = bucketFaces[i];
        const auto face = sortedFace(f);
        for (vtkIdType j = offsets[v]; j < i; ++j)
        {
          const vtkIdType g = bucketFaces[j];
          if (keep[g] && sortedFace(g) == face)
          {
            keep[f] = 0;
            ++counts.DuplicateFaces;
            break;
          }
        }
      }
    }
  }

  // 4. Compact points and faces. Points are numbered in the order faces first
  // use them: neighbouring faces then share nearby vertex ids, which keeps
  // every later pass that walks from vertices to faces cache friendly.
  std::vector<vtkIdType> newId(numberOfInputPoints, -1);
  vtkIdType numberOfPoints = 0;
  for (vtkIdType f = 0; f < numberOfTriangles; ++f)
  {
    if (keep[f])
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType id = triangles[3 * f + k];
        if (newId[id] < 0)
        {
          newId[id] = numberOfPoints++;
        }
      }
    }
  }
  result.PointToInputPoint.resize(numberOfPoints);
  result.Points.resize(3 * static_cast<std::size_t>(numberOfPoints));
  for (vtkIdType i = 0; i < numberOfInputPoints; ++i)
  {
    if (newId[i] >= 0)
    {
      result.PointToInputPoint[newId[i]] = i;
      std::copy(inputPoints.begin() + 3 * i,
        inputPoints.begin() + 3 * i + 3,
        result.Points.begin() + 3 * newId[i]);
    }
  }
  for (vtkIdType i = 0; i < numberOfInputPoints; ++i)
  {
    if (used[i] && representative[i] != i)
    {
      ++counts.MergedPoints;
    }
  }
  // Kept faces move to the front of the work arrays, which become the result.
  vtkIdType kept = 0;
  for (vtkIdType f = 0; f < numberOfTriangles; ++f)
  {
    if (keep[f])
    {
      for (int k = 0; k < 3; ++k)
      {
        triangles[3 * kept + k] = newId[triangles[3 * f + k]];
      }
      faceToCell[kept++] = faceToCell[f];
    }
  }
  triangles.resize(3 * static_cast<std::size_t>(kept));
  faceToCell.resize(static_cast<std::size_t>(kept));
  result.Triangles = std::move(triangles);
  result.FaceToInputCell = std::move(faceToCell);
  if (result.Triangles.empty())
  {
    result.Status = { false, "no usable triangle is left: every face of the input is degenerate" };
  }
  return result;
}
