#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Generate the small sample surfaces in Data/.

    /usr/bin/python3 Data/make_sample.py [--out-dir Data] [--no-check]

Writes ``bracket.stl``: a binary STL of an L-shaped bracket, 60 x 40 x 50 mm.
The L profile (base 60 x 8, upright 8 x 50) is extruded 40 mm along y; the
inner corner has a 5 mm fillet, the free end of the base a 3 mm 45-degree
chamfer, and the base has a 14 mm cylindrical through-hole.  So the part has
sharp ridges (90 and 45 degrees), corners, a smooth fillet joining two
planes, closed ridge loops without corners (the hole rims) and genus 1.

It is tessellated the way poor CAD exporters do it, to exercise feature
recovery on bad triangles:

- the planar L-shaped ends are fans from one vertex (long slivers);
- the planar faces around the hole are fans from the four rectangle corners
  to the hole rim (very long, thin triangles);
- fillet and hole walls are single strips of quads split in two.

The result is closed, consistently oriented (outward normals) and manifold;
unless ``--no-check`` is given the script verifies that (edge use counts, a
planar-area check per face, the exact polyhedral volume and the Euler
characteristic of a torus) and, when ``vtkmodules`` is available, also
with vtkCleanPolyData + vtkFeatureEdges. The output is deterministic: only
numpy and the Python standard library are used to make it.
"""

import argparse
import math
import os
import struct
import sys

import numpy as np

# Dimensions (mm).
BASE_LENGTH = 60.0  # x extent of the base
BASE_THICKNESS = 8.0  # z extent of the base, x extent of the upright
UPRIGHT_HEIGHT = 50.0  # z extent of the upright
DEPTH = 40.0  # extrusion along y
FILLET_RADIUS = 5.0  # inner corner
FILLET_SEGMENTS = 6  # 15 degrees each: below the usual 30-degree feature angle
CHAMFER = 3.0  # 45-degree chamfer on the top edge of the base's free end
HOLE_CENTER = (35.0, 20.0)  # (x, y) of the hole axis
HOLE_RADIUS = 7.0
HOLE_SEGMENTS = 32


class Mesh:
    """Indexed triangles with one point per distinct coordinate tuple."""

    def __init__(self):
        self.points = []
        self.index = {}
        self.triangles = []

    def point(self, xyz):
        """Return the id of point ``xyz``, adding it on first use."""
        key = tuple(float(c) for c in xyz)
        if key not in self.index:
            self.index[key] = len(self.points)
            self.points.append(key)
        return self.index[key]

    def triangle(self, a, b, c):
        """Add the triangle (a, b, c) of point ids as given (no reordering)."""
        self.triangles.append((a, b, c))


def profile():
    """The L profile in the (x, z) plane, counter-clockwise, as a list of tuples.

    Counter-clockwise in (x, z) means the profile's normal is -y, so the
    y = 0 end uses this order and the y = DEPTH end the reverse.
    """
    t, r = BASE_THICKNESS, FILLET_RADIUS
    pts = [(0.0, 0.0), (BASE_LENGTH, 0.0), (BASE_LENGTH, t - CHAMFER), (BASE_LENGTH - CHAMFER, t)]
    # Fillet: centre (t + r, t + r), from angle 270 deg down to 180 deg.
    cx, cz = t + r, t + r
    for i in range(FILLET_SEGMENTS + 1):
        angle = math.radians(270.0 - 90.0 * i / FILLET_SEGMENTS)
        pts.append((cx + r * math.cos(angle), cz + r * math.sin(angle)))
    # Snap the fillet's ends onto the planes they are tangent to.
    pts[4] = (t + r, t)
    pts[4 + FILLET_SEGMENTS] = (t, t + r)
    pts += [(t, UPRIGHT_HEIGHT), (0.0, UPRIGHT_HEIGHT)]
    return pts


def hole_ring(z):
    """Hole rim points at height z, counter-clockwise seen from +z."""
    cx, cy = HOLE_CENTER
    ring = []
    for j in range(HOLE_SEGMENTS):
        angle = 2.0 * math.pi * (j + 0.5) / HOLE_SEGMENTS
        ring.append((cx + HOLE_RADIUS * math.cos(angle), cy + HOLE_RADIUS * math.sin(angle), z))
    return ring


def shoelace(poly):
    """Signed area of a 2-D polygon."""
    area = 0.0
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1]):
        area += x0 * y1 - x1 * y0
    return 0.5 * area


def add_oriented(mesh, ids, outward):
    """Add triangle ``ids`` wound so that its normal points along ``outward``.

    Returns the triangle's area; raises if it is degenerate.
    """
    p = np.array([mesh.points[i] for i in ids])
    normal = np.cross(p[1] - p[0], p[2] - p[0])
    length = float(np.linalg.norm(normal))
    if length < 1e-12:
        raise RuntimeError("degenerate triangle %s" % (ids,))
    if float(np.dot(normal, outward)) < 0.0:
        ids = (ids[0], ids[2], ids[1])
    mesh.triangle(*ids)
    return 0.5 * length


def fan_with_hole(mesh, corners, ring, outward):
    """Triangulate a planar rectangle with a hole by fans from its corners.

    ``corners``: the 4 rectangle corners (x, y, z) counter-clockwise seen
    along ``outward`` or against it (the winding is fixed per triangle);
    ``ring``: the hole rim, counter-clockwise seen from +z.  Each rim edge
    goes to the corner whose angular sector (bounded by the directions to
    the rectangle side midpoints) holds the edge's midpoint; where the
    sector changes, the rim vertex there is joined to the whole rectangle
    side.  Returns the total triangle area.
    """
    cx, cy = HOLE_CENTER
    # Sort the corners counter-clockwise (seen from +z) around the hole axis.
    corners = sorted(corners, key=lambda c: math.atan2(c[1] - cy, c[0] - cx))
    mids = [((a[0] + b[0]) / 2, (a[1] + b[1]) / 2) for a, b in zip(corners, corners[1:] + corners[:1])]
    mid_angles = [math.atan2(m[1] - cy, m[0] - cx) for m in mids]

    def sector(angle):
        # Corner k owns the angles between mid_angles[k-1] and mid_angles[k].
        for k in range(4):
            lo, hi = mid_angles[k - 1], mid_angles[k]
            span = (hi - lo) % (2 * math.pi)
            if (angle - lo) % (2 * math.pi) < span:
                return k
        raise RuntimeError("no sector")

    corner_ids = [mesh.point(c) for c in corners]
    ring_ids = [mesh.point(p) for p in ring]
    n = len(ring)
    owners = []
    for j in range(n):
        a, b = ring[j], ring[(j + 1) % n]
        owners.append(sector(math.atan2((a[1] + b[1]) / 2 - cy, (a[0] + b[0]) / 2 - cx)))
    area = 0.0
    for j in range(n):
        area += add_oriented(mesh, (corner_ids[owners[j]], ring_ids[j], ring_ids[(j + 1) % n]), outward)
        nxt = owners[(j + 1) % n]
        if nxt != owners[j]:
            if nxt != (owners[j] + 1) % 4:
                raise RuntimeError("hole rim skips a rectangle side")
            area += add_oriented(mesh, (corner_ids[owners[j]], corner_ids[nxt], ring_ids[(j + 1) % n]), outward)
    return area


def build():
    """Build the bracket; returns (mesh, expected areas per planar face, volume)."""
    mesh = Mesh()
    prof = profile()
    n = len(prof)
    checks = []  # (name, triangulated area, exact polygon area)

    # The two L-shaped ends: fans from the profile's first vertex (0, 0).
    for y, outward in ((0.0, (0.0, -1.0, 0.0)), (DEPTH, (0.0, 1.0, 0.0))):
        ids = [mesh.point((x, y, z)) for x, z in prof]
        area = 0.0
        for i in range(1, n - 1):
            area += add_oriented(mesh, (ids[0], ids[i], ids[i + 1]), outward)
        checks.append(("end y=%g" % y, area, abs(shoelace(prof))))

    # Walls swept from each profile edge; the bottom (edge 0) and the top of
    # the base (edge 3) carry the hole and are done below.
    hole_bottom, hole_top = hole_ring(0.0), hole_ring(BASE_THICKNESS)
    for i in range(n):
        (x0, z0), (x1, z1) = prof[i], prof[(i + 1) % n]
        outward = (z1 - z0, 0.0, -(x1 - x0))  # right of a counter-clockwise edge
        if i == 0:
            corners = [(x0, 0.0, z0), (x1, 0.0, z1), (x1, DEPTH, z1), (x0, DEPTH, z0)]
            area = fan_with_hole(mesh, corners, hole_bottom, outward)
            exact = abs(x1 - x0) * DEPTH - abs(shoelace([p[:2] for p in hole_bottom]))
            checks.append(("bottom", area, exact))
        elif i == 3:
            corners = [(x0, 0.0, z0), (x1, 0.0, z1), (x1, DEPTH, z1), (x0, DEPTH, z0)]
            area = fan_with_hole(mesh, corners, hole_top, outward)
            exact = abs(x1 - x0) * DEPTH - abs(shoelace([p[:2] for p in hole_top]))
            checks.append(("base top", area, exact))
        else:
            a0, b0 = mesh.point((x0, 0.0, z0)), mesh.point((x1, 0.0, z1))
            a1, b1 = mesh.point((x0, DEPTH, z0)), mesh.point((x1, DEPTH, z1))
            add_oriented(mesh, (a0, b0, b1), outward)
            add_oriented(mesh, (a0, b1, a1), outward)

    # Hole wall: one strip of quads; outward (out of the solid) is towards the axis.
    cx, cy = HOLE_CENTER
    for j in range(HOLE_SEGMENTS):
        k = (j + 1) % HOLE_SEGMENTS
        p0, p1 = hole_bottom[j], hole_bottom[k]
        inward = (cx - (p0[0] + p1[0]) / 2, cy - (p0[1] + p1[1]) / 2, 0.0)
        b0, b1 = mesh.point(p0), mesh.point(p1)
        t0, t1 = mesh.point(hole_top[j]), mesh.point(hole_top[k])
        add_oriented(mesh, (b0, b1, t1), inward)
        add_oriented(mesh, (b0, t1, t0), inward)

    volume = abs(shoelace(prof)) * DEPTH - abs(shoelace([p[:2] for p in hole_bottom])) * BASE_THICKNESS
    return mesh, checks, volume


def check(mesh, checks, volume):
    """Raise RuntimeError unless the mesh is a valid closed oriented genus-1 surface."""
    for name, got, exact in checks:
        if abs(got - exact) > 1e-9 * max(1.0, exact):
            raise RuntimeError("face %s: triangles cover %.9g, polygon area %.9g" % (name, got, exact))
    directed = {}
    for tri in mesh.triangles:
        for a, b in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            directed[(a, b)] = directed.get((a, b), 0) + 1
    for (a, b), count in directed.items():
        if count != 1 or directed.get((b, a), 0) != 1:
            raise RuntimeError("edge (%d, %d) is not used once in each direction" % (a, b))
    v, e, f = len(mesh.points), len(directed) // 2, len(mesh.triangles)
    if v - e + f != 0:
        raise RuntimeError("Euler characteristic %d, expected 0 (genus 1)" % (v - e + f))
    p = np.array(mesh.points)
    t = np.array(mesh.triangles)
    signed = float(np.einsum("ij,ij->i", p[t[:, 0]], np.cross(p[t[:, 1]], p[t[:, 2]])).sum()) / 6.0
    if abs(signed - volume) > 1e-9 * volume:
        raise RuntimeError("volume %.9g, expected %.9g (orientation?)" % (signed, volume))


def write_binary_stl(path, mesh, header):
    """Write float32 binary STL with per-facet normals; deterministic bytes."""
    p = np.array(mesh.points, dtype=np.float64)
    t = np.array(mesh.triangles, dtype=np.int64)
    normals = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    record = np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("attr", "<u2")])
    data = np.zeros(len(t), dtype=record)
    data["n"] = normals
    data["v"] = p[t]
    with open(path, "wb") as out:
        out.write(header.encode("ascii").ljust(80, b" ")[:80])
        out.write(struct.pack("<I", len(t)))
        out.write(data.tobytes())


def vtk_check(path):
    """Read back with VTK: no boundary or non-manifold edges after merging.

    Returns a one-line summary, or None when vtkmodules is not importable.
    """
    try:
        from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkFeatureEdges
        from vtkmodules.vtkIOGeometry import vtkSTLReader
    except ImportError:
        return None
    reader = vtkSTLReader()
    reader.SetFileName(path)
    clean = vtkCleanPolyData()
    clean.SetInputConnection(reader.GetOutputPort())
    clean.Update()
    surface = clean.GetOutput()
    counts = {}
    for kind in ("boundary", "non_manifold"):
        edges = vtkFeatureEdges()
        edges.SetInputData(surface)
        edges.FeatureEdgesOff()
        edges.ManifoldEdgesOff()
        edges.BoundaryEdgesOn() if kind == "boundary" else edges.BoundaryEdgesOff()
        edges.NonManifoldEdgesOn() if kind == "non_manifold" else edges.NonManifoldEdgesOff()
        edges.Update()
        counts[kind] = edges.GetOutput().GetNumberOfLines()
    if counts["boundary"] or counts["non_manifold"]:
        raise RuntimeError("VTK sees %(boundary)d boundary and %(non_manifold)d non-manifold edges" % counts)
    return "VTK: %d points, %d triangles, 0 boundary, 0 non-manifold edges" % (
        surface.GetNumberOfPoints(), surface.GetNumberOfPolys())


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out-dir", default=os.path.dirname(os.path.abspath(__file__)),
                        help="folder to write into (default: the folder of this script)")
    parser.add_argument("--no-check", action="store_true", help="skip the validity checks")
    args = parser.parse_args(argv)

    mesh, checks, volume = build()
    if not args.no_check:
        check(mesh, checks, volume)
    path = os.path.join(args.out_dir, "bracket.stl")
    write_binary_stl(path, mesh, "DiscreteSurfaceRemesher Data/make_sample.py: L bracket, mm")
    print("%s: %d points, %d triangles, %d bytes, volume %.6g mm^3"
          % (path, len(mesh.points), len(mesh.triangles), os.path.getsize(path), volume))
    if not args.no_check:
        summary = vtk_check(path)
        print("  checks passed (closed, oriented, manifold, genus 1)" + ("; " + summary if summary else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
