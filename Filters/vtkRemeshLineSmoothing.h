// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshLineSmoothing
 * @brief slides the inner points of every line along its host polyline to
 * raise the worst triangle around them.
 *
 * Line points are fixed while the patches are meshed (they are the front's
 * first sides, shared by the patches on both sides). Afterwards a line point
 * may move along its line without leaving it or breaking conformity: where
 * two lines run close together, points spaced evenly on each make needles
 * between them that no swap or inner move can open. Each inner point tries a
 * few places between its two neighbours on the line (in arc length); the
 * best is kept if it raises the smallest angle of all the triangles around
 * it, in every patch, and turns none of them by more than 60 degrees (the
 * angle at a neighbour along the line, which a slide along a straight line
 * leaves as it is, counts only where it gets worse: at the corner of an
 * acute sector it is the sector's angle and would hide every gain). Corners
 * never move. The point's host face and barycentric coordinates follow (on
 * the host edge that holds it).
 *
 * Cost: linear in the number of line points per sweep.
 */
#ifndef vtkRemeshLineSmoothing_h
#define vtkRemeshLineSmoothing_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs

#include <vector> // for std::vector

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshLineSmoothing
{
public:
  /// Sweeps over all lines.
  int Sweeps = 2;
  /// Only points of triangles with an angle below this (degrees) move.
  double Angle = 30.0;

  /// Moves points in place; returns the number of moves kept. When given,
  /// `near` flags (one per point) the moved points and their neighbours.
  vtkIdType Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshLinePoints& lines,
    const std::vector<vtkIdType>& triangles,
    vtkRemeshMeshPoints& points,
    std::vector<char>* near = nullptr) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshLineSmoothing.h
