// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestChecks.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkFieldData.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace
{
using Edge = std::pair<vtkIdType, vtkIdType>;
Edge MakeEdge(vtkIdType a, vtkIdType b)
{
  return a < b ? Edge(a, b) : Edge(b, a);
}

// Edge -> (face, runs from smaller to larger vertex) for every face on it.
std::map<Edge, std::vector<std::pair<vtkIdType, bool>>> EdgeFaces(vtkPolyData* surface)
{
  std::map<Edge, std::vector<std::pair<vtkIdType, bool>>> edges;
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = ids[k], b = ids[(k + 1) % n];
      edges[MakeEdge(a, b)].emplace_back(it->GetCurrentCellId(), a < b);
    }
  }
  return edges;
}
}

namespace RemeshTestChecks
{
void MessageCounter::Execute(vtkObject*, unsigned long event, void* data)
{
  if (event == vtkCommand::ErrorEvent)
  {
    ++this->Errors;
  }
  else
  {
    ++this->Warnings;
  }
  this->Last = data ? static_cast<const char*>(data) : "";
  this->All += this->Last + "\n";
  if (this->First.empty())
  {
    this->First = this->Last;
  }
}

void MessageCounter::Watch(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this);
  object->AddObserver(vtkCommand::WarningEvent, this);
}

double Count(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : -1.0;
}

double TriangleQuality(const double a[3], const double b[3], const double c[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  double n[3];
  vtkMath::Cross(u, v, n);
  const double sum = vtkMath::Distance2BetweenPoints(a, b) + vtkMath::Distance2BetweenPoints(b, c) +
                     vtkMath::Distance2BetweenPoints(c, a);
  return 2.0 * std::sqrt(3.0) * vtkMath::Norm(n) / sum;
}

Run Update(vtkAlgorithm* filter)
{
  vtkNew<MessageCounter> messages;
  messages->Watch(filter);
  messages->Watch(filter->GetExecutive());
  filter->Update();
  Run result;
  result.Mesh = vtkSmartPointer<vtkPolyData>::New();
  result.Mesh->DeepCopy(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0)));
  result.Errors = messages->Errors;
  result.Message = messages->First;
  result.Messages = messages->All;
  return result;
}

std::string CheckDecomposition(vtkPolyData* surface, vtkPolyData* lines)
{
  if (surface->GetNumberOfCells() == 0)
  {
    return "empty surface";
  }
  if (surface->GetNumberOfPolys() != surface->GetNumberOfCells())
  {
    return "the surface has cells that are not polygons";
  }
  vtkDataArray* patch = surface->GetCellData()->GetArray("PatchId");
  if (!patch || patch->GetNumberOfTuples() != surface->GetNumberOfCells())
  {
    return "no PatchId with one value per cell";
  }
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    if (it->GetCurrentCell()->GetNumberOfIds() != 3)
    {
      return "cell " + std::to_string(it->GetCurrentCellId()) + " is not a triangle";
    }
    if (patch->GetTuple1(it->GetCurrentCellId()) < 0)
    {
      return "cell " + std::to_string(it->GetCurrentCellId()) + " has no patch";
    }
  }
  std::set<Edge> lineEdges;
  vtkDataArray* corner = surface->GetPointData()->GetArray("Corner");
  auto lit = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  for (lit->GoToFirstCell(); !lit->IsDoneWithTraversal(); lit->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    lit->GetCurrentCell(n, ids);
    if (n < 2)
    {
      return "line " + std::to_string(lit->GetCurrentCellId()) + " has fewer than two points";
    }
    if (!corner || corner->GetTuple1(ids[0]) == 0 || corner->GetTuple1(ids[n - 1]) == 0)
    {
      return "line " + std::to_string(lit->GetCurrentCellId()) + " does not end at corners";
    }
    for (vtkIdType k = 0; k + 1 < n; ++k)
    {
      lineEdges.insert(MakeEdge(ids[k], ids[k + 1]));
    }
  }
  for (const auto& entry : EdgeFaces(surface))
  {
    const auto& faces = entry.second;
    bool mixed = false;
    for (const auto& face : faces)
    {
      mixed = mixed || patch->GetTuple1(face.first) != patch->GetTuple1(faces[0].first);
    }
    if ((mixed || faces.size() != 2) && lineEdges.count(entry.first) == 0)
    {
      return "edge (" + std::to_string(entry.first.first) + ", " +
             std::to_string(entry.first.second) + ") " +
             (mixed ? "separates two patches" : "is a boundary or non-manifold edge") +
             " but lies on no line";
    }
  }
  return "";
}

bool IsConsistentlyOriented(vtkPolyData* surface)
{
  for (const auto& entry : EdgeFaces(surface))
  {
    if (entry.second.size() == 2 && entry.second[0].second == entry.second[1].second)
    {
      return false;
    }
  }
  return true;
}

vtkIdType CountBoundaryEdges(vtkPolyData* surface)
{
  vtkIdType count = 0;
  for (const auto& entry : EdgeFaces(surface))
  {
    count += entry.second.size() == 1 ? 1 : 0;
  }
  return count;
}

vtkIdType CountNonManifoldEdges(vtkPolyData* surface)
{
  vtkIdType count = 0;
  for (const auto& entry : EdgeFaces(surface))
  {
    count += entry.second.size() > 2 ? 1 : 0;
  }
  return count;
}

std::vector<double> Coordinates(vtkPolyData* surface)
{
  std::vector<double> points(3 * static_cast<std::size_t>(surface->GetNumberOfPoints()));
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    surface->GetPoint(p, points.data() + 3 * p);
  }
  return points;
}
}
