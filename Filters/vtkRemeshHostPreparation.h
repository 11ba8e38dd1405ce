// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshHostPreparation
 * @brief turns any vtkPolyData into a clean triangulation to regrid.
 *
 * Consumes a vtkPolyData (points, polygons, strips; vertices and lines are
 * put aside and counted) and produces a vtkRemeshPreparedSurface: points in
 * double precision with coincident points merged within a tolerance relative
 * to the bounding-box diagonal, triangles only (polygons ear-cut, quads split
 * along their shorter diagonal, strips unrolled), faces with a repeated vertex,
 * zero area or the same vertices as an earlier face dropped, points no face
 * uses dropped, and the map from every face back to its input cell. Faces that
 * use a point with a NaN or infinite coordinate are dropped and counted.
 *
 * Cost: O(n log n) in the number of input points (one sort), linear in cells.
 * The result does not depend on the number of threads.
 */
#ifndef vtkRemeshHostPreparation_h
#define vtkRemeshHostPreparation_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshPreparedSurface

class vtkPolyData;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshHostPreparation
{
public:
  /// Merge points closer than this fraction of the bounding-box diagonal.
  /// 0 merges exactly coincident points only; negative disables merging.
  double RelativeMergeTolerance = 1e-6;

  /// Faces whose doubled area is at most this fraction of their longest
  /// edge squared count as zero-area (collinear) and are dropped.
  double RelativeAreaTolerance = 1e-12;

  vtkRemeshPreparedSurface Execute(vtkPolyData* input) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshHostPreparation.h
