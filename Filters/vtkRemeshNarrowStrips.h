// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshNarrowStrips
 * @brief finds ridge lines that run beside another line closer than the mesh can show.
 *
 * A chamfer or a rounded rim much narrower than the target size h is, on
 * the discrete surface, a strip of faces between two ridges a small
 * fraction of h apart (a CAD part's edge break, a scanned ear's rim, a
 * thin plate's edge). Both ridges are features, but a mesh of size h cannot
 * put triangles between them: the front closes the strip with slivers and
 * caps that lie along it. As one line, the strip is a single sharp edge of
 * the new mesh, and every point of the other ridge stays within Width of
 * it.
 *
 * A ridge line is redundant when every point along it (sampled at most
 * Width / 2 apart) lies within Width of other lines, and it is at least
 * 2 Width long (a short line between two others is a corner's business).
 * Lines are looked at from the least sharp (mean angle between the face
 * normals along it) to the sharpest, so the weaker ridge of a pair goes;
 * a line that a redundant one lay beside is kept, so that no chain of
 * strips drifts further than Width. Boundary, non-manifold, region and
 * user lines are never redundant, but others may lie beside them.
 */
#ifndef vtkRemeshNarrowStrips_h
#define vtkRemeshNarrowStrips_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs

#include <vector> // for std::vector

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshNarrowStrips
{
public:
  double Width = 0.0; ///< absolute; 0 or less: no line is redundant

  /// One flag per line of `features`: 1 where the ridge line is redundant.
  std::vector<char> Execute(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshNarrowStrips.h
