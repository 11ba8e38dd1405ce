// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshCornerInsertion
 * @brief puts given points into a patch's finished triangulation.
 *
 * A pinch corner (a vertex where parts of the input touch) that lies on none
 * of a patch's lines is not on the patch's front, so the advancing front
 * meshes the patch without it and the parts would come apart there. When the
 * local remesher, which keeps such corners, cannot mesh the patch, the
 * corner goes into the front's triangulation afterwards: into the triangle
 * closest to it (split into three), onto an edge when it lies on one (the
 * two triangles there split into four), or in place of an interior point at
 * its position. The edge swaps and smoothing of the improvement that follow
 * repair the shape around it. Topology and orientation stay: V - E + F does
 * not change.
 *
 * Cost: a scan over the patch's triangles per inserted point.
 */
#ifndef vtkRemeshCornerInsertion_h
#define vtkRemeshCornerInsertion_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshMeshPoints

#include <cstddef> // for std::size_t
#include <vector>  // for std::vector

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshCornerInsertion
{
public:
  /// Inserts each point of `corners` (ids in `points`) that the triangles
  /// from triangle `first` on (3 ids each in `triangles`) do not use yet into
  /// those triangles; returns how many went in.
  static vtkIdType Execute(const vtkRemeshMeshPoints& points,
    const std::vector<vtkIdType>& corners,
    std::size_t first,
    std::vector<vtkIdType>& triangles);
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshCornerInsertion.h
