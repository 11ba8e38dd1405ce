// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Feature recovery as one sequence (Löhner 1996, §2): the host is prepared
 * (triangles, merged points, no degenerate faces), its edge table built and
 * its orientation made consistent, feature edges, corners and lines found,
 * and the faces grouped into patches with their boundary loops.
 */
#include "vtkRemeshFeatureStages.h"

#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkPolyData.h"
#include "vtkRemeshFeatureDetection.h"
#include "vtkRemeshHostPreparation.h"
#include "vtkRemeshPatchRecovery.h"
#include "vtkSetGet.h"
#include "vtkTimerLog.h"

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
  vtkRemeshFeatureDetection detection;
  detection.FeatureAngle = this->FeatureAngle;
  detection.CornerAngle = this->CornerAngle;
  detection.DetectRidges = this->DetectRidges;
  detection.FaceRegions = std::move(faceRegions);
  if (userLines)
  {
    detection.UserEdges =
      vtkRemeshSurfaceOutput::MatchUserEdges(userLines, this->Host, this->Prepared.MergeTolerance);
  }
  this->Features = detection.Execute(this->Host);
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
