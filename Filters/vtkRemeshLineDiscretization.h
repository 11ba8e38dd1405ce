// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshLineDiscretization
 * @brief new points along every discrete line, spaced by the desired size.
 *
 * Consumes the host, its features and patches and a sizing field; appends to
 * a vtkRemeshMeshPoints one point per corner that a line ends at (its host
 * position, kept exactly) and the inner points of every line, at equal steps
 * of the integral of 1/h along the line's arc length. Each line gets at least
 * one segment (closed lines three), and every patch boundary loop at least
 * three, so no loop degenerates. The points are shared by every patch that a
 * line bounds, which makes the result conforming (paper §3: the lines are
 * meshed first and form the initial front).
 *
 * Each point records a host face and barycentric coordinates on the host edge
 * it lies on (for data transfer).
 */
#ifndef vtkRemeshLineDiscretization_h
#define vtkRemeshLineDiscretization_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs

#include <cstddef> // for std::size_t
#include <vector>  // for std::vector

class vtkRemeshHostSurface;
class vtkRemeshSizingField;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshLineDiscretization
{
public:
  vtkRemeshLinePoints Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    const vtkRemeshSizingField& size,
    vtkRemeshMeshPoints& points) const;

  /// Host face and barycentric coordinates of the point at parameter t along
  /// the host edge `edge`, from its vertex `from` to the other.
  static void LocateOnEdge(const vtkRemeshHostSurface& host,
    vtkIdType edge,
    vtkIdType from,
    double t,
    vtkIdType& face,
    double bary[3]);

  /// The segment of `line` (from its vertex i to i + 1) that holds the point
  /// x: the closest, searched forward from segment `first` (a line's points
  /// are in order along it) and stopped at the first one within `tolerance`;
  /// `t` is the parameter of the closest point on it.
  static std::size_t FindSegment(const vtkRemeshHostSurface& host,
    const vtkRemeshLine& line,
    const double x[3],
    std::size_t first,
    double tolerance,
    double& t);

private:
  /// Pass 4: splits every chord that encloses a point with its host path
  /// (`along`: per line point, its place i + t along the line's vertices);
  /// returns the number of splits. Points are bucketed in cells h wide.
  static vtkIdType SplitChordsAroundPoints(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    double h,
    vtkRemeshMeshPoints& points,
    std::vector<std::vector<double>>& along,
    vtkRemeshLinePoints& result);
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshLineDiscretization.h
