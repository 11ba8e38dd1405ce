#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Where a remeshed surface loses its shape: triangles by how they touch lines.

    /usr/bin/python3 bench/quality_breakdown.py OUTPUT.vtp [...] [--angle 25] [--json F]
    /usr/bin/python3 bench/quality_breakdown.py --sweep SWEEP.json [--angle 25] [--json F]

Each OUTPUT is a surface written by surface-remesh (or the filter), with its
PatchId cell array; --sweep takes every valid run of a
``bench/remesh_sweep.py --json`` file (their outputs must still be in the
sweep's --out-dir). A point is a *line point* when its triangles belong to two
patches or more or when it is on a boundary edge, and a *junction* when they
belong to three or more (where lines meet: most corners). Per surface:
- the triangles with an angle below --angle degrees, split into those with a
  junction point (``at junction``: the input's angle there may force them),
  those with all three points on lines and no junction (``strip``: a patch
  narrower than a triangle, between two lines), and the others (``inner``:
  the front's or the local remesher's own);
- the share of triangles and their mean quality q = 4 sqrt(3) A / (l1^2 +
  l2^2 + l3^2) by the number of their line points (0 to 3), and the share of
  the quality deficit (the sum of 1 - q) of the triangles that touch a line.
A measurement, not a test: exit 0 unless a file cannot be read.
"""
import argparse
import json
import os
import sys

import numpy as np


def read_surface(path):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    reader = vtk.vtkXMLPolyDataReader() if path.endswith(".vtp") else vtk.vtkPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    surface = reader.GetOutput()
    if surface is None or surface.GetNumberOfPolys() == 0:
        raise ValueError("%s: no triangles" % path)
    if surface.GetNumberOfPolys() != surface.GetNumberOfCells():
        raise ValueError("%s: cells other than triangles" % path)
    cells = vtk_to_numpy(surface.GetPolys().GetData())
    if len(cells) != 4 * surface.GetNumberOfPolys() or np.any(cells[::4] != 3):
        raise ValueError("%s: polygons other than triangles" % path)
    patch = surface.GetCellData().GetArray("PatchId")
    if patch is None:
        raise ValueError("%s: no PatchId cell array" % path)
    points = vtk_to_numpy(surface.GetPoints().GetData()).astype(float)
    return points, cells.reshape(-1, 4)[:, 1:].astype(np.int64), vtk_to_numpy(patch).astype(np.int64)


def breakdown(points, triangles, patch, angle=25.0):
    """The figures of one surface (a dict)."""
    a, b, c = (points[triangles[:, k]] for k in range(3))
    ab, bc, ca = b - a, c - b, a - c
    l2 = np.stack([(ab * ab).sum(1), (bc * bc).sum(1), (ca * ca).sum(1)], 1)
    area = 0.5 * np.linalg.norm(np.cross(ab, -ca), axis=1)
    quality = np.where(l2.sum(1) > 0, 4.0 * np.sqrt(3.0) * area / np.maximum(l2.sum(1), 1e-300), 0.0)
    # The smallest angle is opposite the shortest side: sin = 2 A / (l_a l_b).
    order = np.sort(l2, axis=1)
    sine = 2.0 * area / np.maximum(np.sqrt(order[:, 1] * order[:, 2]), 1e-300)
    small = sine < np.sin(np.radians(angle))
    # Patches per point (distinct), and boundary points (edges of one triangle).
    pairs = np.unique(np.stack([triangles.ravel(), np.repeat(patch, 3)], 1), axis=0)
    patches_at = np.bincount(pairs[:, 0], minlength=len(points))
    edges = np.sort(np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    boundary = np.zeros(len(points), bool)
    boundary[unique[counts == 1].ravel()] = True
    on_line = (patches_at >= 2) | boundary
    junction = patches_at >= 3
    line_points = on_line[triangles].sum(1)
    at_junction = junction[triangles].any(1)
    strip = (line_points == 3) & ~at_junction
    deficit = 1.0 - quality
    total = float(deficit.sum())
    by_count = []
    for n in range(4):
        mask = line_points == n
        by_count.append({
            "line_points": n,
            "fraction": float(mask.mean()),
            "mean_quality": float(quality[mask].mean()) if mask.any() else None,
        })
    return {
        "triangles": int(len(triangles)),
        "mean_quality": float(quality.mean()),
        "angle": angle,
        "small_angle": int(small.sum()),
        "small_angle_at_junction": int((small & at_junction).sum()),
        "small_angle_strip": int((small & strip).sum()),
        "small_angle_inner": int((small & ~at_junction & ~strip).sum()),
        "by_line_points": by_count,
        "deficit_share_touching_lines": float(deficit[line_points > 0].sum() / total) if total > 0 else 0.0,
    }


def sweep_outputs(path):
    """(label, output path) of every valid run of a remesh_sweep JSON."""
    with open(path) as stream:
        rows = json.load(stream)["rows"]
    runs = []
    for row in rows:
        if row.get("valid") != "yes" or "command" not in row:
            continue
        command = row["command"]
        output = command[2] if len(command) > 2 else None
        if output and os.path.exists(output):
            label = "%s d/%g" % (row["file"], round(1.0 / row["relative"])) if row.get("relative") else row["file"]
            if (row.get("recovery") or "none") != "none":
                label += " " + row["recovery"]
            runs.append((label, output))
    return runs


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("outputs", nargs="*", help="remeshed surfaces (.vtp or legacy .vtk) with PatchId")
    parser.add_argument("--sweep", help="a bench/remesh_sweep.py --json file: all its valid outputs")
    parser.add_argument("--angle", type=float, default=25.0, help="small-angle limit in degrees (default 25)")
    parser.add_argument("--json", help="also write the figures to this JSON file")
    args = parser.parse_args(argv)
    if not (0.0 < args.angle < 60.0):
        parser.error("--angle must be in (0, 60) degrees, not %g" % args.angle)
    runs = [(os.path.basename(p), p) for p in args.outputs]
    if args.sweep:
        runs += sweep_outputs(args.sweep)
    if not runs:
        parser.error("no surface given (OUTPUT.vtp or --sweep)")
    results = []
    print("| run | tris | mean q | <%g deg | at junction | strip | inner | q 0 line pts | q 1 | q 2 | q 3 "
          "| share 3 line pts | deficit touching lines |" % args.angle)
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for label, path in runs:
        try:
            figures = breakdown(*read_surface(path), angle=args.angle)
        except (ValueError, OSError) as error:
            print("quality_breakdown: %s" % error, file=sys.stderr)
            return 1
        figures["run"] = label
        results.append(figures)
        q = ["-" if c["mean_quality"] is None else "%.3f" % c["mean_quality"] for c in figures["by_line_points"]]
        print("| %s | %d | %.4f | %d | %d | %d | %d | %s | %.1f%% | %.0f%% |" % (
            label, figures["triangles"], figures["mean_quality"], figures["small_angle"],
            figures["small_angle_at_junction"], figures["small_angle_strip"], figures["small_angle_inner"],
            " | ".join(q), 100.0 * figures["by_line_points"][3]["fraction"],
            100.0 * figures["deficit_share_touching_lines"]))
    if args.json:
        with open(args.json, "w") as stream:
            json.dump(results, stream, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
