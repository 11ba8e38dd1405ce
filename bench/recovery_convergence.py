#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Surface recovery (paper §6): distance to the true surface, per mode.

    /usr/bin/python3 bench/recovery_convergence.py [--tool PATH] [--data DIR]
        [--out-dir DIR] [--factor F] [--json FILE] [--quick] [--only REGEX]

A measurement, not a test: it always exits 0 (2 on wrong arguments).

Every input is remeshed with ``surface-remesh INPUT OUT.vtp --edge-length h
--recovery MODE`` for MODE in none, closest-point, quadratic, cubic, with
h = e / F, e = the mean input edge length of a shared file or the spacing
2 pi r / n of a generated input of n segments around (F = ``--factor``,
default 4: the new mesh is finer than the input, so without recovery it keeps
the input's facets; ``--factor 0.25`` is the closest-point regime, an input
finer than the new mesh).
The output points are measured against the exact analytic surface:

dmax        largest distance of an output point to the true surface.
q, c        dmax(none) / dmax(quadratic), dmax(none) / dmax(cubic): the
            factors; the aim is q >= 4 and c >= 8.
rim         cylinders: largest distance of the output points on a rim (the
            points used by triangles of two patches) to the exact rim circle.
corner      cube: largest distance of a cube corner to its nearest output
            point (corners must not move: 0).
flips       output triangles whose normal points against the true outward
            normal at their centroid and at each of their corners (each
            mode), summed over the modes: near a cylinder's rim the nearest
            part of the true surface, side or cap, may differ between the
            centroid and the corners, and a side triangle there is no flip.
moved/undone  the tool's report: points moved and moves undone.

Inputs: the analytic files of ``--data`` (default ../shared/data/analytic,
exact sizes in its exact.json) and generated series (vtkSphereSource,
vtkParametricTorus, vtkCylinderSource at several resolutions, written to
``--out-dir``). For each series the convergence order under refinement is
p = log(dmax_i / dmax_i+1) / log(e_i / e_i+1) between successive inputs (h =
e / F each time). Generated inputs use
--feature-angle 60 (their coarse facets meet at up to 45 degrees, which the
default 30 would take for ridges); the shared files use the default.
"""

import argparse
import json
import math
import os
import re
import subprocess
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkCylinderSource, vtkParametricFunctionSource, vtkSphereSource
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkSTLReader
from vtkmodules.vtkIOPLY import vtkPLYReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MODES = ("none", "closest-point", "quadratic", "cubic")


# --------------------------------------------------------------------------
# Exact surfaces: distance of points (n x 3) and outward normals.


class Sphere:
    def __init__(self, radius):
        self.radius = radius

    def distance(self, x):
        return np.abs(np.linalg.norm(x, axis=1) - self.radius)

    def normal(self, x):
        return x / np.linalg.norm(x, axis=1)[:, None]


class Torus:
    """Ring radius R, tube radius r, axis z, centre 0."""

    def __init__(self, ring, tube):
        self.ring, self.tube = ring, tube

    def _offset(self, x):
        rho = np.hypot(x[:, 0], x[:, 1])
        centre = np.stack([x[:, 0] / rho * self.ring, x[:, 1] / rho * self.ring, np.zeros(len(x))], axis=1)
        return x - centre

    def distance(self, x):
        return np.abs(np.linalg.norm(self._offset(x), axis=1) - self.tube)

    def normal(self, x):
        d = self._offset(x)
        return d / np.linalg.norm(d, axis=1)[:, None]


class Cylinder:
    """Radius r, axis along `axis` from `bottom` to `bottom + height`, capped."""

    def __init__(self, radius, bottom, height, axis=2):
        self.radius, self.bottom, self.height, self.axis = radius, bottom, height, axis

    def _split(self, x):
        others = [k for k in range(3) if k != self.axis]
        rho = np.hypot(x[:, others[0]], x[:, others[1]])
        return rho, x[:, self.axis] - self.bottom, others

    def distance(self, x):
        rho, z, _ = self._split(x)
        zc = np.clip(z, 0.0, self.height)
        side = np.hypot(rho - self.radius, z - zc)
        rc = np.minimum(rho, self.radius)
        caps = np.minimum(np.hypot(rho - rc, z), np.hypot(rho - rc, z - self.height))
        return np.minimum(side, caps)

    def normal(self, x):
        rho, z, others = self._split(x)
        n = np.zeros_like(x)
        to_side = np.abs(rho - self.radius)
        to_cap = np.minimum(np.abs(z), np.abs(z - self.height))
        side = to_side <= to_cap
        n[side, others[0]] = x[side, others[0]] / rho[side]
        n[side, others[1]] = x[side, others[1]] / rho[side]
        n[~side, self.axis] = np.where(np.abs(z[~side]) < np.abs(z[~side] - self.height), -1.0, 1.0)
        return n

    def rim_distance(self, x, on):
        """Largest distance to the rim circles of the points x[on]."""
        rho, z, _ = self._split(x)
        if not on.any():
            return None, 0
        dz = np.minimum(np.abs(z[on]), np.abs(z[on] - self.height))
        return float(np.hypot(rho[on] - self.radius, dz).max()), int(on.sum())


class Cube:
    def __init__(self, low, size):
        self.low, self.size = np.asarray(low, float), size

    def distance(self, x):
        local = x - self.low
        outside = np.linalg.norm(np.maximum(0.0, np.maximum(-local, local - self.size)), axis=1)
        inside = np.minimum(local, self.size - local).min(axis=1)
        return np.where(outside > 0, outside, np.maximum(inside, 0.0))

    def normal(self, x):
        local = x - self.low
        gaps = np.concatenate([local, self.size - local], axis=1)
        face = gaps.argmin(axis=1)
        n = np.zeros_like(x)
        n[np.arange(len(x)), face % 3] = np.where(face < 3, -1.0, 1.0)
        return n

    def corners(self):
        return np.array([[i, j, k] for i in (0, 1) for j in (0, 1) for k in (0, 1)], float) * self.size + self.low


# --------------------------------------------------------------------------
# Inputs


def read(path):
    lower = path.lower()
    reader = vtkSTLReader() if lower.endswith(".stl") else vtkPLYReader() if lower.endswith(".ply") else \
        vtkOBJReader() if lower.endswith(".obj") else vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def mean_edge(surface):
    triangles = vtkTriangleFilter()
    triangles.SetInputData(surface)
    triangles.Update()
    data = triangles.GetOutput()
    xyz = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    ids = vtk_to_numpy(data.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    edges = np.sort(np.concatenate([ids[:, [0, 1]], ids[:, [1, 2]], ids[:, [2, 0]]]), axis=1)
    edges = np.unique(edges, axis=0)
    return float(np.linalg.norm(xyz[edges[:, 0]] - xyz[edges[:, 1]], axis=1).mean())


def write(surface, path):
    clean = vtkCleanPolyData()
    clean.SetInputData(surface)
    clean.Update()
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(clean.GetOutput())
    writer.SetDataModeToBinary()
    writer.Write()


def sphere_input(resolution):
    source = vtkSphereSource()
    source.SetRadius(1.0)
    source.SetThetaResolution(resolution)
    source.SetPhiResolution(resolution // 2 + 1)
    source.Update()
    return source.GetOutput()


def torus_input(resolution):
    torus = vtkParametricTorus()
    torus.SetRingRadius(1.0)
    torus.SetCrossSectionRadius(0.25)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(torus)
    source.SetUResolution(resolution)
    source.SetVResolution(max(6, resolution // 3))
    source.Update()
    return source.GetOutput()


def cylinder_input(resolution):
    source = vtkCylinderSource()  # axis y, from -0.5 to 0.5, radius 0.5
    source.SetResolution(resolution)
    source.SetRadius(0.5)
    source.SetHeight(1.0)
    source.SetCapping(True)
    source.Update()
    triangles = vtkTriangleFilter()
    triangles.SetInputData(source.GetOutput())
    triangles.Update()
    return triangles.GetOutput()


def shared_cases(folder):
    exact = {}
    path = os.path.join(folder, "exact.json")
    if os.path.isfile(path):
        with open(path) as handle:
            exact = json.load(handle)
    cases = []
    for name, info in sorted(exact.items()):
        file = os.path.join(folder, name)
        if not os.path.isfile(file):
            continue
        kind = info.get("surface")
        if kind == "sphere":
            shape = Sphere(info["R"])
        elif kind == "torus":
            shape = Torus(info["R"], info["r"])
        elif kind == "capped cylinder":
            shape = Cylinder(info["r"], 0.0, info["h"])
        elif kind == "cube":
            shape = Cube(info.get("offset", [0, 0, 0]), info["size"])
        else:
            continue
        cases.append({"name": name, "series": None, "file": file, "shape": shape, "extra": []})
    return cases


def generated_cases(folder, quick):
    cases = []
    series = [  # name, input, exact surface, radius of the circles of n segments, resolutions
        ("sphere", sphere_input, Sphere(1.0), 1.0, (12, 16, 24, 32) if quick else (12, 16, 24, 32, 48)),
        ("torus", torus_input, Torus(1.0, 0.25), 1.0, (24, 36, 48) if quick else (24, 36, 48, 72)),
        ("cylinder", cylinder_input, Cylinder(0.5, -0.5, 1.0, axis=1), 0.5,
         (12, 24) if quick else (12, 24, 48)),
    ]
    for name, make, shape, radius, resolutions in series:
        for resolution in resolutions:
            path = os.path.join(folder, "%s_%d.vtp" % (name, resolution))
            write(make(resolution), path)
            cases.append({"name": "%s n=%d" % (name, resolution), "series": name, "file": path,
                          "shape": shape, "extra": ["--feature-angle", "60"],
                          "spacing": 2.0 * math.pi * radius / resolution})
    return cases


# --------------------------------------------------------------------------
# Runs


def remesh(tool, case, mode, h, folder):
    stem = os.path.join(folder, "%s__%s" % (os.path.basename(case["file"]).replace(".", "_"), mode))
    output, report = stem + ".vtp", stem + ".json"
    command = [tool, case["file"], output, "--edge-length", "%.10g" % h, "--recovery", mode, "--quiet",
               "--report", report] + case["extra"]
    done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if done.returncode != 0:
        return {"error": done.stderr.decode("utf-8", "replace").strip()[:120], "command": command}
    with open(report) as handle:
        document = json.load(handle)
    surface = read(output)
    xyz = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    ids = vtk_to_numpy(surface.GetPolys().GetConnectivityArray()).reshape(-1, 3)
    shape = case["shape"]
    result = {"command": command, "points": len(xyz), "triangles": len(ids),
              "dmax": float(shape.distance(xyz).max()), "dmean": float(shape.distance(xyz).mean()),
              "moved": document.get("recovery", {}).get("moved_points"),
              "undone": document.get("recovery", {}).get("undone_points"),
              "distance": document.get("distance", {})}
    a, b, c = xyz[ids[:, 0]], xyz[ids[:, 1]], xyz[ids[:, 2]]
    normals = np.cross(b - a, c - a)
    centroids = (a + b + c) / 3.0
    against = np.einsum("ij,ij->i", normals, shape.normal(centroids)) <= 0.0
    for corner in (a, b, c):
        against &= np.einsum("ij,ij->i", normals, shape.normal(corner)) <= 0.0
    result["flips"] = int(against.sum())
    if isinstance(shape, Cylinder):
        # Rim points: used by the triangles of two patches (side and cap).
        patch = vtk_to_numpy(surface.GetCellData().GetArray("PatchId"))
        low = np.full(len(xyz), np.iinfo(np.int64).max)
        high = np.full(len(xyz), -1)
        for k in range(3):
            np.minimum.at(low, ids[:, k], patch)
            np.maximum.at(high, ids[:, k], patch)
        result["rim"], result["rim_points"] = shape.rim_distance(xyz, high > low)
    if isinstance(shape, Cube):
        corners = shape.corners()
        result["corner"] = float(max(np.linalg.norm(xyz - corner, axis=1).min() for corner in corners))
    return result


def fmt(value, spec="%.3g"):
    return "-" if value is None else spec % value


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tool", default=os.path.join(REPO, "build", "bin", "surface-remesh"))
    parser.add_argument("--data", default=os.path.normpath(os.path.join(REPO, "..", "shared", "data", "analytic")))
    parser.add_argument("--out-dir", default="/tmp/dsr-recovery")
    parser.add_argument("--factor", type=float, default=4.0, help="h = mean input edge / FACTOR (default 4)")
    parser.add_argument("--json", default=None, help="also write every run to this JSON file")
    parser.add_argument("--quick", action="store_true", help="fewer resolutions per series")
    parser.add_argument("--only", default=None, help="only the inputs whose name matches this regex")
    args = parser.parse_args(argv)
    if not os.access(args.tool, os.X_OK):
        parser.error("--tool %s is not an executable" % args.tool)
    if args.factor <= 0:
        parser.error("--factor must be > 0")
    os.makedirs(args.out_dir, exist_ok=True)

    cases = shared_cases(args.data) + generated_cases(args.out_dir, args.quick)
    if args.only:
        cases = [c for c in cases if re.search(args.only, c["name"])]
    header = "%-28s %8s %8s %9s %9s %9s %9s %7s %7s %9s %9s %5s %s" % (
        "input", "e", "h", "none", "closest", "quadratic", "cubic", "q", "c", "rim q/c", "corner", "flips",
        "moved/undone (q, c)")
    print(header)
    rows = []
    for case in cases:
        e = case.get("spacing") or mean_edge(read(case["file"]))
        h = e / args.factor
        runs = {mode: remesh(args.tool, case, mode, h, args.out_dir) for mode in MODES}
        row = {"name": case["name"], "series": case["series"], "e": e, "h": h, "runs": runs}
        rows.append(row)
        failed = [m for m in MODES if "error" in runs[m]]
        if failed:
            print("%-28s %8.4f %8.4f  FAIL (%s): %s" % (case["name"], e, h, ",".join(failed),
                                                    runs[failed[0]]["error"]))
            continue
        d = {m: runs[m]["dmax"] for m in MODES}
        row["q"] = d["none"] / d["quadratic"] if d["quadratic"] > 0 else math.inf
        row["c"] = d["none"] / d["cubic"] if d["cubic"] > 0 else math.inf
        rim = "%s/%s" % (fmt(runs["quadratic"].get("rim"), "%.2g"), fmt(runs["cubic"].get("rim"), "%.2g")) \
            if "rim" in runs["none"] else "-"
        corner = max(runs[m].get("corner", 0.0) for m in MODES) if "corner" in runs["none"] else None
        flips = sum(runs[m]["flips"] for m in MODES)
        print("%-28s %8.4f %8.4f %9.3g %9.3g %9.3g %9.3g %7.1f %7.1f %9s %9s %5d %s" % (
            case["name"], e, h, d["none"], d["closest-point"], d["quadratic"], d["cubic"], row["q"], row["c"],
            rim, fmt(corner), flips, "%s/%s, %s/%s" % (runs["quadratic"]["moved"], runs["quadratic"]["undone"],
                                                      runs["cubic"]["moved"], runs["cubic"]["undone"])))
        sys.stdout.flush()

    print()
    print("convergence order p of dmax under refinement (h = e / %g):" % args.factor)
    for series in sorted({r["series"] for r in rows if r["series"]}):
        members = [r for r in rows if r["series"] == series and "q" in r]
        for mode in MODES:
            orders = []
            for first, second in zip(members, members[1:]):
                d1, d2 = first["runs"][mode]["dmax"], second["runs"][mode]["dmax"]
                if d1 > 0 and d2 > 0:
                    orders.append(math.log(d1 / d2) / math.log(first["e"] / second["e"]))
            print("  %-9s %-13s %s" % (series, mode, " ".join("%.2f" % p for p in orders)))
    ok = [r for r in rows if "q" in r]
    smooth = [r for r in ok if not isinstance(next(c for c in cases if c["name"] == r["name"])["shape"], Cube)]
    print()
    print("factor none/quadratic >= 4: %d of %d smooth inputs; none/cubic >= 8: %d of %d" % (
        sum(r["q"] >= 4 for r in smooth), len(smooth), sum(r["c"] >= 8 for r in smooth), len(smooth)))
    print("flipped triangles (all modes, all inputs): %d" % sum(
        r["runs"][m]["flips"] for r in ok for m in MODES))
    if args.json:
        with open(args.json, "w") as handle:
            json.dump(rows, handle, indent=1, default=str)
    return 0


if __name__ == "__main__":
    sys.exit(main())
