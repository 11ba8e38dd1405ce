// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkDiscreteSurfaceRemesher.h"

#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRemeshAdvancingFront.h"
#include "vtkRemeshAssembly.h"
#include "vtkRemeshBackgroundSize.h"
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshFeatureStages.h"
#include "vtkRemeshFidelity.h"
#include "vtkRemeshHostLocator.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshImprovement.h"
#include "vtkRemeshLineDiscretization.h"
#include "vtkRemeshLinePruning.h"
#include "vtkRemeshLineSmoothing.h"
#include "vtkRemeshLocalRemesher.h"
#include "vtkRemeshMoveGuard.h"
#include "vtkRemeshPatchMeshing.h"
#include "vtkRemeshShortLines.h"
#include "vtkRemeshSizeFromGeometry.h"
#include "vtkRemeshSizingField.h"
#include "vtkRemeshStretch.h"
#include "vtkRemeshSurfaceOutput.h"
#include "vtkRemeshSurfaceRecovery.h"
#include "vtkRemeshVisibility.h"
#include "vtkTimerLog.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

vtkStandardNewMacro(vtkDiscreteSurfaceRemesher);

namespace
{
void AddValue(vtkFieldData* fieldData, const char* name, double value)
{
  vtkNew<vtkDoubleArray> array;
  array->SetName(name);
  array->SetNumberOfTuples(1);
  array->SetValue(0, value);
  fieldData->AddArray(array);
}

// V - E + F of a triangulation (3 ids per triangle; unused points do not
// count), with its edges from vtkRemeshAssembly::Edges.
long EulerCharacteristic(const std::vector<vtkIdType>& triangles,
  const std::vector<std::array<vtkIdType, 2>>& edges)
{
  std::vector<char> used;
  for (vtkIdType id : triangles)
  {
    if (static_cast<std::size_t>(id) >= used.size())
    {
      used.resize(static_cast<std::size_t>(id) + 1, 0);
    }
    used[id] = 1;
  }
  const long v = static_cast<long>(std::count(used.begin(), used.end(), 1));
  const long e = static_cast<long>(edges.size());
  return v - e + static_cast<long>(triangles.size() / 3);
}

// Edges on more than two triangles.
vtkIdType CrowdedEdges(const std::vector<vtkIdType>& triangles)
{
  std::vector<std::uint64_t> keys;
  keys.reserve(triangles.size());
  for (std::size_t k = 0; k < triangles.size(); ++k)
  {
    keys.push_back(vtkRemeshEdgeSet::UndirectedKey(
      triangles[k], triangles[k % 3 == 2 ? k - 2 : k + 1]));
  }
  std::sort(keys.begin(), keys.end());
  vtkIdType crowded = 0;
  for (std::size_t i = 0; i < keys.size();)
  {
    std::size_t j = i;
    while (j < keys.size() && keys[j] == keys[i])
    {
      ++j;
    }
    crowded += j - i > 2 ? 1 : 0;
    i = j;
  }
  return crowded;
}

// Each line's points in the assembled mesh (`newIds` from
// DropUnusedPoints), or none for a pruned line and for one with a segment
// that is not one of the mesh's `edges` (vtkRemeshAssembly::Edges; an inner
// line the front gave up).
std::vector<std::vector<vtkIdType>> MeshLinePoints(const vtkRemeshLinePoints& linePoints,
  const std::vector<char>& pruned,
  const std::vector<vtkIdType>& newIds,
  const std::vector<std::array<vtkIdType, 2>>& edges)
{
  std::vector<std::vector<vtkIdType>> result(linePoints.Points.size());
  for (std::size_t l = 0; l < linePoints.Points.size(); ++l)
  {
    if (l < pruned.size() && pruned[l])
    {
      continue;
    }
    std::vector<vtkIdType>& ids = result[l];
    for (const vtkIdType p : linePoints.Points[l])
    {
      ids.push_back(p >= 0 && static_cast<std::size_t>(p) < newIds.size() ? newIds[p] : -1);
    }
    bool onMesh = ids.size() >= 2;
    for (std::size_t i = 0; onMesh && i + 1 < ids.size(); ++i)
    {
      const std::array<vtkIdType, 2> edge{ { std::min(ids[i], ids[i + 1]),
        std::max(ids[i], ids[i + 1]) } };
      onMesh =
        ids[i] >= 0 && ids[i + 1] >= 0 && std::binary_search(edges.begin(), edges.end(), edge);
    }
    if (!onMesh)
    {
      ids.clear();
    }
  }
  return result;
}

// The fraction of triangle sides within [h/sqrt 2, h sqrt 2] of the size
// asked for at their midpoints (the band of the sizing field; with a uniform
// size, the band of the target).
double EdgesInLocalBand(const vtkRemeshMeshPoints& points,
  const std::vector<vtkIdType>& triangles,
  const vtkRemeshSizingField& size)
{
  std::size_t inBand = 0;
  for (std::size_t k = 0; k < triangles.size(); ++k)
  {
    const double* a = points.GetPoint(triangles[k]);
    const double* b = points.GetPoint(triangles[k % 3 == 2 ? k - 2 : k + 1]);
    const double mid[3] = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
    const double length = std::sqrt(vtkMath::Distance2BetweenPoints(a, b)) / size.Size(mid);
    inBand += (length >= std::sqrt(0.5) && length <= std::sqrt(2.0)) ? 1 : 0;
  }
  return triangles.empty() ? 1.0 : static_cast<double>(inBand) / triangles.size();
}

// Field data of the surface recovery and of the fidelity measurement.
void AddRecoveryValues(vtkFieldData* fieldData,
  const vtkRemeshSurfaceRecovery::Counts& counts,
  const vtkRemeshFidelity::Distances* distances,
  double recoverySeconds,
  double fidelitySeconds)
{
  AddValue(fieldData, "RecoveryMovedPoints", static_cast<double>(counts.Moved));
  AddValue(fieldData, "RecoveryUndonePoints", static_cast<double>(counts.Undone));
  AddValue(fieldData, "RecoveryBadTriangles", static_cast<double>(counts.BadTriangles));
  AddValue(
    fieldData, "RecoveryIntersectingPairs", static_cast<double>(counts.IntersectingPairs));
  AddValue(fieldData, "RecoveryFlattenedRidges", static_cast<double>(counts.FlattenedRidges));
  AddValue(fieldData, "TimeRecovery", recoverySeconds);
  if (!distances)
  {
    return;
  }
  const std::pair<const char*, double> values[] = {
    { "DistanceMaxOutToIn", distances->MaxOutToIn },
    { "DistanceMeanOutToIn", distances->MeanOutToIn },
    { "DistanceMaxInToOut", distances->MaxInToOut },
    { "DistanceMeanInToOut", distances->MeanInToOut },
  };
  for (const auto& value : values)
  {
    AddValue(fieldData, value.first, value.second);
    AddValue(fieldData,
      (std::string(value.first) + "Relative").c_str(),
      distances->Relative(value.second));
  }
  AddValue(fieldData,
    "DistanceSamples",
    static_cast<double>(distances->SamplesOutToIn + distances->SamplesInToOut));
  AddValue(fieldData, "TimeFidelity", fidelitySeconds);
}
}

//------------------------------------------------------------------------------
vtkDiscreteSurfaceRemesher::vtkDiscreteSurfaceRemesher()
{
  this->SetNumberOfInputPorts(3);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::SetFeatureEdgesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::SetFeatureEdgesData(vtkPolyData* lines)
{
  this->SetInputData(1, lines);
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::SetBackgroundMeshConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(2, output);
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::SetBackgroundMeshData(vtkDataSet* mesh)
{
  this->SetInputData(2, mesh);
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::AddSizeSource(double x,
  double y,
  double z,
  double radius,
  double size)
{
  if (!(radius >= 0.0) || !(size > 0.0) || !std::isfinite(x + y + z + radius + size))
  {
    vtkErrorMacro("AddSizeSource: the radius (" << radius << ") must be at least 0 and the size ("
                                                << size << ") positive; source ignored.");
    return;
  }
  this->SizeSources.insert(this->SizeSources.end(), { x, y, z, radius, size });
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::RemoveAllSizeSources()
{
  if (!this->SizeSources.empty())
  {
    this->SizeSources.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
int vtkDiscreteSurfaceRemesher::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 2)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return vtkRemeshFeatureStages::FillInputPortInformation(port, info);
}

//------------------------------------------------------------------------------
vtkDiscreteSurfaceRemesher::~vtkDiscreteSurfaceRemesher()
{
  this->SetRegionArrayName(nullptr);
  this->SetSizeArrayName(nullptr);
  this->SetBackgroundArrayName(nullptr);
}

//------------------------------------------------------------------------------
bool vtkDiscreteSurfaceRemesher::ReportProgress(double fraction)
{
  return vtkRemeshFeatureStages::ReportProgress(this, fraction);
}

//------------------------------------------------------------------------------
int vtkDiscreteSurfaceRemesher::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* original = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!original || original->GetNumberOfCells() == 0)
  {
    return 1; // empty in, empty out
  }
  vtkNew<vtkTimerLog> timer;

  // Stretched elements are isotropic ones of the surface squeezed along the
  // stretch direction: from here on the input is that surface.
  const vtkRemeshStretch stretch(this->StretchFactor, this->StretchDirection);
  if (!stretch.Valid)
  {
    vtkErrorMacro("Cannot remesh: the stretch direction ("
                  << this->StretchDirection[0] << ", " << this->StretchDirection[1] << ", "
                  << this->StretchDirection[2] << ") is zero or not finite.");
    return 0;
  }
  const vtkSmartPointer<vtkPolyData> squeezed = stretch.Mapped(original, stretch.Squeeze);
  vtkPolyData* input = squeezed;
  const vtkSmartPointer<vtkPolyData> squeezedLines =
    stretch.Mapped(vtkPolyData::GetData(inputVector[1]), stretch.Squeeze);

  // 1. Feature recovery (§2): host, ridges, corners, lines, patches.
  vtkRemeshFeatureStages stages;
  stages.SetFrom(this);
  stages.Stretch = stretch.Squeeze;
  vtkPolyData* userLines = squeezedLines;
  const vtkRemeshStatus status = stages.Execute(
    input, userLines, [this](double fraction) { return this->ReportProgress(0.15 * fraction); });
  int result = 1;
  if (!stages.Report(this, status, "Cannot remesh", result))
  {
    return result;
  }
  const auto& host = stages.Host;
  auto& patches = stages.Patches;

  // The desired size: uniform for now, from the bounds when not given (the
  // input's own, also when stretched).
  double inputBounds[6];
  std::copy(host.Bounds.begin(), host.Bounds.end(), inputBounds);
  if (stretch.Active())
  {
    original->GetBounds(inputBounds);
  }
  const double* b = inputBounds;
  const double diagonal = std::sqrt(
    (b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4]));
  vtkRemeshSizingField size;
  size.TargetSize =
    this->TargetEdgeLength > 0.0 ? this->TargetEdgeLength : this->RelativeEdgeLength * diagonal;
  size.MinimumSize = this->MinimumEdgeLength;
  size.MaximumSize = this->MaximumEdgeLength > 0.0 ? this->MaximumEdgeLength : VTK_DOUBLE_MAX;
  if (this->MinimumEdgeLength > 0.0 && this->MaximumEdgeLength > 0.0 &&
      this->MinimumEdgeLength > this->MaximumEdgeLength)
  {
    vtkErrorMacro("Cannot remesh: the minimum edge length "
                  << this->MinimumEdgeLength << " exceeds the maximum " << this->MaximumEdgeLength
                  << ".");
    return 0;
  }
  const double h = size.Size(nullptr);
  if (!(h > 0.0) || !std::isfinite(h))
  {
    vtkErrorMacro("Cannot remesh: the target edge length " << h << " is not positive.");
    return 0;
  }

  // Features smaller than the mesh can show: a ridge beside another line
  // closer than the mesh can separate them, islands of a patch smaller than
  // a few triangles of the new mesh, and short dangling ridges.
  // With a CornerTurnLength, a corner turns over that fraction of h, not
  // only at its vertex: the jags of a scan's boundary are no corners then.
  const vtkIdType jaggedCorners = stages.MeasureTurnsOver(this->CornerTurnLength * h);
  const vtkIdType narrowStripRidges = stages.SuppressNarrowStrips(this->NarrowStripWidth * h);
  const vtkIdType suppressedRidges =
    this->SmallPatchArea > 0.0 ? stages.SuppressSmallPatches(this->SmallPatchArea * h * h) : 0;
  // Dangling ridges shorter than the mesh can show are not features here.
  std::vector<char> prunedLines;
  const vtkIdType pruned = vtkRemeshLinePruning().Execute(
    host, stages.Features, this->DanglingLineLength * h, patches, prunedLines);
  for (vtkIdType& line : stages.Features.EdgeLine)
  {
    line = line >= 0 && prunedLines[line] ? -1 : line; // inner edges from now on
  }

  // Sizes from data: the input's point array at the host's vertices, a
  // background mesh's array and point sources at samples of the host.
  vtkRemeshBackgroundSize::Sizes dataSizes;
  if (this->SizeArrayName && this->SizeArrayName[0])
  {
    const auto& toInput = stages.Prepared.PointToInputPoint;
    const vtkRemeshBackgroundSize::Result fromInput = vtkRemeshBackgroundSize::FromPointArray(
      host, toInput, input->GetPointData()->GetArray(this->SizeArrayName), this->SizeArrayName);
    if (!fromInput.Status.Ok)
    {
      vtkErrorMacro("Cannot remesh: " << fromInput.Status.Message << ".");
      return 0;
    }
    if (fromInput.Unusable > 0)
    {
      vtkWarningMacro(<< fromInput.Unusable << " of the " << toInput.size()
                      << " values of the size array '" << this->SizeArrayName
                      << "' are not positive numbers; the target size is used there.");
    }
    dataSizes = fromInput.Points;
  }
  vtkDataSet* backgroundMesh = vtkDataSet::GetData(inputVector[2]);
  // Background meshes and sources are in the input's space: the samples of
  // the host go there, and the sizes found come back.
  vtkRemeshBackgroundSize::Samples samples =
    backgroundMesh || !this->SizeSources.empty()
      ? vtkRemeshBackgroundSize::SamplePoints(host, 0.5 * h)
      : vtkRemeshBackgroundSize::Samples();
  for (auto& sample : samples)
  {
    vtkRemeshStretch::Apply(stretch.Unsqueeze, sample.data());
  }
  const std::size_t hostSizes = dataSizes.size();
  vtkIdType backgroundOutside = 0;
  if (backgroundMesh)
  {
    const vtkRemeshBackgroundSize::Result background =
      vtkRemeshBackgroundSize::Execute(samples, backgroundMesh, this->BackgroundArrayName);
    if (!background.Status.Ok)
    {
      vtkErrorMacro("Cannot remesh: " << background.Status.Message << ".");
      return 0;
    }
    if (background.Points.empty() && background.Outside > 0)
    {
      vtkWarningMacro("The background mesh covers no part of the surface ("
                      << background.Outside << " samples outside it); the target size is used.");
    }
    if (background.Unusable > 0)
    {
      vtkWarningMacro(<< background.Unusable << " samples of the background array '"
                      << this->BackgroundArrayName
                      << "' are not positive numbers; the target size is used there.");
    }
    backgroundOutside = background.Outside;
    dataSizes.insert(dataSizes.end(), background.Points.begin(), background.Points.end());
  }
  for (std::size_t s :
    vtkRemeshBackgroundSize::Sources(samples, this->SizeSources, 0.25 * h, dataSizes))
  {
    const double* source = this->SizeSources.data() + 5 * s;
    vtkWarningMacro("Size source " << s << " at (" << source[0] << ", " << source[1] << ", "
                                   << source[2] << ") with radius " << source[3]
                                   << " reaches no part of the surface.");
  }
  for (std::size_t k = hostSizes; k < dataSizes.size(); ++k)
  {
    vtkRemeshStretch::Apply(stretch.Squeeze, dataSizes[k].data());
  }

  // Where the geometry asks for less than h: curvature and bent lines that
  // the uniform size would cut by more than the chord error (and, with
  // AdaptiveSize, that it would turn by more than CurvatureAngle), graded;
  // and the sizes from the input's data.
  timer->StartTimer();
  vtkRemeshSizeFromGeometry::Counts sizeCounts;
  if (this->AdaptiveSize || this->ChordError > 0.0 || !dataSizes.empty())
  {
    vtkRemeshSizeFromGeometry geometric;
    geometric.PointSizes = dataSizes.empty() ? nullptr : &dataSizes;
    geometric.TurnAngle = this->AdaptiveSize ? this->CurvatureAngle : 0.0;
    geometric.SurfaceChordTolerance = this->ChordError;
    const double adaptiveChord = 0.05; // of h, along lines with AdaptiveSize
    geometric.ChordTolerance = this->AdaptiveSize
      ? (this->ChordError > 0.0 ? std::min(adaptiveChord, this->ChordError) : adaptiveChord)
      : this->ChordError;
    geometric.Gradation = this->SizeGradation;
    size.Grid = geometric.Execute(host, stages.Features, patches, prunedLines, h, sizeCounts);
  }
  timer->StopTimer();
  const double sizeSeconds = timer->GetElapsedTime();

  // 2. Lines first: their points are shared by the patches on both sides.
  timer->StartTimer();
  vtkRemeshMeshPoints points;
  vtkRemeshLinePoints linePoints =
    vtkRemeshLineDiscretization().Execute(host, stages.Features, patches, size, points);
  // Lines far shorter than the mesh: their two corners become one point.
  const vtkRemeshLinePoints discretised = linePoints;
  const vtkIdType linePointCount = points.GetNumberOfPoints();
  vtkRemeshShortLines shortLines;
  shortLines.Length = this->ShortLineLength * h;
  vtkRemeshShortLines::Result collapsed =
    shortLines.Execute(host, stages.Features, patches, points, linePoints);
  timer->StopTimer();
  const double lineSeconds = timer->GetElapsedTime();

  // 3. An advancing front per patch, from its discretised boundary loops
  // (local operations on its host faces where the front cannot close);
  // patches side by side, merged in patch order.
  timer->StartTimer();
  std::vector<vtkIdType> triangles, trianglePatch, triangleHost;
  std::vector<std::unique_ptr<vtkRemeshHostLocator>> locators;
  std::vector<vtkRemeshHostLocator*> patchLocators;
  for (vtkIdType patch = 0; patch < patches.NumberOfPatches; ++patch)
  {
    locators.emplace_back(new vtkRemeshHostLocator(host, patches, patch));
    patchLocators.push_back(locators.back().get());
    locators.back()->WalkAcceptance = 0.5 * h;
    locators.back()->EdgeLine = &stages.Features.EdgeLine;
  }
  vtkRemeshVisibility visibility;
  visibility.Build(host, stages.Features, patches, prunedLines, h);
  vtkRemeshPatchMeshing meshing;
  meshing.MinimumAngle = this->MinimumAngle;
  meshing.Visibility = &visibility;
  vtkRemeshPatchMeshing::Result meshed;
  vtkIdType shortLineRetries = 0;
  struct PatchWarning
  {
    vtkIdType Patch;
    std::string Text;
    bool Flawed;
  };
  std::vector<PatchWarning> patchWarnings;
  double shown = 0.15;
  for (;;)
  {
    meshed = meshing.Execute(
      host,
      stages.Features,
      patches,
      linePoints,
      size,
      patchLocators,
      points,
      triangles,
      trianglePatch,
      [this, &shown](double fraction)
      {
        // A second meshing (see below) does not take the bar back.
        shown = std::max(shown, 0.15 + 0.7 * fraction);
        return this->ReportProgress(shown);
      },
      [&patchWarnings](vtkIdType patch, const std::string& warning, bool flawed) {
        patchWarnings.push_back({ patch, warning, flawed });
      });
    // A patch with a merged corner that could not be meshed, or only with
    // a flawed mesh (one that crosses itself, overlaps a neighbour or has
    // triangles turned over): everything again, with the short lines round
    // it kept.
    std::vector<vtkIdType> again;
    if (!meshed.Status.Ok && !meshed.Aborted && meshed.FailedPatch >= 0)
    {
      again.push_back(meshed.FailedPatch);
    }
    for (const auto& warned : patchWarnings)
    {
      if (warned.Flawed)
      {
        again.push_back(warned.Patch);
      }
    }
    again.erase(
      std::remove_if(
        again.begin(), again.end(), [&](vtkIdType patch) { return !collapsed.Patches[patch]; }),
      again.end());
    if (meshed.Aborted || again.empty())
    {
      break;
    }
    shortLines.Keep.resize(static_cast<std::size_t>(patches.NumberOfPatches), 0);
    for (vtkIdType patch : again)
    {
      shortLines.Keep[patch] = 1;
    }
    patchWarnings.clear();
    linePoints = discretised;
    points.Truncate(linePointCount);
    triangles.clear();
    trianglePatch.clear();
    collapsed = shortLines.Execute(host, stages.Features, patches, points, linePoints);
    ++shortLineRetries;
  }
  for (const auto& warned : patchWarnings)
  {
    vtkWarningMacro("Patch " << warned.Patch << " ("
                             << patchLocators[warned.Patch]->GetFaces().size()
                             << " host faces): " << warned.Text << ".");
  }
  if (meshed.Aborted)
  {
    return 1;
  }
  if (!meshed.Status.Ok)
  {
    vtkErrorMacro("Cannot remesh " << meshed.Status.Message << ".");
    return 0;
  }
  const vtkRemeshAdvancingFront::Counts& frontCounts = meshed.Front;
  const vtkRemeshLocalRemesher::Counts& localCounts = meshed.Local;
  const vtkIdType patchRetries = meshed.Retries;
  timer->StopTimer();
  const double frontSeconds = timer->GetElapsedTime();

  // 4. Mesh improvement: edge swaps and smoothing on the host.
  timer->StartTimer();
  vtkRemeshImprovement improvement;
  improvement.Iterations = this->SmoothingIterations;
  improvement.Host = &host;
  vtkRemeshImprovement::Counts improved =
    improvement.Execute(patchLocators, linePoints, trianglePatch, points, triangles);
  // Line points slide along their lines where needles sit between two lines,
  // then the points next to them follow once more; the moves that made two
  // triangles intersect (a line point slid past the other sheet of a thin
  // part) are undone.
  std::vector<char> nearMoved;
  const vtkRemeshMeshPoints beforeLineMoves = points;
  const vtkIdType lineMoves = this->SmoothingIterations > 0
    ? vtkRemeshLineSmoothing().Execute(
        host, stages.Features, linePoints, triangles, points, &nearMoved)
    : 0;
  vtkRemeshMoveGuard::Counts guarded;
  if (lineMoves > 0)
  {
    vtkRemeshImprovement again;
    again.Iterations = 1;
    again.Host = &host;
    again.Active = &nearMoved;
    const vtkRemeshImprovement::Counts more =
      again.Execute(patchLocators, linePoints, trianglePatch, points, triangles);
    improved.Swaps += more.Swaps;
    improved.Moves += more.Moves;
    improved.Collapses += more.Collapses;
    std::vector<char> moved(static_cast<std::size_t>(points.GetNumberOfPoints()), 0);
    for (vtkIdType p = 0; p < points.GetNumberOfPoints(); ++p)
    {
      moved[p] =
        std::equal(
          points.X.begin() + 3 * p, points.X.begin() + 3 * p + 3, beforeLineMoves.X.begin() + 3 * p)
          ? 0
          : 1;
    }
    guarded = vtkRemeshMoveGuard().Execute(beforeLineMoves.X,
      triangles,
      moved,
      points.X,
      [&](vtkIdType p)
      {
        points.HostFace[p] = beforeLineMoves.HostFace[p];
        std::copy(beforeLineMoves.Bary.begin() + 3 * p,
          beforeLineMoves.Bary.begin() + 3 * p + 3,
          points.Bary.begin() + 3 * p);
      });
    // The slides and the moves after them (or their undoing) may leave pairs
    // of triangles that a swap now improves; the round after the slides
    // moves points only.
    vtkRemeshImprovement::Adjacency adjacency =
      vtkRemeshImprovement::BuildAdjacency(linePoints, triangles);
    improved.Swaps += improvement.Swap(adjacency, trianglePatch, points, triangles);
  }
  // The host face under each triangle (for its cell data).
  for (std::size_t t = 0; t < triangles.size() / 3; ++t)
  {
    double centroid[3] = { 0, 0, 0 };
    for (int k = 0; k < 3; ++k)
    {
      const double* x = points.GetPoint(triangles[3 * t + k]);
      for (int c = 0; c < 3; ++c)
      {
        centroid[c] += x[c] / 3.0;
      }
    }
    triangleHost.push_back(
      patchLocators[trianglePatch[t]]->Project(centroid, points.HostFace[triangles[3 * t]]).Face);
  }
  vtkRemeshHostLocator::Counts locatorCounts;
  for (const auto& locator : locators)
  {
    locatorCounts.Walks += locator->GetCounts().Walks;
    locatorCounts.Octree += locator->GetCounts().Octree;
    locatorCounts.BruteForce += locator->GetCounts().BruteForce;
  }
  timer->StopTimer();
  const double improvementSeconds = timer->GetElapsedTime();
  if (this->ReportProgress(0.9))
  {
    return 1;
  }

  // 5. Surface recovery (§6): the points leave the input's facets for a
  // recovered surface (corners kept, moves that flip a triangle undone); then
  // the sampled two-sided distance to the input.
  timer->StartTimer();
  vtkRemeshSurfaceRecovery recovery;
  recovery.RecoveryMode = static_cast<vtkRemeshSurfaceRecovery::Mode>(this->RecoveryMode);
  recovery.FeatureAngle = this->FeatureAngle;
  recovery.Stretch = stretch.Squeeze;
  const vtkRemeshSurfaceRecovery::Counts recoveryCounts =
    recovery.Execute(host, stages.Features, patches, triangles, points);
  timer->StopTimer();
  const double recoverySeconds = timer->GetElapsedTime();
  if (this->ReportProgress(0.94))
  {
    return 1;
  }
  timer->StartTimer();
  vtkRemeshFidelity::Distances distances;
  if (this->MeasureFidelity)
  {
    distances = vtkRemeshFidelity().Execute(host, points, triangles, h);
  }
  timer->StopTimer();
  const double fidelitySeconds = timer->GetElapsedTime();

  // 6. Assembly: points, triangles, data interpolated from the host.
  timer->StartTimer();
  // Triangles that a corner forces (in a sector narrower than 25 degrees
  // between two of its lines), while the line points still have their ids.
  const std::vector<char> forced =
    vtkRemeshAssembly::InNarrowCornerSector(points, triangles, linePoints, 25.0);
  std::vector<vtkIdType> newIds;
  vtkRemeshAssembly::DropUnusedPoints(points, triangles, &newIds);
  // Every patch kept its own topology; the whole can still differ where
  // patches touch at a point only (a pinch, a non-manifold vertex on no line).
  const std::vector<std::array<vtkIdType, 2>> meshEdges = vtkRemeshAssembly::Edges(triangles);
  const long hostEuler =
    EulerCharacteristic(host.Triangles, vtkRemeshAssembly::Edges(host.Triangles));
  const long meshEuler = EulerCharacteristic(triangles, meshEdges);
  if (hostEuler != meshEuler)
  {
    vtkIdType hostCrowded = 0;
    for (vtkIdType e = 0; e < host.GetNumberOfEdges(); ++e)
    {
      hostCrowded += host.EdgeFaces.GetRowSize(e) > 2 ? 1 : 0;
    }
    const vtkIdType meshCrowded = CrowdedEdges(triangles);
    if (meshCrowded > hostCrowded)
    {
      vtkWarningMacro("The remeshed surface has Euler characteristic "
        << meshEuler << " where the input has " << hostEuler << ": " << meshCrowded
        << " of its edges have more than two triangles where the input has " << hostCrowded
        << " (the meshes of two patches overlap there).");
    }
    else
    {
      vtkWarningMacro(
        "The remeshed surface has Euler characteristic "
        << meshEuler << " where the input has " << hostEuler
        << ": parts of the input that touch at a single point (a pinch or a non-manifold vertex "
           "on no feature line) come apart.");
    }
  }
  vtkRemeshAssembly assembly;
  assembly.PointsDouble = this->OutputPointsPrecision == vtkAlgorithm::DOUBLE_PRECISION ||
                          (this->OutputPointsPrecision == vtkAlgorithm::DEFAULT_PRECISION &&
                            original->GetPoints()->GetDataType() == VTK_DOUBLE);
  assembly.GeneratePatchIds = this->GeneratePatchIds;
  assembly.GenerateHostFaceIds = this->GenerateHostFaceIds;
  assembly.Execute(
    input, stages.Prepared, host, points, triangles, trianglePatch, triangleHost, output);
  // Stretched back: the output's points (and its lines', which share them)
  // in the input's space; the quality is the squeezed mesh's.
  stretch.MapInPlace(output->GetPoints(), stretch.Unsqueeze);
  const vtkRemeshAssembly::Quality quality = vtkRemeshAssembly::Measure(points, triangles, h, &forced);
  // The lines of the new mesh (output 1): each kept line whose every
  // segment is an edge of the mesh (not a dangling ridge given up before
  // the front, nor an inner line the front gave up).
  const vtkIdType meshLines = vtkRemeshSurfaceOutput::WriteMeshLines(stages.Features,
    MeshLinePoints(linePoints, prunedLines, newIds, meshEdges),
    output->GetPoints(),
    vtkPolyData::GetData(outputVector, 1));
  const double localBand = EdgesInLocalBand(points, triangles, size);
  timer->StopTimer();

  vtkFieldData* fieldData = output->GetFieldData();
  vtkRemeshSurfaceOutput::WriteCounts(stages.Prepared, host, stages.Features, patches, fieldData);
  vtkRemeshSurfaceOutput::WriteTimes(stages.Times, fieldData);
  const std::pair<const char*, double> values[] = {
    { "TargetEdgeLength", h },
    { "NumberOfMeshLines", static_cast<double>(meshLines) },
    { "MeanQuality", quality.MeanQuality },
    { "MinimumQuality", quality.MinimumQuality },
    { "LowQualityFraction", quality.LowQualityFraction },
    { "MinimumAngle", quality.MinimumAngle },
    { "MaximumAngle", quality.MaximumAngle },
    { "EdgesInBand", quality.EdgesInBand },
    { "EdgesInLocalBand", localBand },
    { "SizeAdaptive", this->AdaptiveSize ? 1.0 : 0.0 },
    { "SizeChordError", this->ChordError },
    { "SizeCurvatureSources", static_cast<double>(sizeCounts.CurvatureSources) },
    { "SizeLineSources", static_cast<double>(sizeCounts.LineSources) },
    { "SizeDataSources", static_cast<double>(sizeCounts.DataSources) },
    { "SizeBackgroundOutside", static_cast<double>(backgroundOutside) },
    { "SizeGridNodes", static_cast<double>(sizeCounts.Nodes) },
    { "SizeSmallestRatio", sizeCounts.SmallestRatio },
    { "MinimumAngleAwayFromCorners", quality.MinimumAngleAwayFromCorners },
    { "MaximumAngleAwayFromCorners", quality.MaximumAngleAwayFromCorners },
    { "SmallAngleTriangles", static_cast<double>(quality.SmallAngleTriangles) },
    { "SmallAngleTrianglesAtCorners", static_cast<double>(quality.SmallAngleTrianglesAtCorners) },
    { "MinimumAngleUnforced", quality.MinimumAngleUnforced },
    { "SmallAngleTrianglesForced", static_cast<double>(quality.SmallAngleTrianglesForced) },
    { "FrontNewPoints", static_cast<double>(frontCounts.NewPoints) },
    { "FrontExistingPoints", static_cast<double>(frontCounts.ExistingPoints) },
    { "FrontRetries", static_cast<double>(frontCounts.Retries) },
    { "FrontEarClipped", static_cast<double>(frontCounts.EarClipped) },
    { "FrontReopened", static_cast<double>(frontCounts.Reopened) },
    { "FrontTurnRepairs", static_cast<double>(frontCounts.TurnRepairs) },
    { "FrontFannedHoles", static_cast<double>(frontCounts.FannedHoles) },
    { "FrontPatchRetries", static_cast<double>(patchRetries) },
    { "LocalRemeshedPatches", static_cast<double>(localCounts.Patches) },
    { "PrunedDanglingLines", static_cast<double>(pruned) },
    { "DroppedDanglingLines", static_cast<double>(frontCounts.DroppedDanglingLines) },
    { "LineSplitChords", static_cast<double>(linePoints.SplitChords) },
    { "CollapsedShortLines", static_cast<double>(collapsed.Collapsed) },
    { "DroppedJaggedCorners", static_cast<double>(jaggedCorners) },
    { "StretchFactor", stretch.Active() ? this->StretchFactor : 1.0 },
    { "VanishedSliverPatches", static_cast<double>(collapsed.Vanished) },
    { "ShortLineRetries", static_cast<double>(shortLineRetries) },
    { "DroppedInnerLines", static_cast<double>(frontCounts.DroppedInnerLines) },
    { "IntersectingPatchMeshes", static_cast<double>(frontCounts.Intersecting) },
    { "SuppressedRidgeEdges", static_cast<double>(suppressedRidges) },
    { "NarrowStripRidgeEdges", static_cast<double>(narrowStripRidges) },
    { "ImprovementSwaps", static_cast<double>(improved.Swaps) },
    { "ImprovementMoves", static_cast<double>(improved.Moves) },
    { "ImprovementCollapses", static_cast<double>(improved.Collapses) },
    { "ImprovementLineMoves", static_cast<double>(lineMoves) },
    { "ImprovementUndoneMoves", static_cast<double>(guarded.Restored) },
    { "LocatorWalks", static_cast<double>(locatorCounts.Walks) },
    { "LocatorOctree", static_cast<double>(locatorCounts.Octree) },
    { "LocatorBruteForce", static_cast<double>(locatorCounts.BruteForce) },
    { "TimeSize", sizeSeconds },
    { "TimeLines", lineSeconds },
    { "TimeFront", frontSeconds },
    { "TimeImprovement", improvementSeconds },
    { "TimeAssembly", timer->GetElapsedTime() },
  };
  for (const auto& value : values)
  {
    AddValue(fieldData, value.first, value.second);
  }
  AddRecoveryValues(fieldData,
    recoveryCounts,
    this->MeasureFidelity ? &distances : nullptr,
    recoverySeconds,
    fidelitySeconds);
  this->ReportProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::SetRecoveryMode(int mode)
{
  if (mode < RECOVERY_NONE || mode > RECOVERY_CUBIC)
  {
    vtkErrorMacro("SetRecoveryMode: " << mode << " is not a recovery mode (0 none, 1 closest "
                                      << "point, 2 quadratic, 3 cubic); kept " << this->RecoveryMode
                                      << ".");
    return;
  }
  if (this->RecoveryMode != mode)
  {
    this->RecoveryMode = mode;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkDiscreteSurfaceRemesher::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TargetEdgeLength: " << this->TargetEdgeLength << "\n";
  os << indent << "RelativeEdgeLength: " << this->RelativeEdgeLength << "\n";
  os << indent << "MinimumEdgeLength: " << this->MinimumEdgeLength << "\n";
  os << indent << "MaximumEdgeLength: " << this->MaximumEdgeLength << "\n";
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
  os << indent << "CornerTurnLength: " << this->CornerTurnLength << "\n";
  os << indent << "StretchFactor: " << this->StretchFactor << "\n";
  os << indent << "StretchDirection: (" << this->StretchDirection[0] << ", "
     << this->StretchDirection[1] << ", " << this->StretchDirection[2] << ")\n";
  os << indent << "DetectRidges: " << (this->DetectRidges ? "On" : "Off") << "\n";
  os << indent << "MergePoints: " << (this->MergePoints ? "On" : "Off") << "\n";
  os << indent << "RelativeMergeTolerance: " << this->RelativeMergeTolerance << "\n";
  os << indent << "RepairOrientation: " << (this->RepairOrientation ? "On" : "Off") << "\n";
  os << indent << "RegionArrayName: " << (this->RegionArrayName ? this->RegionArrayName : "(none)")
     << "\n";
  static const char* const recoveryNames[] = { "None", "ClosestPoint", "Quadratic", "Cubic" };
  os << indent << "RecoveryMode: " << recoveryNames[this->RecoveryMode] << "\n";
  os << indent << "MeasureFidelity: " << (this->MeasureFidelity ? "On" : "Off") << "\n";
  os << indent << "MinimumAngle: " << this->MinimumAngle << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "DanglingLineLength: " << this->DanglingLineLength << "\n";
  os << indent << "ShortLineLength: " << this->ShortLineLength << "\n";
  os << indent << "SmallPatchArea: " << this->SmallPatchArea << "\n";
  os << indent << "NarrowStripWidth: " << this->NarrowStripWidth << "\n";
  os << indent << "AdaptiveSize: " << (this->AdaptiveSize ? "On" : "Off") << "\n";
  os << indent << "ChordError: " << this->ChordError << "\n";
  os << indent << "SizeArrayName: " << (this->SizeArrayName ? this->SizeArrayName : "(none)")
     << "\n";
  os << indent << "SizeSources: " << this->GetNumberOfSizeSources() << "\n";
  os << indent << "BackgroundArrayName: "
     << (this->BackgroundArrayName ? this->BackgroundArrayName : "(none)") << "\n";
  os << indent << "CurvatureAngle: " << this->CurvatureAngle << "\n";
  os << indent << "SizeGradation: " << this->SizeGradation << "\n";
  os << indent << "OutputPointsPrecision: " << this->OutputPointsPrecision << "\n";
  os << indent << "GeneratePatchIds: " << (this->GeneratePatchIds ? "On" : "Off") << "\n";
  os << indent << "GenerateHostFaceIds: " << (this->GenerateHostFaceIds ? "On" : "Off") << "\n";
}
