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
#include "vtkRemeshFeatureStages.h"
#include "vtkRemeshSurfaceOutput.h"
#include "vtkStaticPointLocator.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTimerLog.h"
#include "vtkUnsignedCharArray.h"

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
  return vtkRemeshFeatureStages::FillInputPortInformation(port, info);
}

//------------------------------------------------------------------------------
bool vtkSurfaceFeatureRecovery::ReportProgress(double fraction)
{
  return vtkRemeshFeatureStages::ReportProgress(this, fraction);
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
  // Prepare the host, find feature edges, corners, lines and patches (§2).
  vtkRemeshFeatureStages stages;
  stages.SetFrom(this);
  const vtkRemeshStatus status = stages.Execute(
    input, userLines, [this](double fraction) { return this->ReportProgress(0.9 * fraction); });
  int result = 1;
  if (!stages.Report(this, status, "Cannot recover features", result))
  {
    return result;
  }
  const auto& prepared = stages.Prepared;
  const auto& host = stages.Host;
  const auto& features = stages.Features;
  const auto& patches = stages.Patches;
  vtkNew<vtkTimerLog> timer;
  auto times = stages.Times;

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
