// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Feature recovery as one sequence (Löhner 1996, §2): the host is prepared
 * (triangles, merged points, no degenerate faces), its edge table built and
 * its orientation made consistent, feature edges, corners and lines found,
 * and the faces grouped into patches with their boundary loops.
 */
#include "vtkRemeshFeatureStages.h"

#include "vtkAlgorithm.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPolyData.h"
#include "vtkRemeshFeatureDetection.h"
#include "vtkRemeshHostPreparation.h"
#include "vtkRemeshNarrowStrips.h"
#include "vtkRemeshPatchRecovery.h"
#include "vtkSetGet.h"
#include "vtkTimerLog.h"
#include "vtkVersionMacros.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
vtkRemeshStatus vtkRemeshFeatureStages::Execute(vtkPolyData* input,
  vtkPolyData* userLines,
  const std::function<bool(double)>& progress)
{
  vtkNew<vtkTimerLog> timer;
  this->Warnings.clear();
  this->Aborted = false;
  auto stop = [&](double fraction)
  {
    this->Aborted = progress && progress(fraction);
    return this->Aborted;
  };

  // Prepare the host: triangles only, merged points, no degenerate faces.
  timer->StartTimer();
  vtkRemeshHostPreparation preparation;
  preparation.RelativeMergeTolerance = this->MergePoints ? this->RelativeMergeTolerance : -1.0;
  this->Prepared = preparation.Execute(input);
  const auto& counts = this->Prepared.Counts;
  if (counts.SkippedVertices + counts.SkippedLines > 0)
  {
    this->Warnings.push_back(
      "The input's " + std::to_string(counts.SkippedVertices) + " vertex and " +
      std::to_string(counts.SkippedLines) +
      " line cell(s) are put aside: only polygons and triangle strips are surfaces.");
  }
  if (counts.InvalidFaces > 0)
  {
    this->Warnings.push_back(std::to_string(counts.InvalidFaces) +
                             " face(s) refer to point ids that do not exist and are dropped.");
  }
  if (counts.NonFinitePoints > 0)
  {
    this->Warnings.push_back(std::to_string(counts.NonFinitePoints) +
                             " input point(s) have NaN or infinite coordinates; the " +
                             std::to_string(counts.NonFiniteFaces) +
                             " face(s) using them are dropped.");
  }
  if (!this->Prepared.Status.Ok)
  {
    return this->Prepared.Status;
  }
  std::vector<int> faceRegions;
  if (!this->RegionArrayName.empty())
  {
    std::string message;
    if (!vtkRemeshSurfaceOutput::RegionLabels(
          input, this->RegionArrayName.c_str(), this->Prepared, faceRegions, message))
    {
      return { false, message };
    }
  }
  timer->StopTimer();
  this->Times.Prepare = timer->GetElapsedTime();
  if (stop(0.3))
  {
    return {};
  }

  // Edge table, neighbours and a consistent orientation. The host takes over
  // the prepared points and triangles.
  timer->StartTimer();
  vtkRemeshHostSurface::Options hostOptions;
  hostOptions.RepairOrientation = this->RepairOrientation;
  this->Host = vtkRemeshHostSurface::Build(std::move(this->Prepared.Points),
    std::move(this->Prepared.Triangles),
    this->Prepared.Bounds,
    hostOptions);
  timer->StopTimer();
  this->Times.Host = timer->GetElapsedTime();
  if (stop(0.55))
  {
    return {};
  }

  // Feature edges, corners and the lines between corners.
  timer->StartTimer();
  this->FaceRegions = std::move(faceRegions);
  this->UserEdges.clear();
  if (userLines)
  {
    this->UserEdges =
      vtkRemeshSurfaceOutput::MatchUserEdges(userLines, this->Host, this->Prepared.MergeTolerance);
  }
  this->Suppressed.clear();
  this->Features = this->DetectFeatures({});
  if (this->Features.UnmatchedUserSegments > 0)
  {
    this->Warnings.push_back(
      std::to_string(this->Features.UnmatchedUserSegments) +
      " user feature segment(s) match no edge of the surface and are ignored.");
  }
  timer->StopTimer();
  this->Times.Features = timer->GetElapsedTime();
  if (stop(0.75))
  {
    return {};
  }

  // Patches by flood fill across smooth edges, with their boundary loops.
  timer->StartTimer();
  this->Patches = vtkRemeshPatchRecovery().Execute(this->Host, this->Features);
  if (!this->Patches.Status.Ok)
  {
    this->Warnings.push_back("Patch boundaries: " + this->Patches.Status.Message + ".");
  }
  timer->StopTimer();
  this->Times.Patches = timer->GetElapsedTime();
  stop(0.85);
  return {};
}

//------------------------------------------------------------------------------
bool vtkRemeshFeatureStages::Report(vtkObject* filter,
  const vtkRemeshStatus& status,
  const char* what,
  int& result) const
{
  for (const auto& warning : this->Warnings)
  {
    vtkWarningWithObjectMacro(filter, << warning);
  }
  if (!status.Ok)
  {
    vtkErrorWithObjectMacro(filter, << what << ": " << status.Message << ".");
    result = 0;
    return false;
  }
  result = 1;
  return !this->Aborted;
}

//------------------------------------------------------------------------------
vtkRemeshFeatures vtkRemeshFeatureStages::DetectFeatures(const std::vector<char>& suppressed) const
{
  vtkRemeshFeatureDetection detection;
  detection.FeatureAngle = this->FeatureAngle;
  detection.CornerAngle = this->CornerAngle;
  detection.TurnScale = this->TurnScale;
  detection.Stretch = this->Stretch;
  detection.DetectRidges = this->DetectRidges;
  detection.FaceRegions = this->FaceRegions;
  detection.UserEdges = this->UserEdges;
  detection.SuppressedRidges = suppressed;
  return detection.Execute(this->Host);
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshFeatureStages::SuppressSmallPatches(double area)
{
  if (!(area > 0.0) || !this->DetectRidges)
  {
    return 0;
  }
  vtkIdType dropped = 0;
  for (int round = 0; round < 3; ++round)
  {
    // Small = of little area and small across (a long narrow strip, as a
    // chamfer, is a real feature).
    const vtkIdType n = this->Patches.NumberOfPatches;
    std::vector<double> patchArea(n, 0.0);
    std::vector<std::array<double, 6>> box(n,
      std::array<double, 6>{ { VTK_DOUBLE_MAX,
        -VTK_DOUBLE_MAX,
        VTK_DOUBLE_MAX,
        -VTK_DOUBLE_MAX,
        VTK_DOUBLE_MAX,
        -VTK_DOUBLE_MAX } });
    for (vtkIdType f = 0; f < this->Host.GetNumberOfFaces(); ++f)
    {
      const vtkIdType patch = this->Patches.FacePatch[f];
      patchArea[patch] += this->Host.FaceAreas[f];
      for (int k = 0; k < 3; ++k)
      {
        const double* x = this->Host.GetPoint(this->Host.Triangles[3 * f + k]);
        for (int c = 0; c < 3; ++c)
        {
          box[patch][2 * c] = std::min(box[patch][2 * c], x[c]);
          box[patch][2 * c + 1] = std::max(box[patch][2 * c + 1], x[c]);
        }
      }
    }
    const double across = 2.0 * std::sqrt(area);
    std::vector<char> small(n, 0);
    for (vtkIdType patch = 0; patch < n; ++patch)
    {
      const auto& b = box[patch];
      const double diagonal =
        std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                  (b[5] - b[4]) * (b[5] - b[4]));
      small[patch] = patchArea[patch] < area && diagonal < across;
    }
    std::vector<char> edges(this->Host.GetNumberOfEdges(), 0);
    for (vtkIdType e = 0; e < this->Host.GetNumberOfEdges(); ++e)
    {
      if (this->Features.EdgeKinds[e] != vtkRemeshEdgeKind::Ridge)
      {
        continue;
      }
      const vtkIdType* faces = this->Host.EdgeFaces.GetRow(e);
      const vtkIdType a = this->Patches.FacePatch[faces[0]];
      const vtkIdType b = this->Patches.FacePatch[faces[1]];
      edges[e] = a != b && (small[a] || small[b]);
    }
    const vtkIdType more = this->Suppress(edges);
    if (more == 0)
    {
      break;
    }
    dropped += more;
  }
  return dropped;
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshFeatureStages::SuppressNarrowStrips(double width)
{
  if (!(width > 0.0) || !this->DetectRidges)
  {
    return 0;
  }
  vtkRemeshNarrowStrips strips;
  strips.Width = width;
  const std::vector<char> redundant = strips.Execute(this->Host, this->Features);
  std::vector<char> edges(this->Host.GetNumberOfEdges(), 0);
  for (std::size_t l = 0; l < redundant.size(); ++l)
  {
    if (!redundant[l])
    {
      continue;
    }
    for (const vtkIdType e : this->Features.Lines[l].Edges)
    {
      edges[e] = this->Features.EdgeKinds[e] == vtkRemeshEdgeKind::Ridge;
    }
  }
  return this->Suppress(edges);
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshFeatureStages::MeasureTurnsOver(double length)
{
  if (!(length > 0.0))
  {
    return 0;
  }
  const vtkIdType before = this->Features.NumberOfCorners;
  this->TurnScale = length;
  this->Redetect();
  return before - this->Features.NumberOfCorners;
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshFeatureStages::Suppress(const std::vector<char>& edges)
{
  this->Suppressed.resize(this->Host.GetNumberOfEdges(), 0);
  vtkIdType more = 0;
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (edges[e] && !this->Suppressed[e])
    {
      this->Suppressed[e] = 1;
      ++more;
    }
  }
  if (more > 0)
  {
    this->Redetect();
  }
  return more;
}

//------------------------------------------------------------------------------
void vtkRemeshFeatureStages::Redetect()
{
  this->Features = this->DetectFeatures(this->Suppressed);
  this->Patches = vtkRemeshPatchRecovery().Execute(this->Host, this->Features);
}

//------------------------------------------------------------------------------
int vtkRemeshFeatureStages::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkRemeshFeatureStages::ReportProgress(vtkAlgorithm* filter, double fraction)
{
  filter->UpdateProgress(fraction);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
  return filter->CheckAbort();
#else
  return filter->GetAbortExecute() != 0;
#endif
}
