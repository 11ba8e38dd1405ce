// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkRemeshVisibility
 * @brief the front's angle of visibility from the local curvature (paper §4.3).
 *
 * A front point close to a side is a candidate for the side's new triangle
 * only if its normal lies within an angle of visibility of the side's host
 * normal, and only such points and sides take part in the checks of the
 * triangle: the other side of a thin part, or a part of the patch that
 * curls back, lies close in space but faces elsewhere. How far a genuine
 * neighbour's normal turns depends on the surface: over a distance s, a
 * surface of curvature k turns by k s. On a side's first tries the angle is
 *
 *     Margin + k s, within [Floor, Ceiling],
 *
 * with k the largest turn per unit length (vtkRemeshSurfaceTurns, groups of
 * host faces h/2 wide) between the group of the side's host face and its
 * neighbours, and s the reach of the candidate search (vtkRemeshAdvancingFront).
 * The relaxed tries take Relaxed wherever.
 *
 * So on a flat or gently curved part the angle is the fixed one it always
 * was; where the surface turns by more than Floor - Margin over the search's
 * reach (a tube, a fillet or a nose not much wider than the mesh size) the
 * neighbours round the bend stay candidates on the first tries, instead of
 * waiting for the relaxed ones. Measured over the shared data at d/100 and
 * d/50: 12 runs change, none of the criteria counts; retries fall
 * by 9 k of 688 k, folds by 2; the DTC hull at d/50 has mean q 0.980 -> 0.983,
 * smallest angle 25.9 -> 30.6 and largest 120.6 -> 110.3 degrees.
 * A ceiling of 80 degrees did better on a tube narrower than the size, but
 * on the DTC hull with ChordError 0.1 the front then capped the bulb's nose
 * with a triangle 0.28 h from its tip (0.15 h before). A smaller floor on
 * flat parts (the paper's other use: a point turned further than the
 * surface can turn is not of this sheet) gave more retries and nothing
 * else at 45 degrees; and the checks of a candidate's triangle must see at
 * least the fixed angle (a narrower one would hide sides the triangle may
 * cross), so it is not used.
 */
#ifndef vtkRemeshVisibility_h
#define vtkRemeshVisibility_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkRemeshTypes.h"                          // for the structs

#include <vector> // for std::vector

class vtkRemeshHostSurface;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkRemeshVisibility
{
public:
  double Margin = 20.0;  ///< degrees beyond the surface's own turn
  double Floor = 70.0;   ///< degrees, first tries
  double Ceiling = 75.0; ///< degrees, first tries
  double Relaxed = 85.0; ///< degrees, relaxed tries

  /// The turn rates of the host for target size h (groups h/2 wide);
  /// `pruned` flags lines that are no longer features (may be empty).
  void Build(const vtkRemeshHostSurface& host,
    const vtkRemeshFeatures& features,
    const vtkRemeshPatches& patches,
    const std::vector<char>& pruned,
    double h);

  /// The largest turn per unit length (radians) between the group of a host
  /// face and its neighbours; 0 before Build, on a flat part or for -1.
  double TurnRate(vtkIdType face) const
  {
    return face >= 0 && static_cast<std::size_t>(face) < this->Rate.size() ? this->Rate[face] : 0.0;
  }

  /// The angle of visibility (degrees) at host face `face` for candidates
  /// up to `reach` away, on a first or a relaxed try.
  double Angle(vtkIdType face, double reach, bool relaxed) const;

private:
  std::vector<float> Rate; ///< per host face
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshVisibility.h
