// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshTriangleGrid
 * @brief uniform grid over the triangles of a surface: the cells each
 * triangle touches, the triangles of each cell, and closest-point queries.
 *
 * A triangle goes into the cells that its bounding box (grown by a slack)
 * overlaps and its plane crosses. The cell size is about the mean triangle
 * extent, grown until the grid has at most `CellsPerTriangle` cells per
 * triangle, so a cell holds a few triangles wherever the surface is.
 *
 * `FindClosest` searches rings of cells around the point's cell, the nearest
 * first, and stops when no triangle outside the rings seen can be closer than
 * the best found: the answer is exact (the closest point of all triangles),
 * not bounded by a search radius. It only reads the grid, so any number of
 * threads may query one grid at once, each with its own `Scratch`.
 *
 * Used by vtkRemeshSelfIntersection (candidate pairs share a cell) and by
 * vtkRemeshFidelity (distances between the new mesh and the host).
 *
 * Cost: building is linear in the number of triangle-cell entries; a query
 * near the surface tests the triangles of a few cells. A point far from every
 * triangle visits every cell up to that distance.
 */
#ifndef vtkRemeshTriangleGrid_h
#define vtkRemeshTriangleGrid_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkSMPTools.h"                             // for vtkSMPTools::For
#include "vtkType.h"                                 // for vtkIdType

#include <array>  // for std::array
#include <vector> // for std::vector

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshTriangleGrid
{
public:
  using Box = std::array<double, 6>; ///< xmin, xmax, ymin, ymax, zmin, zmax

  /// Cells per triangle at most (the cell size grows until it holds).
  double CellsPerTriangle = 4.0;
  /// With more triangles' worth of queries than triangles (a coarse surface
  /// queried by many points), the grid may have CellsPerTriangle times this
  /// many cells, smaller than the triangles, so a query tests fewer of them.
  vtkIdType MinimumCells = 0;
  /// Off: `Boxes` is freed once the grid is built (the queries do not need it).
  bool KeepBoxes = true;
  /// On: Build() runs in the calling thread (called from inside a parallel
  /// loop, where a nested vtkSMPTools loop would only contend with it).
  bool Serial = false;

  /// Calls pass(begin, end) over 0..count: with vtkSMPTools, or at once in
  /// the calling thread when `serial` (see Serial).
  template <typename Pass>
  static void For(bool serial, vtkIdType count, Pass&& pass)
  {
    if (serial)
    {
      pass(0, count);
    }
    else
    {
      vtkSMPTools::For(0, count, pass);
    }
  }

  /// Builds the grid over `triangles` (3 point ids each) of `points` (3
  /// coordinates each); both must outlive the grid. A triangle with
  /// `skip[t] != 0` is left out (`skip` may be empty). Boxes grow by `slack`.
  void Build(const std::vector<double>& points,
    const std::vector<vtkIdType>& triangles,
    const std::vector<char>& skip,
    double slack);

  /// Per-thread scratch of the queries.
  struct Scratch
  {
    std::vector<unsigned> Seen; ///< query stamp per triangle
    unsigned Stamp = 0;
  };

  /// The closest point of all triangles in the grid to `x`.
  struct Closest
  {
    vtkIdType Triangle = -1; ///< -1 when the grid holds no triangle
    double Distance = 0.0;
    double X[3] = { 0, 0, 0 };
    double Bary[3] = { 0, 0, 0 };
  };
  Closest FindClosest(const double x[3], Scratch& scratch) const;

  /// The cell index along `axis` of coordinate `x`, clamped to the grid.
  vtkIdType Index(int axis, double x) const;
  vtkIdType GetNumberOfCells() const
  {
    return this->Dimensions[0] * this->Dimensions[1] * this->Dimensions[2];
  }

  double Origin[3] = { 0, 0, 0 };
  double CellSize = 1.0;
  vtkIdType Dimensions[3] = { 1, 1, 1 };
  std::vector<Box> Boxes; ///< per triangle, grown by the slack (empty without KeepBoxes)
  std::vector<vtkIdType> TriangleCellOffsets, TriangleCells; ///< triangle -> cells
  std::vector<vtkIdType> CellOffsets, CellTriangles;         ///< cell -> triangles, ascending

private:
  template <typename Visit>
  void ForCellsOf(vtkIdType t, double slack, Visit&& visit) const;

  const std::vector<double>* Points = nullptr;
  const std::vector<vtkIdType>* Triangles = nullptr;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshTriangleGrid.h
