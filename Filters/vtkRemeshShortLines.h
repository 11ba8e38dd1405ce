// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshShortLines
 * @brief merges the two corners of a line far shorter than the mesh size.
 *
 * CAD tessellations and scans have lines of a small fraction of h between
 * two corners: where a sliver face meets two others, where two ridges
 * almost meet at one point. Discretised, such a line is one segment of that
 * length, and every triangle on it is a needle (its angle opposite the
 * segment about length / h radians), on both patches that it separates.
 *
 * A line between two different corners, whose host path is shorter than
 * Length, gives up its segment: its two corners become one point of the new
 * mesh (the corner on more lines, or the first), and the lines that ended
 * at the other corner end there now. Every input point of the line stays
 * within Length of the merged point. A collapse is refused when a patch
 * loop would keep fewer than three sides, when a side would join a point
 * to itself or repeat another side, come to a point twice, or turn there by
 * less than MinimumLoopAngle (the end of a strip narrower than the line),
 * or when two lines would share a segment: patches and the conforming
 * boundary stay as they were. One exception: a sliver patch of one loop,
 * of area below Length^2, whose loop is a line shorter than Length / 2 and two
 * one-segment lines from one corner to its two ends (a CAD sliver face
 * where a thin part meets a body) vanishes: its two lines come to share one
 * segment, the patch has no triangle (VanishedPatches of the line points),
 * and a patch that had it as an island is meshed across the slit that its
 * loop round it becomes (SlitLoops of the line points: one hole fewer). Where the front or the
 * local remesher still cannot mesh a patch with a merged corner, or only with a flawed mesh, the
 * remesher meshes again with that patch's lines kept (Keep). A merged point
 * stays where it is: a further short line at it (two short lines in a row)
 * brings its other corner to that point when the line's input points stay
 * within Length of it, so no chain of merges drifts further than Length.
 * Closed lines are left alone; an internal line (inside one patch,
 * met twice along its loop) is merged like the others.
 *
 * Works on the discretised lines (vtkRemeshLinePoints): the collapsed line
 * keeps one point, the merged corner; the other corner's point is no longer
 * used and its host vertex's CornerPoint is the merged point.
 */
#ifndef vtkRemeshShortLines_h
#define vtkRemeshShortLines_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs

#include <vector> // for std::vector

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshShortLines
{
public:
  double Length = 0.0; ///< absolute; 0 or less: no line collapses
  /// Patches round which no corner merges (one flag per patch, or empty).
  std::vector<char> Keep;

  struct Result
  {
    vtkIdType Collapsed = 0;
    vtkIdType Vanished = 0;    ///< sliver patches left with no triangle
    std::vector<char> Lines;   ///< per line: collapsed
    std::vector<char> Patches; ///< per patch: has a merged corner on its loops
  };

  /// Smallest angle (degrees) that a patch loop may come to turn by at the
  /// merged point: the two lines that met the short one must not close
  /// onto each other (the end of a strip narrower than the short line).
  double MinimumLoopAngle = 20.0;

  /// Collapses the short lines of `lines` (the discretised `features`,
  /// whose points are in `points`).
  Result Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    const vtkRemeshMeshPoints& points,
    vtkRemeshLinePoints& lines) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshShortLines.h
