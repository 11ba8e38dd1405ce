// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RemeshTestStages.h
 * @brief runs the internal stages in order on a vtkPolyData, for unit tests.
 */
#ifndef RemeshTestStages_h
#define RemeshTestStages_h

#include "vtkRemeshFeatureDetection.h"
#include "vtkRemeshHostPreparation.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshPatchRecovery.h"

struct RemeshTestStages
{
  vtkRemeshPreparedSurface Prepared;
  vtkRemeshHostSurface Host;
  vtkRemeshFeatures Features;
  vtkRemeshPatches Patches;

  static RemeshTestStages Run(vtkPolyData* input,
    const vtkRemeshFeatureDetection& detection = vtkRemeshFeatureDetection(),
    bool repairOrientation = true)
  {
    RemeshTestStages stages;
    stages.Prepared = vtkRemeshHostPreparation().Execute(input);
    vtkRemeshHostSurface::Options options;
    options.RepairOrientation = repairOrientation;
    stages.Host = vtkRemeshHostSurface::Build(stages.Prepared, options);
    stages.Features = detection.Execute(stages.Host);
    stages.Patches = vtkRemeshPatchRecovery().Execute(stages.Host, stages.Features);
    return stages;
  }
};

#endif
