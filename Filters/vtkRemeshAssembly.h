// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshAssembly
 * @brief the new mesh as a vtkPolyData, with the input's data carried over.
 *
 * Writes the points (at the requested precision) and triangles of all
 * patches, interpolates every point array of the input at each new point
 * from its host face and barycentric coordinates (surface-to-surface
 * interpolation, paper §5), copies every cell array from the input cell
 * under each triangle's host face, and adds PatchId / HostFaceId /
 * HostBarycentric on request. It also measures the shape of the result.
 */
#ifndef vtkRemeshAssembly_h
#define vtkRemeshAssembly_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkPolyData;
class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshAssembly
{
public:
  /// Shape of a triangulation.
  struct Quality
  {
    vtkIdType Triangles = 0;
    double MeanQuality = 0.0; ///< mean of 4 sqrt(3) A / (l1^2 + l2^2 + l3^2)
    double MinimumQuality = 0.0;
    double LowQualityFraction = 0.0; ///< triangles with quality < 0.5
    double MinimumAngle = 0.0;       ///< degrees
    double MaximumAngle = 0.0;       ///< degrees
    double EdgesInBand = 0.0;        ///< fraction of edges within [h / sqrt 2, h sqrt 2]
    /// Smallest angle of the triangles that have no corner point (degrees):
    /// at a corner the input's own angle may force a smaller one.
    double MinimumAngleAwayFromCorners = 0.0;
    /// Largest angle of the triangles that have no corner point (degrees).
    double MaximumAngleAwayFromCorners = 0.0;
    vtkIdType SmallAngleTriangles = 0;          ///< smallest angle below 25 degrees
    vtkIdType SmallAngleTrianglesAtCorners = 0; ///< of those, the ones with a corner point
    /// Smallest angle of the triangles that no corner forces (degrees): a
    /// triangle is forced when it lies in a sector of a corner (the
    /// triangles round the corner between two of its lines) narrower than
    /// 25 degrees, which no triangulation can fill with larger angles.
    /// Needs the flags of InNarrowCornerSector (Measure with `forced`);
    /// else the smallest angle.
    double MinimumAngleUnforced = 0.0;
    vtkIdType SmallAngleTrianglesForced = 0; ///< small-angle triangles in such sectors
  };

  bool PointsDouble = true;
  bool GeneratePatchIds = true;
  bool GenerateHostFaceIds = false;

  /// `triangles` has 3 ids per triangle, `trianglePatch` and `triangleHost`
  /// one entry per triangle.
  void Execute(vtkPolyData* input,
    const vtkRemeshPreparedSurface& prepared,
    const vtkRemeshHostSurface& host,
    const vtkRemeshMeshPoints& points,
    const std::vector<vtkIdType>& triangles,
    const std::vector<vtkIdType>& trianglePatch,
    const std::vector<vtkIdType>& triangleHost,
    vtkPolyData* output) const;

  /// Removes the points no triangle uses (left by a front that was reopened)
  /// and renumbers the triangles; returns how many were removed. With
  /// `newIds`, also each old point's new id (-1 if removed).
  static vtkIdType DropUnusedPoints(vtkRemeshMeshPoints& points,
    std::vector<vtkIdType>& triangles,
    std::vector<vtkIdType>* newIds = nullptr);

  /// The edges of a triangulation (3 point ids per triangle), each once as
  /// (smaller, larger) point id, ordered by smaller then larger id. Linear
  /// (a counting sort by the smaller point); points no triangle uses do not
  /// count.
  static std::vector<std::array<vtkIdType, 2>> Edges(const std::vector<vtkIdType>& triangles);

  /// Shape measures of a triangulation; edges judged against size h;
  /// `forced` flags the triangles that a corner forces (InNarrowCornerSector).
  static Quality Measure(const vtkRemeshMeshPoints& points,
    const std::vector<vtkIdType>& triangles,
    double h,
    const std::vector<char>* forced = nullptr);

  /// Per triangle: whether it lies in a sector of a corner point narrower
  /// than `degrees` (the triangles round the corner between two line edges,
  /// or a boundary).
  static std::vector<char> InNarrowCornerSector(const vtkRemeshMeshPoints& points,
    const std::vector<vtkIdType>& triangles,
    const vtkRemeshLinePoints& lines,
    double degrees);
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshAssembly.h
