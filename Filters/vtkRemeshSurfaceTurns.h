// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshSurfaceTurns
 * @brief how much the host's normal turns between neighbouring groups of faces.
 *
 * The host faces are grouped per grid cell (of a given width, from a given
 * origin), patch and edge-connected piece, so the two sides of a thin wall
 * stay apart. For every host edge between two groups of one patch that is
 * no line edge, the mean normals of the two groups turn by an angle phi
 * over a distance d: twice the distance from the edge to the nearer group's
 * centroid (a narrow strip between wide facets, as round a thin part's
 * nose, turns over its own width). Groups of a few faces or more (a fine
 * scan) are not compared over less than half a cell, which averages their
 * noise; on a coarse tessellation the groups are its facets.
 *
 * Used for the curvature sizes (vtkRemeshSizeFromGeometry) and the front's
 * angle of visibility (vtkRemeshVisibility).
 */
#ifndef vtkRemeshSurfaceTurns_h
#define vtkRemeshSurfaceTurns_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs

#include <vector> // for std::vector

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshSurfaceTurns
{
public:
  /// One host edge between two groups (each named by one of its faces):
  /// their normals turn by Angle (radians, above 0) over Distance.
  struct Turn
  {
    vtkIdType Edge;
    vtkIdType First, Second;
    double Angle;
    double Distance;
  };
  struct Result
  {
    std::vector<Turn> Turns;
    std::vector<vtkIdType> FaceGroup; ///< per host face: the face that names its group
  };

  /// The cell width for target size h: h/2, or wider where the host spans
  /// more than 2^21 - 8 such cells along an axis (the grid keys' limit).
  static double CellWidth(const vtkRemeshHostSurface& host, double h);

  /// Cells `cell` wide from `origin`; `pruned` flags lines that are no
  /// longer features (may be empty): their edges are compared across.
  static Result Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    const std::vector<char>& pruned,
    const double origin[3],
    double cell);
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshSurfaceTurns.h
