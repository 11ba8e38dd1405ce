// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * The bridge between VTK data objects and the stage structs. Arrays are
 * filled through raw pointers (one pass each), data of the input is carried
 * over with one CopyData call per attribute set.
 */
#include "vtkRemeshSurfaceOutput.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRemeshHostSurface.h"
#include "vtkSmartPointer.h"
#include "vtkStaticPointLocator.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace
{
//------------------------------------------------------------------------------
void AddCount(vtkFieldData* fieldData, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fieldData->AddArray(array);
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkIntArray> MakeIntArray(const char* name, vtkIdType size)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(size);
  return array;
}
} // namespace

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPoints> vtkRemeshSurfaceOutput::HostPoints(const vtkRemeshHostSurface& host)
{
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(host.GetNumberOfPoints());
  std::copy(host.Points.begin(), host.Points.end(), coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  return points;
}

//------------------------------------------------------------------------------
bool vtkRemeshSurfaceOutput::RegionLabels(vtkPolyData* input,
  const char* name,
  const vtkRemeshPreparedSurface& prepared,
  std::vector<int>& labels,
  std::string& message)
{
  vtkDataArray* array = input->GetCellData()->GetArray(name);
  if (!array)
  {
    message = std::string("the input has no numeric cell array named '") + name + "'";
    return false;
  }
  if (array->GetNumberOfComponents() != 1)
  {
    message = std::string("the region array '") + name + "' has " +
              std::to_string(array->GetNumberOfComponents()) + " components; it needs one";
    return false;
  }
  labels.resize(prepared.FaceToInputCell.size());
  for (std::size_t f = 0; f < labels.size(); ++f)
  {
    labels[f] = static_cast<int>(std::lround(array->GetComponent(prepared.FaceToInputCell[f], 0)));
  }
  return true;
}

//------------------------------------------------------------------------------
std::vector<std::array<vtkIdType, 2>> vtkRemeshSurfaceOutput::MatchUserEdges(vtkPolyData* lines,
  const vtkRemeshHostSurface& host,
  double tolerance)
{
  std::vector<std::array<vtkIdType, 2>> pairs;
  if (!lines || !lines->GetPoints() || lines->GetNumberOfLines() == 0)
  {
    return pairs;
  }
  vtkNew<vtkPolyData> hostPoints;
  hostPoints->SetPoints(HostPoints(host));
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(hostPoints);
  locator->BuildLocator();
  const double* b = host.Bounds.data();
  const double diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  const double tolerance2 = std::pow(std::max(tolerance, 1e-6 * diagonal), 2);
  std::vector<vtkIdType> match(lines->GetNumberOfPoints(), -2);
  auto matchPoint = [&](vtkIdType id)
  {
    if (match[id] == -2)
    {
      double p[3];
      lines->GetPoint(id, p);
      const vtkIdType closest = locator->FindClosestPoint(p);
      const double* q = closest >= 0 ? host.GetPoint(closest) : p;
      const double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                        (p[2] - q[2]) * (p[2] - q[2]);
      match[id] = (closest >= 0 && d2 <= tolerance2) ? closest : -1;
    }
    return match[id];
  };
  auto it = vtk::TakeSmartPointer(lines->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    for (vtkIdType i = 0; i + 1 < n; ++i)
    {
      pairs.push_back({ { matchPoint(ids[i]), matchPoint(ids[i + 1]) } });
    }
  }
  return pairs;
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceOutput::WriteSurface(vtkPolyData* input,
  const vtkRemeshPreparedSurface& prepared,
  const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  vtkPolyData* output)
{
  const vtkIdType numberOfPoints = host.GetNumberOfPoints();
  const vtkIdType numberOfFaces = host.GetNumberOfFaces();
  output->SetPoints(HostPoints(host));

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfTuples(numberOfFaces + 1);
  vtkIdType* o = offsets->GetPointer(0);
  for (vtkIdType f = 0; f <= numberOfFaces; ++f)
  {
    o[f] = 3 * f;
  }
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfTuples(3 * numberOfFaces);
  std::copy(host.Triangles.begin(), host.Triangles.end(), connectivity->GetPointer(0));
  vtkNew<vtkCellArray> polys;
  polys->SetData(offsets, connectivity);
  output->SetPolys(polys);

  // Input data: cells from the cell each face came from, points from the
  // input point each prepared point stands for.
  vtkNew<vtkIdList> from;
  vtkNew<vtkIdList> to;
  if (input->GetCellData()->GetNumberOfArrays() > 0)
  {
    from->SetNumberOfIds(numberOfFaces);
    to->SetNumberOfIds(numberOfFaces);
    for (vtkIdType f = 0; f < numberOfFaces; ++f)
    {
      from->SetId(f, prepared.FaceToInputCell[f]);
      to->SetId(f, f);
    }
    output->GetCellData()->CopyAllocate(input->GetCellData(), numberOfFaces);
    output->GetCellData()->CopyData(input->GetCellData(), from, to);
  }
  if (input->GetPointData()->GetNumberOfArrays() > 0)
  {
    from->SetNumberOfIds(numberOfPoints);
    to->SetNumberOfIds(numberOfPoints);
    for (vtkIdType p = 0; p < numberOfPoints; ++p)
    {
      from->SetId(p, prepared.PointToInputPoint[p]);
      to->SetId(p, p);
    }
    output->GetPointData()->CopyAllocate(input->GetPointData(), numberOfPoints);
    output->GetPointData()->CopyData(input->GetPointData(), from, to);
  }

  auto patchIds = MakeIntArray("PatchId", numberOfFaces);
  vtkNew<vtkIdTypeArray> inputCells;
  inputCells->SetName("InputCellId");
  inputCells->SetNumberOfTuples(numberOfFaces);
  for (vtkIdType f = 0; f < numberOfFaces; ++f)
  {
    patchIds->SetValue(f, static_cast<int>(patches.FacePatch[f]));
    inputCells->SetValue(f, prepared.FaceToInputCell[f]);
  }
  output->GetCellData()->AddArray(patchIds);
  output->GetCellData()->AddArray(inputCells);
  output->GetCellData()->SetActiveScalars("PatchId");

  vtkNew<vtkUnsignedCharArray> corners;
  corners->SetName("Corner");
  corners->SetNumberOfTuples(numberOfPoints);
  std::copy(features.CornerReasons.begin(), features.CornerReasons.end(), corners->GetPointer(0));
  output->GetPointData()->AddArray(corners);
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceOutput::WriteLines(const vtkRemeshFeatures& features,
  vtkPoints* points,
  vtkPolyData* output)
{
  std::vector<std::vector<vtkIdType>> vertices;
  for (const vtkRemeshLine& line : features.Lines)
  {
    vertices.push_back(line.Vertices);
  }
  WriteMeshLines(features, vertices, points, output);
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshSurfaceOutput::WriteMeshLines(const vtkRemeshFeatures& features,
  const std::vector<std::vector<vtkIdType>>& linePoints,
  vtkPoints* points,
  vtkPolyData* output)
{
  output->SetPoints(points);
  vtkIdType numberOfLines = 0;
  for (const auto& ids : linePoints)
  {
    numberOfLines += ids.size() >= 2 ? 1 : 0;
  }
  vtkNew<vtkCellArray> cells;
  auto lineIds = MakeIntArray("LineId", numberOfLines);
  auto kinds = MakeIntArray("LineKind", numberOfLines);
  auto closed = MakeIntArray("Closed", numberOfLines);
  auto internal = MakeIntArray("Internal", numberOfLines);
  auto patchA = MakeIntArray("PatchA", numberOfLines);
  auto patchB = MakeIntArray("PatchB", numberOfLines);
  vtkIdType cell = 0;
  for (std::size_t l = 0; l < linePoints.size() && l < features.Lines.size(); ++l)
  {
    const auto& ids = linePoints[l];
    if (ids.size() < 2)
    {
      continue;
    }
    const vtkRemeshLine& line = features.Lines[l];
    cells->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    lineIds->SetValue(cell, static_cast<int>(l));
    kinds->SetValue(cell, static_cast<int>(line.Kind));
    closed->SetValue(cell, line.Closed ? 1 : 0);
    internal->SetValue(cell, line.Internal ? 1 : 0);
    patchA->SetValue(cell, line.Patches.empty() ? -1 : static_cast<int>(line.Patches[0]));
    patchB->SetValue(cell, line.Patches.size() < 2 ? -1 : static_cast<int>(line.Patches[1]));
    ++cell;
  }
  output->SetLines(cells);
  for (vtkIntArray* array :
    { lineIds.Get(), kinds.Get(), closed.Get(), internal.Get(), patchA.Get(), patchB.Get() })
  {
    output->GetCellData()->AddArray(array);
  }
  output->GetCellData()->SetActiveScalars("LineKind");
  // LineKind values by name, so a reader of the file needs no documentation.
  vtkNew<vtkStringArray> names;
  names->SetName("LineKindNames");
  for (int kind = 0; kind <= static_cast<int>(vtkRemeshEdgeKind::User); ++kind)
  {
    names->InsertNextValue(vtkRemeshEdgeKindName(static_cast<vtkRemeshEdgeKind>(kind)));
  }
  output->GetFieldData()->AddArray(names);
  return numberOfLines;
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceOutput::WriteCounts(const vtkRemeshPreparedSurface& prepared,
  const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  vtkFieldData* fieldData)
{
  const auto& c = prepared.Counts;
  vtkIdType loops = 0, internalLines = 0, closedLines = 0;
  for (const auto& patchLoops : patches.Loops)
  {
    loops += static_cast<vtkIdType>(patchLoops.size());
  }
  for (const auto& line : features.Lines)
  {
    internalLines += line.Internal ? 1 : 0;
    closedLines += line.Closed ? 1 : 0;
  }
  const std::pair<const char*, double> values[] = {
    { "InputPoints", static_cast<double>(c.InputPoints) },
    { "InputCells", static_cast<double>(c.InputCells) },
    { "InputTriangles", static_cast<double>(c.InputTriangles) },
    { "TriangulatedPolygons", static_cast<double>(c.TriangulatedPolygons) },
    { "TriangulatedStrips", static_cast<double>(c.TriangulatedStrips) },
    { "SkippedVertices", static_cast<double>(c.SkippedVertices) },
    { "SkippedLines", static_cast<double>(c.SkippedLines) },
    { "NonFinitePoints", static_cast<double>(c.NonFinitePoints) },
    { "NonFiniteFaces", static_cast<double>(c.NonFiniteFaces) },
    { "InvalidFaces", static_cast<double>(c.InvalidFaces) },
    { "MergedPoints", static_cast<double>(c.MergedPoints) },
    { "DegenerateFaces", static_cast<double>(c.DegenerateFaces) },
    { "DuplicateFaces", static_cast<double>(c.DuplicateFaces) },
    { "MergeTolerance", prepared.MergeTolerance },
    { "HostPoints", static_cast<double>(host.GetNumberOfPoints()) },
    { "HostTriangles", static_cast<double>(host.GetNumberOfFaces()) },
    { "HostEdges", static_cast<double>(host.GetNumberOfEdges()) },
    { "Components", static_cast<double>(patches.NumberOfComponents) },
    { "InconsistentEdges", static_cast<double>(host.InconsistentEdges) },
    { "ReorientedFaces", static_cast<double>(host.ReorientedFaces) },
    { "NonOrientableEdges", static_cast<double>(host.NonOrientableEdges) },
    { "FeatureEdges", static_cast<double>(features.NumberOfFeatureEdges) },
    { "RidgeEdges", static_cast<double>(features.NumberOfRidgeEdges) },
    { "BoundaryEdges", static_cast<double>(features.NumberOfBoundaryEdges) },
    { "NonManifoldEdges", static_cast<double>(features.NumberOfNonManifoldEdges) },
    { "RegionEdges", static_cast<double>(features.NumberOfRegionEdges) },
    { "UserEdges", static_cast<double>(features.NumberOfUserEdges) },
    { "UnmatchedUserSegments", static_cast<double>(features.UnmatchedUserSegments) },
    { "NumberOfCorners", static_cast<double>(features.NumberOfCorners) },
    { "NonManifoldVertices", static_cast<double>(features.NumberOfNonManifoldVertices) },
    { "NumberOfLines", static_cast<double>(features.Lines.size()) },
    { "ClosedLines", static_cast<double>(closedLines) },
    { "InternalLines", static_cast<double>(internalLines) },
    { "NumberOfPatches", static_cast<double>(patches.NumberOfPatches) },
    { "BoundaryLoops", static_cast<double>(loops) },
  };
  for (const auto& value : values)
  {
    AddCount(fieldData, value.first, value.second);
  }
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceOutput::WriteTimes(const StageTimes& times, vtkFieldData* fieldData)
{
  AddCount(fieldData, "TimePrepare", times.Prepare);
  AddCount(fieldData, "TimeHost", times.Host);
  AddCount(fieldData, "TimeFeatures", times.Features);
  AddCount(fieldData, "TimePatches", times.Patches);
  AddCount(fieldData, "TimeOutput", times.Output);
}
