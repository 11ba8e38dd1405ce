// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RemeshTestShapes.h
 * @brief generated test surfaces, from VTK sources or built by hand.
 */
#ifndef RemeshTestShapes_h
#define RemeshTestShapes_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array> // for std::array
#include <string>
#include <vector> // for std::vector

namespace RemeshTestShapes
{
/// Unit cube from vtkCubeSource: 6 quads on 24 points (merging gives 8).
vtkSmartPointer<vtkPolyData> Cube();
/// Cube of 12 triangles on 8 shared points.
vtkSmartPointer<vtkPolyData> TriangulatedCube();
/// Capped cylinder from vtkCylinderSource (quads, two polygon caps).
vtkSmartPointer<vtkPolyData> CappedCylinder(int resolution = 32);
/// UV sphere from vtkSphereSource (triangles).
vtkSmartPointer<vtkPolyData> Sphere(int theta = 32, int phi = 16);
/// The unit sphere (96 x 48) with every point moved radially by up to 0.5%
/// (seed 7): facet ridges everywhere, as bench/make_unseen_surfaces.py's.
vtkSmartPointer<vtkPolyData> NoisySphere();
/// Torus (genus 1) from vtkParametricTorus.
vtkSmartPointer<vtkPolyData> Torus();
/// Open unit square from vtkPlaneSource (quads), resolution x resolution.
vtkSmartPointer<vtkPolyData> OpenSquare(int resolution = 4);
/// The open unit square of OpenSquare(resolution) whose boundary points
/// but the four corners move across the side by `amplitude`, in and out in
/// turn: a jagged boundary that turns at every point, as a scan's does.
vtkSmartPointer<vtkPolyData> SquareWithJaggedBoundary(int resolution, double amplitude);
/// VTK's Dini surface (96 x 48, open): at its pinched end (v = 0.001) the
/// faces are slivers 3.8 long and 7e-4 wide round the axis, with ridges
/// between them, so lines run closer together than a thousandth of the size.
vtkSmartPointer<vtkPolyData> PinchedDini();
/// Three triangles sharing one edge (a non-manifold "book" of three pages).
vtkSmartPointer<vtkPolyData> ThreeFacesOnOneEdge();
/// Two unit squares (two triangles each) folded along x = 0 by `angle` degrees
/// (0 = flat).
vtkSmartPointer<vtkPolyData> Fold(double angle);
/// Open strip y in [0, 1]: flat for x in [0, 10] (one long quad), then a
/// quarter-circle fillet of radius 1 about the line x = 10, z = 1 in 8 facets
/// that meet at 11.25 degrees (one patch at the default feature angle).
vtkSmartPointer<vtkPolyData> StripWithFillet();
/// Open plate y in [0, 10]: flat for x in [-5, 5] (one quad), then at each
/// end a fillet of radius 1 that turns down by 45 degrees in 3 facets (one
/// patch at the default feature angle). The fillets tilt the vertex normals
/// at all four corners of the flat quad, so that its diagonal would bend.
vtkSmartPointer<vtkPolyData> PlateBetweenFillets();
/// Open prism z in [0, 2] over a teardrop: the unit circle about the origin
/// from its upper to its lower tangent point through x = -1 (24 facets),
/// and the two tangents from there to the sharp edge at (3, 0) (4 facets
/// each; a 39 degree wedge). One patch: the sharp edge is an internal line
/// from one boundary loop to the other, as a wing's trailing edge.
vtkSmartPointer<vtkPolyData> TeardropPrism();
/// Closed slab z in [0, 1] over a stadium: two half circles of radius 1
/// about (4, 0) and (-4, 0) (12 facets each) joined by the straight sides
/// y = 1 and y = -1, each a single edge; the caps are fans from their
/// centres. The outlines of the caps are ridges: lines with a straight
/// edge 8 long between arcs of 0.26 long edges, as a CAD face's outline.
vtkSmartPointer<vtkPolyData> RoundedSlab();
/// Open curved plate z = 2 (x^2 + y^2) + 0.6 |x| w(y) over [-1, 1]^2 (a
/// 40 x 40 grid, split into triangles): a crease along x = 0 whose sides
/// meet at 62 degrees for |y| < 0.5 and that fades out by |y| = 0.8, so
/// that at the default feature angle it is an internal line of the one
/// patch.
vtkSmartPointer<vtkPolyData> CreasedPlate();
/// Open tube of radius 1 and the given length along z, one strip of
/// triangles from end to end (every face a sliver when length >> 2 pi / n),
/// as in some exported wing and duct surfaces.
vtkSmartPointer<vtkPolyData> SliverTube(int n = 24, double length = 8.0);
/// Open roof z = -|y| over [0, 4] x [-2, 2] (a 90 degree ridge along y = 0,
/// unit squares split into two triangles) with a hole of one sliver face
/// at the ridge: the face (1, 0), (2, 0), (1.5, 0.05) is missing, so the
/// hole's boundary is the ridge edge between two corners and a nearly
/// straight path of two edges between the same two corners (a scan's
/// one-face hole beside a ridge).
vtkSmartPointer<vtkPolyData> RoofWithSliverHole();
/// Flat disc of radius 2 in z = 0 (Delaunay triangulation of points on
/// concentric circles, each turned a little from the last) with an integer
/// cell array "Region": 1 inside the circle of radius 1, 2 in the ring
/// between radius 1 and 1 + gap where y > -0.5 (an arc that ends at two
/// corners on the circle), 0 elsewhere. A region array makes the borders
/// lines: the arc runs beside the circle, closer than a chord of size h
/// sags when gap < h^2 / 8.
vtkSmartPointer<vtkPolyData> DiscWithNarrowArc(double gap);
/// Flat convex gable in z = 0, facing +z: a 2 x 1 rectangle under a roof
/// whose two slopes rise to y = 3 and end at a flat top of width `top`
/// (the boundary turns 63 degrees at each end of it: two corners joined
/// by one short line).
vtkSmartPointer<vtkPolyData> GableWithShortTop(double top);
/// Closed block [0, 4] x [0, 2] x [0, 1] whose top edge along x at y = 2
/// is cut by a 45 degree chamfer of `chamfer` on each side (a strip
/// chamfer sqrt 2 wide between two 45 degree ridges); large faces, the two
/// pentagon ends as given (the preparation splits them).
vtkSmartPointer<vtkPolyData> ChamferedBlock(double chamfer);
/// Open sheet x in [0, 4] swept along x from a profile of (y, z) points
/// (one quad per profile segment): where the profile turns by more than
/// the feature angle, a ridge runs along x.
vtkSmartPointer<vtkPolyData> ExtrudedProfile(const std::vector<std::array<double, 2>>& profile);
/// Unit square in z = 0 cut into five convex regions (integer cell array
/// "Region", fan-triangulated) whose borders meet y = 0.5 at three corners
/// A (0.5, 0.5), B = A + (s1, 0) and C = B + (s2, 0): a line from A down to
/// (0.25, 0), one from B up to (B.x, 1) and one from C down to (0.75, 0);
/// AB and BC are two short lines in a row (region 1 below them, 0 and 2
/// above).
vtkSmartPointer<vtkPolyData> SquareWithTwoShortLinesInARow(double s1, double s2);
/// Flat square [0, 4]^2 in z = 0 (8 triangles) with an integer cell array
/// "Region": 1 on the one face B (1, 2), C (3, 2), A (2, 2.3), whose angle
/// at A is 146.6 degrees, 0 elsewhere. As a region patch it is one sliver
/// face between lines: B and C are corners, A is a bend of the line B-A-C
/// (33 degrees, no corner), as a CAD tessellation's sliver face between
/// ridges.
vtkSmartPointer<vtkPolyData> SquareWithObtuseRegion();
/// Flat unit square in z = 0, a grid of 0.1 with one more column of width
/// `step` after x = 0.5 (sliver faces), and an integer cell array "Region".
/// With `strip` false: 0 left of x = 0.5 below y = 0.5 and left of x = 0.5 +
/// step above, 1 right of that below y = 0.5, 2 right of it above. The region
/// lines meet y = 0.5 at (0.5, 0.5) and (0.5 + step, 0.5): a line of length
/// `step` between two corners, as where a CAD sliver face meets two others.
/// With `strip` true: 1 on the sliver column below y = 0.5, 0 elsewhere: a
/// strip `step` wide whose end is a line of that length.
vtkSmartPointer<vtkPolyData> SquareWithRegionStep(double step, bool strip);
/// Flat square [0, 4]^2 in z = 0 (8 triangles) with an integer cell array
/// "Region": 1 on the one face J (0.5, 2), (3.5, 2 -+ 3 tan(angle / 2)), a
/// wedge of `angle` degrees at the corner J, 0 elsewhere.
vtkSmartPointer<vtkPolyData> SquareWithWedgeRegion(double angle);
/// Flat square [0, 4]^2 in z = 0 (8 triangles) with an integer cell array
/// "Region": 1 on the one sliver face C (2.5, 2), A (3, 2), B (3, 2.01), 0
/// elsewhere: an island of the region 0.01 wide at A - B, its two long
/// sides 0.5 long, as a CAD sliver face between two others.
vtkSmartPointer<vtkPolyData> SquareWithSliverRegion();
/// Moebius strip of radius 1 and width 0.5 (48 x 4 quads split into
/// triangles): no orientation makes every edge's two faces agree.
vtkSmartPointer<vtkPolyData> MoebiusStrip();
/// L-shaped prism (closed, 8 side faces + 2 caps, triangulated as fans).
vtkSmartPointer<vtkPolyData> LShape();
/// Two tetrahedra that touch at one vertex only.
vtkSmartPointer<vtkPolyData> TetrahedraTouchingAtAVertex();
/// Copy of `input` rotated about (1, 2, 3) by 37 degrees and scaled by `scale`.
vtkSmartPointer<vtkPolyData> RotatedAndScaled(vtkPolyData* input, double scale);
/// Copy of `input` with the cell `cell` reversed.
vtkSmartPointer<vtkPolyData> WithCellReversed(vtkPolyData* input, vtkIdType cell);
/// Reads a surface as surface-remesh does; nullptr if it cannot.
vtkSmartPointer<vtkPolyData> Read(const std::string& path);
}

#endif
