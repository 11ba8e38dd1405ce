// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Host-face location (Löhner 1996, §5).
 *
 * The walk: at a face, project the point onto the face's plane and take its
 * barycentric coordinates. If all are non-negative (within a tolerance) the
 * face holds the point. Otherwise the most negative coordinate names the edge
 * the point lies beyond; the walk crosses it when it is a smooth edge of the
 * patch, and keeps the best (closest) face seen. A visited set stops cycles on
 * folded surfaces. Where the walk cannot continue (a patch boundary, a ridge)
 * the closest point of the best face is the answer, provided it lies within
 * WalkAcceptance; else the octree over the patch (vtkCellLocator) answers,
 * and brute force over the patch's faces is the last resort.
 */
#include "vtkRemeshHostLocator.h"

#include "vtkCellArray.h"
#include "vtkCellLocator.h"
#include "vtkDoubleArray.h"
#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRemeshHostSurface.h"

#include <algorithm>
#include <cmath>

namespace
{
double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
}

//------------------------------------------------------------------------------
vtkRemeshHostLocator::vtkRemeshHostLocator(const vtkRemeshHostSurface& host,
  const vtkRemeshPatches& patches,
  vtkIdType patch)
  : Host(host)
  , FacePatch(patches.FacePatch)
  , Patch(patch)
  , Faces(patches.PatchFaces.GetRow(patch),
      patches.PatchFaces.GetRow(patch) + patches.PatchFaces.GetRowSize(patch))
{
}

//------------------------------------------------------------------------------
vtkRemeshHostLocator::~vtkRemeshHostLocator() = default;

//------------------------------------------------------------------------------
const double* vtkRemeshHostLocator::FaceNormal(vtkIdType face) const
{
  return this->Host.GetFaceNormal(face);
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshHostLocator::FacesHolding(
  vtkIdType face, const double bary[3], const vtkIdType*& faces) const
{
  const double tiny = 1e-9;
  int zeros = 0, zero = -1, one = -1;
  for (int k = 0; k < 3; ++k)
  {
    if (bary[k] < tiny)
    {
      ++zeros;
      zero = k;
    }
    else
    {
      one = k;
    }
  }
  faces = nullptr;
  if (zeros == 1)
  {
    // On the edge of the other two corners (edge k joins corners k, k + 1).
    const vtkIdType edge = this->Host.FaceEdges[3 * face + (zero + 1) % 3];
    faces = this->Host.EdgeFaces.GetRow(edge);
    return this->Host.EdgeFaces.GetRowSize(edge);
  }
  if (zeros == 2)
  {
    const vtkIdType vertex = this->Host.Triangles[3 * face + one];
    faces = this->Host.VertexFaces.GetRow(vertex);
    return this->Host.VertexFaces.GetRowSize(vertex);
  }
  return 0;
}

//------------------------------------------------------------------------------
double vtkRemeshHostLocator::Facing(vtkIdType face,
  const double bary[3],
  const double direction[3]) const
{
  double best = Dot(this->Host.GetFaceNormal(face), direction);
  const vtkIdType* faces;
  const vtkIdType count = this->FacesHolding(face, bary, faces);
  for (vtkIdType i = 0; i < count; ++i)
  {
    if (this->FacePatch[faces[i]] == this->Patch)
    {
      best = std::max(best, Dot(this->Host.GetFaceNormal(faces[i]), direction));
    }
  }
  return best;
}

//------------------------------------------------------------------------------
bool vtkRemeshHostLocator::NearerOtherPatch(const double x[3], const vtkRemeshHostPoint& at) const
{
  if (at.Face < 0 || !(at.Distance > 0.0))
  {
    return false;
  }
  const vtkIdType* faces;
  const vtkIdType count = this->FacesHolding(at.Face, at.Bary, faces);
  for (vtkIdType i = 0; i < count; ++i)
  {
    const vtkIdType face = faces[i];
    if (this->FacePatch[face] == this->Patch)
    {
      continue;
    }
    double closest[3], bary[3];
    const vtkIdType* ids = this->Host.Triangles.data() + 3 * face;
    const double distance = ClosestPointOnTriangle(x, this->Host.GetPoint(ids[0]),
      this->Host.GetPoint(ids[1]), this->Host.GetPoint(ids[2]), closest, bary);
    if (distance < 0.5 * at.Distance)
    {
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkRemeshHostLocator::BuildNormals()
{
  this->VertexSlot.assign(this->Host.GetNumberOfPoints(), -1);
  vtkIdType slots = 0;
  for (vtkIdType f : this->Faces)
  {
    for (int k = 0; k < 3; ++k)
    {
      vtkIdType& slot = this->VertexSlot[this->Host.Triangles[3 * f + k]];
      slot = slot < 0 ? slots++ : slot;
    }
  }
  // Vertices on an internal line of the patch: their faces fall into sides,
  // joined across the edges at the vertex that are not on a line.
  const auto inPatch = [this](vtkIdType f) { return this->FacePatch[f] == this->Patch; };
  const auto onLine = [this](vtkIdType e) { return (*this->EdgeLine)[e] >= 0; };
  std::vector<vtkIdType> split;
  if (this->EdgeLine && !this->EdgeLine->empty())
  {
    for (vtkIdType f : this->Faces)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType e = this->Host.FaceEdges[3 * f + k];
        if (onLine(e) && this->Host.EdgeFaces.GetRowSize(e) == 2 &&
            inPatch(this->Host.EdgeFaces.GetRow(e)[0]) &&
            inPatch(this->Host.EdgeFaces.GetRow(e)[1]))
        {
          split.push_back(this->Host.Edges[e][0]);
          split.push_back(this->Host.Edges[e][1]);
        }
      }
    }
    std::sort(split.begin(), split.end());
    split.erase(std::unique(split.begin(), split.end()), split.end());
  }
  std::vector<vtkIdType> side;
  std::vector<std::pair<vtkIdType, vtkIdType>> sides; // side, slot
  for (const vtkIdType v : split)
  {
    this->Host.VertexSides(v, *this->EdgeLine, side);
    // The first side of this patch keeps the vertex's slot; each other side
    // gets its own. (Faces joined across an edge on no line are of one patch.)
    sides.clear();
    const vtkIdType* faces = this->Host.VertexFaces.GetRow(v);
    for (vtkIdType i = 0; i < this->Host.VertexFaces.GetRowSize(v); ++i)
    {
      const vtkIdType f = faces[i];
      if (!inPatch(f))
      {
        continue;
      }
      const vtkIdType r = side[i];
      auto it = std::find_if(
        sides.begin(), sides.end(), [r](const auto& entry) { return entry.first == r; });
      if (it == sides.end())
      {
        sides.emplace_back(r, sides.empty() ? this->VertexSlot[v] : slots++);
        it = sides.end() - 1;
      }
      auto inserted = this->CornerSlots.emplace(f, std::array<vtkIdType, 3>{ { -1, -1, -1 } });
      inserted.first->second[this->Host.Corner(f, v)] = it->second;
    }
  }
  this->VertexNormals.assign(3 * static_cast<std::size_t>(slots), 0.0);
  for (vtkIdType f : this->Faces)
  {
    const double* n = this->Host.GetFaceNormal(f);
    const double area = this->Host.FaceAreas[f];
    vtkIdType slots[3];
    this->Slots(f, slots);
    for (int k = 0; k < 3; ++k)
    {
      double* v = this->VertexNormals.data() + 3 * slots[k];
      for (int c = 0; c < 3; ++c)
      {
        v[c] += area * n[c];
      }
    }
  }
  // Their lengths once here, not at every Normal().
  this->VertexNormalLengths.resize(this->VertexNormals.size() / 3);
  for (std::size_t slot = 0; slot < this->VertexNormalLengths.size(); ++slot)
  {
    const double* v = this->VertexNormals.data() + 3 * slot;
    this->VertexNormalLengths[slot] = std::sqrt(Dot(v, v));
  }
}

//------------------------------------------------------------------------------
void vtkRemeshHostLocator::Slots(vtkIdType face, vtkIdType slots[3]) const
{
  // One look into CornerSlots for the three corners.
  const std::array<vtkIdType, 3>* split = nullptr;
  if (!this->CornerSlots.empty())
  {
    const auto it = this->CornerSlots.find(face);
    split = it != this->CornerSlots.end() ? &it->second : nullptr;
  }
  const vtkIdType* corners = this->Host.Triangles.data() + 3 * face;
  for (int k = 0; k < 3; ++k)
  {
    slots[k] = split && (*split)[k] >= 0 ? (*split)[k] : this->VertexSlot[corners[k]];
  }
}

//------------------------------------------------------------------------------
void vtkRemeshHostLocator::Normal(vtkIdType face, const double bary[3], double normal[3])
{
  if (this->VertexSlot.empty())
  {
    this->BuildNormals();
  }
  const double* own = this->Host.GetFaceNormal(face);
  double sum[3] = { 0, 0, 0 };
  vtkIdType slots[3];
  this->Slots(face, slots);
  for (int k = 0; k < 3; ++k)
  {
    const vtkIdType slot = slots[k];
    if (slot < 0)
    {
      continue; // a face of another patch (should not happen)
    }
    const double* v = this->VertexNormals.data() + 3 * slot;
    const double length = this->VertexNormalLengths[slot];
    for (int c = 0; c < 3 && length > 0.0; ++c)
    {
      sum[c] += bary[k] * v[c] / length;
    }
  }
  const double length = std::sqrt(Dot(sum, sum));
  // A normal that turns against the face's own (a fold) is not trusted.
  if (!(length > 0.0) || Dot(sum, own) <= 0.0)
  {
    normal[0] = own[0];
    normal[1] = own[1];
    normal[2] = own[2];
    return;
  }
  for (int c = 0; c < 3; ++c)
  {
    normal[c] = sum[c] / length;
  }
}

//------------------------------------------------------------------------------
void vtkRemeshHostLocator::Evaluate(vtkIdType face, const double bary[3], double x[3]) const
{
  const vtkIdType* t = this->Host.Triangles.data() + 3 * face;
  for (int k = 0; k < 3; ++k)
  {
    x[k] = bary[0] * this->Host.GetPoint(t[0])[k] + bary[1] * this->Host.GetPoint(t[1])[k] +
           bary[2] * this->Host.GetPoint(t[2])[k];
  }
}

//------------------------------------------------------------------------------
double vtkRemeshHostLocator::ClosestPointOnTriangle(const double p[3],
  const double* a,
  const double* b,
  const double* c,
  double closest[3],
  double bary[3])
{
  // Ericson, Real-Time Collision Detection, 5.1.5: Voronoi regions of the
  // vertices, then the edges, then the interior.
  const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double ac[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const double ap[3] = { p[0] - a[0], p[1] - a[1], p[2] - a[2] };
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  auto finish = [&](double u, double v, double w)
  {
    bary[0] = u;
    bary[1] = v;
    bary[2] = w;
    double d2sum = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      closest[k] = u * a[k] + v * b[k] + w * c[k];
      d2sum += (p[k] - closest[k]) * (p[k] - closest[k]);
    }
    return std::sqrt(d2sum);
  };
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return finish(1, 0, 0);
  }
  const double bp[3] = { p[0] - b[0], p[1] - b[1], p[2] - b[2] };
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return finish(0, 1, 0);
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    return finish(1 - v, v, 0);
  }
  const double cp[3] = { p[0] - c[0], p[1] - c[1], p[2] - c[2] };
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return finish(0, 0, 1);
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    return finish(1 - w, 0, w);
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return finish(0, 1 - w, w);
  }
  const double sum = va + vb + vc;
  if (!(std::fabs(sum) > 0.0))
  {
    return finish(1, 0, 0); // degenerate face: its first corner
  }
  const double v = vb / sum, w = vc / sum;
  return finish(1 - v - w, v, w);
}

//------------------------------------------------------------------------------
bool vtkRemeshHostLocator::Walk(const double x[3], vtkIdType start, vtkRemeshHostPoint& best) const
{
  const auto& host = this->Host;
  vtkIdType face = start;
  best.Distance = VTK_DOUBLE_MAX;
  vtkIdType previous[4] = { -1, -1, -1, -1 };
  for (int step = 0; step < 256; ++step)
  {
    const vtkIdType* t = host.Triangles.data() + 3 * face;
    const double* a = host.GetPoint(t[0]);
    const double* b = host.GetPoint(t[1]);
    const double* c = host.GetPoint(t[2]);
    vtkRemeshHostPoint here;
    here.Face = face;
    here.Distance = ClosestPointOnTriangle(x, a, b, c, here.X, here.Bary);
    if (here.Distance < best.Distance)
    {
      best = here;
    }
    // Barycentric coordinates of the projection onto the face's plane.
    const double* n = host.GetFaceNormal(face);
    double planar[3];
    const double twiceArea = 2.0 * host.FaceAreas[face];
    if (!(twiceArea > 0.0))
    {
      return true; // a degenerate face: keep the best found so far
    }
    for (int k = 0; k < 3; ++k)
    {
      const double* p = host.GetPoint(t[(k + 1) % 3]);
      const double* q = host.GetPoint(t[(k + 2) % 3]);
      const double u[3] = { p[0] - x[0], p[1] - x[1], p[2] - x[2] };
      const double v[3] = { q[0] - x[0], q[1] - x[1], q[2] - x[2] };
      const double cross[3] = {
        u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]
      };
      planar[k] = Dot(cross, n) / twiceArea;
    }
    int worst = 0;
    for (int k = 1; k < 3; ++k)
    {
      worst = planar[k] < planar[worst] ? k : worst;
    }
    if (planar[worst] >= -1e-9)
    {
      return true; // inside this face
    }
    // Beyond the edge opposite corner `worst`: edge (worst + 1) joins corners
    // worst + 1 and worst + 2.
    const int local = (worst + 1) % 3;
    const vtkIdType twin = host.Twins[3 * face + local];
    if (twin < 0 || this->FacePatch[twin / 3] != this->Patch)
    {
      return true; // a boundary of the patch: the best face holds the closest point
    }
    const vtkIdType next = twin / 3;
    if (std::find(previous, previous + 4, next) != previous + 4)
    {
      return true; // cycling on a fold: the best face seen
    }
    previous[step % 4] = face;
    face = next;
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkRemeshHostLocator::BuildOctree()
{
  // The patch's own vertices, renumbered: no VTK object is shared with the
  // locators of other patches, which may build theirs on other threads.
  std::unordered_map<vtkIdType, vtkIdType> compact;
  compact.reserve(this->Faces.size());
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  vtkNew<vtkCellArray> polys;
  polys->AllocateExact(static_cast<vtkIdType>(this->Faces.size()),
    3 * static_cast<vtkIdType>(this->Faces.size()));
  for (vtkIdType f : this->Faces)
  {
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType vertex = this->Host.Triangles[3 * f + k];
      const auto inserted = compact.emplace(vertex, coordinates->GetNumberOfTuples());
      if (inserted.second)
      {
        coordinates->InsertNextTuple(this->Host.GetPoint(vertex));
      }
      ids[k] = inserted.first->second;
    }
    polys->InsertNextCell(3, ids);
  }
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  vtkNew<vtkPolyData> patch;
  patch->SetPoints(points);
  patch->SetPolys(polys);
  this->Octree = vtkSmartPointer<vtkCellLocator>::New();
  this->Octree->SetDataSet(patch);
  this->Octree->SetNumberOfCellsPerBucket(8);
  this->Octree->BuildLocator();
  this->OctreeCell = vtkSmartPointer<vtkGenericCell>::New();
}

//------------------------------------------------------------------------------
vtkRemeshHostPoint vtkRemeshHostLocator::Project(const double x[3], vtkIdType hint)
{
  vtkRemeshHostPoint result;
  if (this->Faces.empty())
  {
    return result;
  }
  if (hint >= 0 && this->FacePatch[hint] == this->Patch && this->Walk(x, hint, result) &&
      result.Distance <= this->WalkAcceptance)
  {
    ++this->QueryCounts.Walks;
    return result;
  }
  if (!this->Octree)
  {
    this->BuildOctree();
  }
  double closest[3], distance2 = 0.0;
  vtkIdType cell = -1;
  int subId = 0;
  this->Octree->FindClosestPoint(x, closest, this->OctreeCell, cell, subId, distance2);
  vtkRemeshHostPoint found;
  if (cell >= 0 && cell < static_cast<vtkIdType>(this->Faces.size()))
  {
    ++this->QueryCounts.Octree;
    found.Face = this->Faces[cell];
  }
  else
  {
    ++this->QueryCounts.BruteForce;
    double bestDistance = VTK_DOUBLE_MAX;
    for (vtkIdType f : this->Faces)
    {
      const vtkIdType* t = this->Host.Triangles.data() + 3 * f;
      double bary[3];
      const double d = ClosestPointOnTriangle(x,
        this->Host.GetPoint(t[0]),
        this->Host.GetPoint(t[1]),
        this->Host.GetPoint(t[2]),
        closest,
        bary);
      if (d < bestDistance)
      {
        bestDistance = d;
        found.Face = f;
      }
    }
  }
  const vtkIdType* t = this->Host.Triangles.data() + 3 * found.Face;
  found.Distance = ClosestPointOnTriangle(x,
    this->Host.GetPoint(t[0]),
    this->Host.GetPoint(t[1]),
    this->Host.GetPoint(t[2]),
    found.X,
    found.Bary);
  // The walk may have found a closer point than the octree (equal distances).
  if (result.Face >= 0 && result.Distance < found.Distance)
  {
    return result;
  }
  return found;
}

//------------------------------------------------------------------------------
vtkRemeshHostPoint vtkRemeshHostLocator::ProjectOnLeft(const double x[3],
  vtkIdType hint,
  const double direction[3])
{
  vtkRemeshHostPoint best = this->Project(x, hint);
  if (best.Face < 0)
  {
    return best;
  }
  double bestLeft = 0.0;
  const vtkIdType* corners = this->Host.Triangles.data() + 3 * best.Face;
  const double tolerance = 1e-6 * std::sqrt(this->Host.FaceAreas[best.Face]) + 1e-300;
  const double reference = best.Distance;
  auto leftness = [&](vtkIdType f)
  {
    const vtkIdType* t = this->Host.Triangles.data() + 3 * f;
    const double* n = this->Host.GetFaceNormal(f);
    double side[3];
    vtkMath::Cross(n, direction, side); // points to the left of the side
    double left = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      const double* p = this->Host.GetPoint(t[k]);
      left += ((p[0] - x[0]) * side[0] + (p[1] - x[1]) * side[1] + (p[2] - x[2]) * side[2]) / 3.0;
    }
    return left;
  };
  bestLeft = leftness(best.Face);
  for (int k = 0; k < 3; ++k)
  {
    const vtkIdType* faces = this->Host.VertexFaces.GetRow(corners[k]);
    const vtkIdType count = this->Host.VertexFaces.GetRowSize(corners[k]);
    for (vtkIdType i = 0; i < count; ++i)
    {
      const vtkIdType f = faces[i];
      if (f == best.Face || this->FacePatch[f] != this->Patch)
      {
        continue;
      }
      const vtkIdType* t = this->Host.Triangles.data() + 3 * f;
      vtkRemeshHostPoint candidate;
      candidate.Face = f;
      candidate.Distance = ClosestPointOnTriangle(x,
        this->Host.GetPoint(t[0]),
        this->Host.GetPoint(t[1]),
        this->Host.GetPoint(t[2]),
        candidate.X,
        candidate.Bary);
      if (candidate.Distance > reference + tolerance)
      {
        continue;
      }
      const double left = leftness(f);
      if (left > bestLeft)
      {
        bestLeft = left;
        best = candidate;
      }
    }
  }
  return best;
}
