#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Test of bench/quality_breakdown.py on small surfaces built here.

    /usr/bin/python3 TestQualityBreakdown.py --script PATH --work DIR

Each case builds a flat surface whose small-angle triangles are known from
its geometry (a strip between two lines, a needle at a junction of three
patches, needles of a moved inner point) and compares the script's counts;
the script is also run on a written file, on one without PatchId and with
an invalid angle. Exits 1 naming every case that failed.
"""

import argparse
import importlib.util
import json
import math
import os
import subprocess
import sys

import numpy as np
from vtkmodules.vtkCommonCore import vtkIntArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter


def grid(xs, ys):
    """Points and triangles (two per cell, cut along the same diagonal)."""
    points = [(x, y, 0.0) for y in ys for x in xs]
    triangles, cells = [], []
    nx = len(xs)
    for j in range(len(ys) - 1):
        for i in range(nx - 1):
            a, b, c, d = j * nx + i, j * nx + i + 1, (j + 1) * nx + i + 1, (j + 1) * nx + i
            triangles += [(a, b, c), (a, c, d)]
            cells += [i, i]
    return np.array(points, float), np.array(triangles, np.int64), cells


def smallest_angles(points, triangles):
    """Each triangle's smallest angle in degrees, by the law of cosines."""
    result = []
    for t in triangles:
        p = [points[k] for k in t]
        angles = []
        for k in range(3):
            u, v = p[(k + 1) % 3] - p[k], p[(k + 2) % 3] - p[k]
            cosine = float(np.dot(u, v) / (np.linalg.norm(u) * np.linalg.norm(v)))
            angles.append(math.degrees(math.acos(max(-1.0, min(1.0, cosine)))))
        result.append(min(angles))
    return np.array(result)


def write(path, points, triangles, patch):
    xyz = vtkPoints()
    xyz.SetDataTypeToDouble()
    for point in points:
        xyz.InsertNextPoint(*point)
    cells = vtkCellArray()
    for triangle in triangles:
        cells.InsertNextCell(3, [int(k) for k in triangle])
    surface = vtkPolyData()
    surface.SetPoints(xyz)
    surface.SetPolys(cells)
    if patch is not None:
        ids = vtkIntArray()
        ids.SetName("PatchId")
        for value in patch:
            ids.InsertNextValue(int(value))
        surface.GetCellData().AddArray(ids)
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(surface)
    writer.Write()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--script", required=True)
    parser.add_argument("--work", required=True)
    args = parser.parse_args()
    os.makedirs(args.work, exist_ok=True)
    spec = importlib.util.spec_from_file_location("quality_breakdown", args.script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    failures = []

    def expect(case, name, value, wanted):
        if value != wanted:
            failures.append("%s: %s is %r, expected %r" % (case, name, value, wanted))

    # 1. Patches 0 | 1 | 2 side by side; patch 1 a strip 0.1 wide, cut only
    # where its neighbours are (every 0.5): its 4 triangles have an angle of
    # atan(0.1 / 0.5) = 11.3 degrees and all their points on its two lines.
    xs = [0.0, 0.5, 1.0, 1.1, 1.6, 2.1]
    points, triangles, column = grid(xs, [0.0, 0.5, 1.0])
    patch = np.array([0 if c < 2 else 1 if c == 2 else 2 for c in column])
    strip = module.breakdown(points, triangles, patch)
    expect("strip", "triangles", strip["triangles"], 20)
    expect("strip", "small_angle", strip["small_angle"], 4)
    expect("strip", "small_angle_strip", strip["small_angle_strip"], 4)
    expect("strip", "small_angle_at_junction", strip["small_angle_at_junction"], 0)
    expect("strip", "small_angle_inner", strip["small_angle_inner"], 0)
    # Every point is on the outer boundary or on a line: no triangle has 0 or 1.
    expect("strip", "fraction with 0 line points", strip["by_line_points"][0]["fraction"], 0.0)
    expect("strip", "deficit share", round(strip["deficit_share_touching_lines"], 12), 1.0)
    # The other 16 are right isosceles triangles: q = sqrt(3) / 2.
    right = 4.0 * math.sqrt(3.0) * 0.125 / (0.25 + 0.25 + 0.5)
    strip_q = 4.0 * math.sqrt(3.0) * 0.025 / (0.01 + 0.25 + 0.26)
    expect("strip", "mean quality", round(strip["mean_quality"], 9), round((16 * right + 4 * strip_q) / 20, 9))

    # 2. A fan of six triangles round a point, two per patch (the centre is in
    # three patches: a junction); one rim point moved so that one triangle
    # has a 10 degree angle at the centre.
    rim = [0, 60, 120, 180, 240, 250]
    points = np.array([(0.0, 0.0, 0.0)] + [(math.cos(math.radians(a)), math.sin(math.radians(a)), 0.0) for a in rim])
    triangles = np.array([(0, 1 + k, 1 + (k + 1) % 6) for k in range(6)], np.int64)
    fan = module.breakdown(points, triangles, np.array([0, 0, 1, 1, 2, 2]))
    wanted = int((smallest_angles(points, triangles) < 25.0).sum())
    expect("junction", "small_angle (law of cosines)", fan["small_angle"], wanted)
    expect("junction", "small_angle", fan["small_angle"], 1)
    expect("junction", "small_angle_at_junction", fan["small_angle_at_junction"], 1)

    # 3. One patch, 4 x 4 cells; the middle point moved most of the way to its
    # right neighbour: needles of inner points only (the boundary is x or y
    # 0 or 4), and no line but the boundary.
    points, triangles, _ = grid([0.0, 1.0, 2.0, 3.0, 4.0], [0.0, 1.0, 2.0, 3.0, 4.0])
    points[12] = (2.9, 2.0, 0.0)
    inner = module.breakdown(points, triangles, np.zeros(len(triangles), np.int64))
    wanted = int((smallest_angles(points, triangles) < 25.0).sum())
    expect("inner", "small_angle (law of cosines)", inner["small_angle"], wanted)
    expect("inner", "small_angle_strip", inner["small_angle_strip"], 0)
    expect("inner", "small_angle_at_junction", inner["small_angle_at_junction"], 0)
    if not inner["small_angle_inner"] > 0:
        failures.append("inner: no inner small-angle triangle found")
    for angle in (10.0, 40.0):
        got = module.breakdown(points, triangles, np.zeros(len(triangles), np.int64), angle)["small_angle"]
        expect("inner", "small_angle below %g" % angle, got, int((smallest_angles(points, triangles) < angle).sum()))

    # 4. The script end to end: a written file, one without PatchId, a bad angle.
    points, triangles, column = grid(xs, [0.0, 0.5, 1.0])
    patch = [0 if c < 2 else 1 if c == 2 else 2 for c in column]
    good = os.path.join(args.work, "strip.vtp")
    write(good, points, triangles, patch)
    figures = os.path.join(args.work, "strip.json")
    run = subprocess.run([sys.executable, args.script, good, "--json", figures], capture_output=True, text=True)
    expect("script", "exit code", run.returncode, 0)
    if run.returncode == 0:
        with open(figures) as stream:
            rows = json.load(stream)
        expect("script", "runs", len(rows), 1)
        expect("script", "small_angle_strip", rows[0]["small_angle_strip"], 4)
        if "| strip.vtp | 20 |" not in run.stdout:
            failures.append("script: no table row for strip.vtp in %r" % run.stdout)
    bare = os.path.join(args.work, "bare.vtp")
    write(bare, points, triangles, None)
    run = subprocess.run([sys.executable, args.script, bare], capture_output=True, text=True)
    expect("script without PatchId", "exit code", run.returncode, 1)
    if "no PatchId" not in run.stderr:
        failures.append("script without PatchId: message %r does not name PatchId" % run.stderr)
    run = subprocess.run([sys.executable, args.script, good, "--angle", "70"], capture_output=True, text=True)
    expect("script with --angle 70", "exit code", run.returncode, 2)

    for failure in failures:
        print("FAILED " + failure)
    print("%d failure(s)" % len(failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
