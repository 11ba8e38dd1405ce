// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshSizeFromGeometry
 * @brief where the host's own geometry asks for less than the target size.
 *
 * Two sources, each a ratio r < 1 of the target size h at some points of
 * the host, then graded (the size grows by at most Gradation times the
 * distance) over a sparse grid of cells h/2 wide round the surface
 * (vtkRemeshSizeGrid):
 * - curvature inside a patch: the host faces are grouped per grid cell and
 *   patch (and per edge-connected piece, so the two sides of a thin wall
 *   stay apart); where the mean normals of two neighbouring groups turn by
 *   an angle phi over a distance d (twice that from the host edge between
 *   them to the nearer group's centroid), an edge may turn the surface by
 *   at most TurnAngle: r = TurnAngle d / (phi h), along that host edge. The
 *   groups average the noise of a fine scan over h/2 (groups of a few faces
 *   or more are not compared over less than h/4); on a coarse tessellation
 *   they are its facets, down to a narrow strip round a thin part's nose.
 *   With SurfaceChordTolerance, the same turn also bounds how far a
 *   triangle may leave the curved surface: a triangle of edge l on a surface
 *   of curvature k = phi / d leaves it by up to k l^2 / 6 at its centroid
 *   (a sphere's worst case), at most SurfaceChordTolerance h:
 *   r = sqrt(6 SurfaceChordTolerance d / (phi h)). The smaller ratio wins.
 * - bent lines: a line whose polyline turns by tau over an arc s (measured
 *   over at least h/4 each side) has curvature k = 2 tau / s; its chords may
 *   leave it by at most ChordTolerance h: r = sqrt(8 ChordTolerance / (k h)).
 * - data: with PointSizes, r = size / h at each of those points.
 * Ratios never go below Floor. Features already kept as lines are not
 * curvature: no group is compared across a line edge.
 */
#ifndef vtkRemeshSizeFromGeometry_h
#define vtkRemeshSizeFromGeometry_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs

#include <array> // for std::array
#include <memory> // for std::shared_ptr
#include <vector> // for std::vector

class vtkRemeshHostSurface;
class vtkRemeshSizeGrid;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshSizeFromGeometry
{
public:
  double TurnAngle = 20.0;       ///< degrees an edge may turn the surface by; 0: none
  double SurfaceChordTolerance = 0.0; ///< of h, how far a triangle may leave a curved surface; 0: none
  double ChordTolerance = 0.05;  ///< of h, how far a line's chord may leave it; 0: none
  double Gradation = 0.3;        ///< size growth per unit distance
  double Floor = 0.1;            ///< smallest ratio
  /// Optional: desired sizes (absolute) at points on the host (x, y, z,
  /// size: the input's point data at its vertices, a background mesh's or
  /// point sources' at samples), each a source where below h.
  const std::vector<std::array<double, 4>>* PointSizes = nullptr;

  struct Counts
  {
    vtkIdType CurvatureSources = 0;
    vtkIdType LineSources = 0;
    vtkIdType DataSources = 0; ///< PointSizes below h
    vtkIdType Nodes = 0; ///< grid nodes below the target size
    double SmallestRatio = 1.0;
  };

  /// The grid for target size h, or null where nothing asks for less than h.
  /// `pruned` flags lines that are no longer features (may be empty).
  std::shared_ptr<const vtkRemeshSizeGrid> Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    const std::vector<char>& pruned,
    double h,
    Counts& counts) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshSizeFromGeometry.h
