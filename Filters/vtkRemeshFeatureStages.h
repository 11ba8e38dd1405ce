// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshFeatureStages
 * @brief the feature-recovery stages in order: prepare, host, features, patches.
 *
 * Runs vtkRemeshHostPreparation, vtkRemeshHostSurface, vtkRemeshFeatureDetection
 * and vtkRemeshPatchRecovery on a vtkPolyData (paper §2) and keeps their
 * products, the seconds each took, and the warnings a filter should show.
 * Shared by vtkSurfaceFeatureRecovery and vtkDiscreteSurfaceRemesher so both
 * treat the input the same way. Silent: problems come back as text.
 */
#ifndef vtkRemeshFeatureStages_h
#define vtkRemeshFeatureStages_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshHostSurface.h"                    // for vtkRemeshHostSurface
#include "vtkRemeshSurfaceOutput.h"                  // for StageTimes
#include "vtkRemeshTypes.h"                          // for the structs

#include <array>      // for std::array
#include <functional> // for std::function
#include <string>     // for std::string
#include <vector>     // for std::vector

class vtkAlgorithm;
class vtkInformation;
class vtkObject;
class vtkPolyData;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshFeatureStages
{
public:
  double FeatureAngle = 30.0;
  double CornerAngle = 45.0;
  bool DetectRidges = true;
  bool MergePoints = true;
  double RelativeMergeTolerance = 1e-6;
  bool RepairOrientation = true;
  std::string RegionArrayName;
  /// Optional: the map from the input's space to the host's (see
  /// vtkRemeshFeatureDetection::Stretch); the input comes already mapped.
  std::vector<double> Stretch;

  // Products (valid when Execute returned an Ok status).
  vtkRemeshPreparedSurface Prepared;
  vtkRemeshHostSurface Host;
  vtkRemeshFeatures Features;
  vtkRemeshPatches Patches;
  vtkRemeshSurfaceOutput::StageTimes Times;
  std::vector<std::string> Warnings;
  bool Aborted = false;

  /// The settings above from a public filter that has them, under the same
  /// names (vtkSurfaceFeatureRecovery, vtkDiscreteSurfaceRemesher).
  template <typename Filter>
  void SetFrom(Filter* filter)
  {
    this->FeatureAngle = filter->GetFeatureAngle();
    this->CornerAngle = filter->GetCornerAngle();
    this->DetectRidges = filter->GetDetectRidges();
    this->MergePoints = filter->GetMergePoints();
    this->RelativeMergeTolerance = filter->GetRelativeMergeTolerance();
    this->RepairOrientation = filter->GetRepairOrientation();
    this->RegionArrayName = filter->GetRegionArrayName() ? filter->GetRegionArrayName() : "";
  }

  /// The input ports of both public filters: 0 the surface, 1 optional
  /// feature edges (line cells), both vtkPolyData.
  static int FillInputPortInformation(int port, vtkInformation* info);

  /// Runs the stages. `progress(fraction)` is called between stages (0..1)
  /// and returns true to abort. A failed status names the problem.
  vtkRemeshStatus Execute(vtkPolyData* input,
    vtkPolyData* userLines,
    const std::function<bool(double)>& progress);

  /// Features smaller than the mesh: ridges on the border of a patch whose
  /// area is below `area` and whose bounding box diagonal is below
  /// 2 sqrt(area) are no longer ridges (noise on scans and terrains
  /// makes islands of a few faces), and lines and patches are found again
  /// (up to three rounds: merged islands may leave new ones). Boundary,
  /// non-manifold, region and user lines stay. Returns the ridge edges
  /// dropped.
  vtkIdType SuppressSmallPatches(double area);

  /// Features narrower than the mesh: the ridge lines that run beside other
  /// lines closer than `width` along their whole length
  /// (vtkRemeshNarrowStrips) are no longer ridges, and lines and patches are
  /// found again. Returns the ridge edges dropped.
  vtkIdType SuppressNarrowStrips(double width);

  /// Corners where a line turns by more than the corner angle at a vertex
  /// but not between its points `length` back and ahead (the jags of a scan's
  /// boundary) are no longer corners: the lines through them join. Returns
  /// how many corners that drops.
  vtkIdType MeasureTurnsOver(double length);

  /// Reports `fraction` as the progress of `filter`; true if it is to abort
  /// (CheckAbort from VTK 9.3 on, AbortExecute before). Both public filters
  /// report their progress through this.
  static bool ReportProgress(vtkAlgorithm* filter, double fraction);

  /// Shows the warnings and a failed status as messages of `filter` (error
  /// text prefixed by `what`). True if the filter should go on; else
  /// `result` is what RequestData returns (0 after an error, 1 on abort).
  bool Report(vtkObject* filter,
    const vtkRemeshStatus& status,
    const char* what,
    int& result) const;

private:
  /// Feature detection on the host with this object's parameters, its face
  /// regions and user edges, and the ridge edges `suppressed` (may be empty).
  vtkRemeshFeatures DetectFeatures(const std::vector<char>& suppressed) const;

  /// `Suppressed` gets the ridge edges flagged in `edges`, and features and
  /// patches are found again; returns the edges newly suppressed.
  vtkIdType Suppress(const std::vector<char>& edges);
  /// Features and patches found again with the current settings.
  void Redetect();

  // Kept from Execute for SuppressSmallPatches.
  std::vector<int> FaceRegions;
  std::vector<std::array<vtkIdType, 2>> UserEdges;
  // Ridge edges that are no longer features (per host edge; empty: none).
  std::vector<char> Suppressed;
  double TurnScale = 0.0; // see MeasureTurnsOver
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshFeatureStages.h
