// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshFeatureDetection
 * @brief marks feature edges and corners of a host and chains them into lines.
 *
 * Consumes a vtkRemeshHostSurface and produces vtkRemeshFeatures (paper §2):
 * - an edge kind per host edge: non-manifold (three or more faces), boundary
 *   (one face), region border (its two faces carry different labels), user
 *   (given in UserEdges), ridge (the normals of its two faces differ by more
 *   than FeatureAngle; a face wound against its neighbour is compared with its
 *   normal reversed, so a flip never fakes a ridge), else smooth — the first
 *   that applies, in that order;
 * - corners: vertices on exactly one feature edge, on more than two, on two
 *   whose directions turn by more than CornerAngle or that are of different
 *   kinds, and non-manifold vertices (faces around them form several fans);
 * - lines: chains of feature edges from corner to corner; a closed chain with
 *   no corner gets one at its smallest vertex id.
 *
 * Cost: linear in the number of edges. Identical result for any thread count.
 */
#ifndef vtkRemeshFeatureDetection_h
#define vtkRemeshFeatureDetection_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for vtkRemeshFeatures

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshFeatureDetection
{
public:
  /// Dihedral angle (degrees) between face normals above which an edge is a ridge.
  double FeatureAngle = 30.0;
  /// Turn (degrees) between the two line edges at a vertex above which it is a corner.
  double CornerAngle = 45.0;
  /// Length over which a turn is measured too (0: at the vertex only): a
  /// vertex that turns by more than CornerAngle is a corner only if the
  /// chain of feature edges through it also turns by more between its
  /// points TurnScale back and ahead.
  double TurnScale = 0.0;
  /// Optional, a symmetric 3 x 3 map (row-major) from the input's space to
  /// the host's (a stretched mesh is made as an isotropic one of the input
  /// squeezed along the stretch direction): angles between normals and
  /// between line edges are then measured back in the input's space. Empty:
  /// the host's space is the input's.
  std::vector<double> Stretch;
  /// Optional region label per host face; edges between different labels are lines.
  std::vector<int> FaceRegions;
  /// Optional user feature edges as host vertex pairs.
  std::vector<std::array<vtkIdType, 2>> UserEdges;
  /// Mark ridges (off: only boundary, non-manifold, region and user edges).
  bool DetectRidges = true;
  /// Optional, per host edge: 1 = never a ridge (a feature too small for the
  /// mesh, see vtkRemeshFeatureStages::SuppressSmallPatches).
  std::vector<char> SuppressedRidges;

  vtkRemeshFeatures Execute(const vtkRemeshHostSurface& host) const;
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshFeatureDetection.h
