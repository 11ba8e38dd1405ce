// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshSurfaceOutput
 * @brief converts between VTK data and the plain stage structs.
 *
 * The bridge that keeps the stages free of VTK data objects: reads region
 * labels and user feature lines from VTK inputs, and writes the prepared
 * surface, its lines and the counts of every stage as VTK outputs. Shared by
 * the public filters so both name their arrays the same way.
 */
#ifndef vtkRemeshSurfaceOutput_h
#define vtkRemeshSurfaceOutput_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the stage structs
#include "vtkSmartPointer.h"                         // for vtkSmartPointer

#include <array>  // for std::array
#include <string> // for std::string
#include <vector> // for std::vector

class vtkFieldData;
class vtkPoints;
class vtkPolyData;
class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshSurfaceOutput
{
public:
  /// Seconds spent in each stage.
  struct StageTimes
  {
    double Prepare = 0.0;
    double Host = 0.0;
    double Features = 0.0;
    double Patches = 0.0;
    double Output = 0.0;
  };

  /// The host's points as a vtkPoints (double), one copy.
  static vtkSmartPointer<vtkPoints> HostPoints(const vtkRemeshHostSurface& host);

  /// Region label per prepared face from the input's cell array `name`
  /// (one component, any numeric type, rounded). False with a message if the
  /// array is missing or unusable.
  static bool RegionLabels(vtkPolyData* input,
    const char* name,
    const vtkRemeshPreparedSurface& prepared,
    std::vector<int>& labels,
    std::string& message);

  /// Host vertex pairs for every segment of the line cells of `lines`; a line
  /// point farther than `tolerance` from every host vertex maps to -1.
  static std::vector<std::array<vtkIdType, 2>> MatchUserEdges(vtkPolyData* lines,
    const vtkRemeshHostSurface& host,
    double tolerance);

  /// The prepared surface with PatchId, InputCellId, Corner and input data.
  static void WriteSurface(vtkPolyData* input,
    const vtkRemeshPreparedSurface& prepared,
    const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    vtkPolyData* output);

  /// The lines as polylines with LineId, LineKind, Closed, Internal, PatchA,
  /// PatchB, on `points` (those of the surface written by WriteSurface).
  static void WriteLines(const vtkRemeshFeatures& features, vtkPoints* points, vtkPolyData* output);

  /// The lines of a new mesh as polylines through its points, with the same
  /// arrays as WriteLines: `linePoints[l]` are line l's point ids in
  /// `points` (empty: the line is not written, as a line given up). Returns
  /// the lines written.
  static vtkIdType WriteMeshLines(const vtkRemeshFeatures& features,
    const std::vector<std::vector<vtkIdType>>& linePoints,
    vtkPoints* points,
    vtkPolyData* output);

  /// One single-value array per count (NumberOfPatches, NumberOfCorners, ...).
  static void WriteCounts(const vtkRemeshPreparedSurface& prepared,
    const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    vtkFieldData* fieldData);

  /// One single-value array per stage time (TimePrepare, ...), in seconds.
  static void WriteTimes(const StageTimes& times, vtkFieldData* fieldData);
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshSurfaceOutput.h
