// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSurfaceFeatureRecovery.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRemeshFeatureDetection.h"
#include "vtkRemeshHostPreparation.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshPatchRecovery.h"
#include "vtkRemeshSurfaceOutput.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"
#include "vtkVersionMacros.h"

#include <cmath>

vtkStandardNewMacro(vtkSurfaceFeatureRecovery);

//------------------------------------------------------------------------------
vtkSurfaceFeatureRecovery::vtkSurfaceFeatureRecovery()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
}

//------------------------------------------------------------------------------
vtkSurfaceFeatureRecovery::~vtkSurfaceFeatureRecovery()
{
  this->SetRegionArrayName(nullptr);
}

//------------------------------------------------------------------------------
void vtkSurfaceFeatureRecovery::SetFeatureEdgesConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

//------------------------------------------------------------------------------
void vtkSurfaceFeatureRecovery::SetFeatureEdgesData(vtkPolyData* lines)
{
  this->SetInputData(1, lines);
}

//------------------------------------------------------------------------------
int vtkSurfaceFeatureRecovery::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSurfaceFeatureRecovery::ReportProgress(double fraction)
{
  this->UpdateProgress(fraction);
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 3, 0)
  return this->CheckAbort();
#else
  return this->GetAbortExecute() != 0;
#endif
}

//------------------------------------------------------------------------------
int vtkSurfaceFeatureRecovery::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector,
  vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* userLines = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* lines = vtkPolyData::GetData(outputVector, 1);
  if (!input || input->GetNumberOfCells() == 0)
  {
    return 1; // empty in, empty out
  }
  vtkNew<vtkTimerLog> timer;
  vtkRemeshSurfaceOutput::StageTimes times;

  // Prepare the host: triangles only, merged points, no degenerate faces.
  timer->StartTimer();
  vtkRemeshHostPreparation preparation;
  preparation.RelativeMergeTolerance = this->MergePoints ? this->RelativeMergeTolerance : -1.0;
  vtkRemeshPreparedSurface prepared = preparation.Execute(input);
  const auto& counts = prepared.Counts;
  if (counts.SkippedVertices + counts.SkippedLines > 0)
  {
    vtkWarningMacro(<< "The input's " << counts.SkippedVertices << " vertex and "
                    << counts.SkippedLines << " line cell(s) are put aside: only polygons and "
                    << "triangle strips are surfaces.");
  }
  if (counts.InvalidFaces > 0)
  {
    vtkWarningMacro(<< counts.InvalidFaces << " face(s) refer to point ids that do not exist "
                    << "and are dropped.");
  }
  if (counts.NonFinitePoints > 0)
  {
    vtkWarningMacro(<< counts.NonFinitePoints << " input point(s) have NaN or infinite "
                    << "coordinates; the " << counts.NonFiniteFaces
                    << " face(s) using them are dropped.");
  }
  if (!prepared.Status.Ok)
  {
    vtkErrorMacro("Cannot recover features: " << prepared.Status.Message << ".");
    return 0;
  }
  std::vector<int> faceRegions;
  if (this->RegionArrayName && *this->RegionArrayName)
  {
    std::string message;
    if (!vtkRemeshSurfaceOutput::RegionLabels(
          input, this->RegionArrayName, prepared, faceRegions, message))
    {
      vtkErrorMacro("Cannot recover features: " << message << ".");
      return 0;
    }
  }
  timer->StopTimer();
  times.Prepare = timer->GetElapsedTime();
  if (this->ReportProgress(0.3))
  {
    return 1;
  }

  // Edge table, neighbours and a consistent orientation.
  timer->StartTimer();
  vtkRemeshHostSurface::Options hostOptions;
  hostOptions.RepairOrientation = this->RepairOrientation;
  // The host takes over the prepared points and triangles.
  const vtkRemeshHostSurface host = vtkRemeshHostSurface::Build(
    std::move(prepared.Points), std::move(prepared.Triangles), prepared.Bounds, hostOptions);
  timer->StopTimer();
  times.Host = timer->GetElapsedTime();
  if (this->ReportProgress(0.55))
  {
    return 1;
  }

  // Feature edges, corners and the lines between corners (paper §2).
  timer->StartTimer();
  vtkRemeshFeatureDetection detection;
  detection.FeatureAngle = this->FeatureAngle;
  detection.CornerAngle = this->CornerAngle;
  detection.DetectRidges = this->DetectRidges;
  detection.FaceRegions = std::move(faceRegions);
  if (userLines)
  {
    detection.UserEdges =
      vtkRemeshSurfaceOutput::MatchUserEdges(userLines, host, prepared.MergeTolerance);
  }
  vtkRemeshFeatures features = detection.Execute(host);
  if (features.UnmatchedUserSegments > 0)
  {
    vtkWarningMacro(<< features.UnmatchedUserSegments
                    << " user feature segment(s) match no edge of the surface and are ignored.");
  }
  timer->StopTimer();
  times.Features = timer->GetElapsedTime();
  if (this->ReportProgress(0.75))
  {
    return 1;
  }

  // Patches by flood fill across smooth edges, with their boundary loops.
  timer->StartTimer();
  const vtkRemeshPatches patches = vtkRemeshPatchRecovery().Execute(host, features);
  if (!patches.Status.Ok)
  {
    vtkWarningMacro("Patch boundaries: " << patches.Status.Message << ".");
  }
  timer->StopTimer();
  times.Patches = timer->GetElapsedTime();
  if (this->ReportProgress(0.85))
  {
    return 1;
  }

  // Outputs: the prepared surface with patch ids and corners, and the lines.
  timer->StartTimer();
  vtkRemeshSurfaceOutput::WriteSurface(input, prepared, host, features, patches, surface);
  vtkRemeshSurfaceOutput::WriteLines(features, surface->GetPoints(), lines);
  timer->StopTimer();
  times.Output = timer->GetElapsedTime();
  vtkRemeshSurfaceOutput::WriteCounts(prepared, host, features, patches, surface->GetFieldData());
  vtkRemeshSurfaceOutput::WriteCounts(prepared, host, features, patches, lines->GetFieldData());
  vtkRemeshSurfaceOutput::WriteTimes(times, surface->GetFieldData());
  this->ReportProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSurfaceFeatureRecovery::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FeatureAngle: " << this->FeatureAngle << "\n";
  os << indent << "CornerAngle: " << this->CornerAngle << "\n";
  os << indent << "DetectRidges: " << (this->DetectRidges ? "On" : "Off") << "\n";
  os << indent << "MergePoints: " << (this->MergePoints ? "On" : "Off") << "\n";
  os << indent << "RelativeMergeTolerance: " << this->RelativeMergeTolerance << "\n";
  os << indent << "RepairOrientation: " << (this->RepairOrientation ? "On" : "Off") << "\n";
  os << indent << "RegionArrayName: " << (this->RegionArrayName ? this->RegionArrayName : "(none)")
     << "\n";
}
