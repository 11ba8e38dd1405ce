#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Feature counts of every surface in a folder, with an independent check.

    /usr/bin/python3 bench/feature_counts.py [--data DIR] [--tool PATH]
        [--out-dir DIR] [--timeout S] [--threads N] [--json FILE]

Runs ``surface-remesh FILE OUT.vtp --features-only --lines LINES.vtp
--report REPORT.json`` on every surface file (.stl .obj .obj.gz .ply .vtp
.vtk) under ``--data`` (default: ``../shared/data`` next to the repository)
and prints one table row per file: input triangles, merged points, removed
faces, ridge edges, lines, corners, patches, patch boundary loops,
non-manifold edges, prepare + features seconds and the outcome.

Each successful output is then validated with vtkmodules + numpy,
independently of the tool:

- every face has exactly one patch: a ``PatchId`` cell array with one
  value per cell, all >= 0, and the cell count equals the report's
  ``output.triangles``;
- patches are bounded by recovered lines: two faces with different
  ``PatchId`` that share an edge share one of the polyline edges of the
  ``--lines`` output (which uses the surface's point ids; that is checked
  by comparing coordinates).

Outcomes: ``valid``; ``INVALID (reason)``; ``rejected`` (exit 1 with a
clean one-line message; allowed only for files under ``defects/``);
``CRASH`` (a signal), ``HANG`` (timeout) or another exit status.  The exit
status is 1 when any file is INVALID, crashed, hung, or was rejected
outside ``defects/``; else 0.
"""

import argparse
import json
import os
import subprocess
import sys
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SURFACE_SUFFIXES = (".stl", ".obj", ".obj.gz", ".ply", ".vtp", ".vtk")
ERROR_PREFIX = "surface-remesh: error: "

COLUMNS = [  # (header, report section, key)
    ("triangles", "input", "triangles"),
    ("merged", "input", "merged_points"),
    ("removed", "input", "removed_faces"),
    ("ridges", "features", "ridge_edges"),
    ("lines", "features", "lines"),
    ("corners", "features", "corners"),
    ("patches", "features", "patches"),
    ("loops", "features", "boundary_loops"),
    ("nm-edges", "features", "non_manifold_edges"),
]


def surface_files(root):
    """Surface files under root, sorted by relative path."""
    found = []
    for folder, dirs, files in os.walk(root):
        dirs.sort()
        for name in sorted(files):
            if name.lower().endswith(SURFACE_SUFFIXES):
                found.append(os.path.relpath(os.path.join(folder, name), root))
    return sorted(found)


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def cells_as_lists(cell_array):
    """(offsets, connectivity) numpy arrays of a vtkCellArray."""
    return (vtk_to_numpy(cell_array.GetOffsetsArray()).astype(np.int64),
            vtk_to_numpy(cell_array.GetConnectivityArray()).astype(np.int64))


def edge_keys(a, b, n):
    """Undirected edge (a, b) as one int64 key: min * n + max."""
    return np.minimum(a, b) * n + np.maximum(a, b)


def validate(surface_path, lines_path, report):
    """Return None when the output is valid, else the reason it is not."""
    surface = read_vtp(surface_path)
    cells = surface.GetNumberOfCells()
    points = surface.GetNumberOfPoints()
    if cells == 0:
        return "output has no cells"
    if surface.GetNumberOfPolys() != cells:
        return "output has %d non-polygon cells" % (cells - surface.GetNumberOfPolys())
    expected = report.get("output", {}).get("triangles")
    if expected is not None and expected != cells:
        return "output has %d cells, report says %s triangles" % (cells, expected)
    array = surface.GetCellData().GetArray("PatchId")
    if array is None:
        return "no PatchId cell array"
    if array.GetNumberOfComponents() != 1 or array.GetNumberOfTuples() != cells:
        return "PatchId has %d x %d values for %d cells" % (array.GetNumberOfTuples(),
                                                          array.GetNumberOfComponents(), cells)
    patch = vtk_to_numpy(array).astype(np.int64)
    if (patch < 0).any():
        return "%d faces have a negative PatchId" % int((patch < 0).sum())

    offsets, connectivity = cells_as_lists(surface.GetPolys())
    sizes = np.diff(offsets)
    if (sizes != 3).any():
        return "%d output polygons are not triangles" % int((sizes != 3).sum())
    triangles = connectivity.reshape(-1, 3)
    if triangles.size and (triangles.min() < 0 or triangles.max() >= points):
        return "triangles refer to point ids outside [0, %d)" % points

    # Edges between faces of different patches.
    a = triangles.ravel()
    b = np.roll(triangles, -1, axis=1).ravel()
    keys = edge_keys(a, b, points)
    face_patch = np.repeat(patch, 3)
    order = np.argsort(keys, kind="stable")
    keys, face_patch = keys[order], face_patch[order]
    starts = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]])
    low = np.minimum.reduceat(face_patch, starts)
    high = np.maximum.reduceat(face_patch, starts)
    between = keys[starts][low != high]

    # Edges of the recovered lines, in the surface's point ids.
    lines = read_vtp(lines_path)
    line_keys = np.zeros(0, dtype=np.int64)
    if lines.GetNumberOfLines():
        line_offsets, line_ids = cells_as_lists(lines.GetLines())
        if line_ids.size and (line_ids.min() < 0 or line_ids.max() >= points):
            return "line point ids outside the surface's [0, %d)" % points
        used = np.unique(line_ids)
        line_xyz = vtk_to_numpy(lines.GetPoints().GetData())[used]
        surface_xyz = vtk_to_numpy(surface.GetPoints().GetData())[used]
        if not np.array_equal(line_xyz, surface_xyz):
            return "line point ids do not match the surface's points (coordinates differ)"
        # Consecutive ids within each polyline (no pair across two cells).
        inside = np.ones(line_ids.size, dtype=bool)
        inside[line_offsets[1:] - 1] = False  # last point of each cell starts no edge
        first = np.flatnonzero(inside[:-1]) if line_ids.size > 1 else np.zeros(0, dtype=np.int64)
        line_keys = np.unique(edge_keys(line_ids[first], line_ids[first + 1], points))
    missing = between[~np.isin(between, line_keys)]
    if missing.size:
        p, q = divmod(int(missing[0]), points)
        return ("%d edge(s) between different patches are on no recovered line, e.g. points %d-%d"
                % (missing.size, p, q))
    return None


def run_file(args, relative):
    """Run the tool on one file; return a result dict for the table."""
    path = os.path.join(args.data, relative)
    stem = relative.replace(os.sep, "__").replace(".", "_")
    output = os.path.join(args.out_dir, stem + ".vtp")
    lines = os.path.join(args.out_dir, stem + "_lines.vtp")
    report_path = os.path.join(args.out_dir, stem + ".json")
    for stale in (output, lines, report_path):
        if os.path.exists(stale):
            os.remove(stale)
    command = [args.tool, path, output, "--features-only", "--quiet", "--lines", lines, "--report", report_path]
    if args.threads:
        command += ["--threads", str(args.threads)]
    result = {"file": relative, "command": command, "report": None}
    start = time.monotonic()
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, stdin=subprocess.DEVNULL,
                              timeout=args.timeout)
    except subprocess.TimeoutExpired:
        result.update(status="HANG", detail="no exit after %g s" % args.timeout, ok=False)
        return result
    result["wall"] = time.monotonic() - start
    stderr = done.stderr.decode("utf-8", "replace")
    errors = [line[len(ERROR_PREFIX):] for line in stderr.split("\n") if line.startswith(ERROR_PREFIX)]
    if done.returncode < 0:
        result.update(status="CRASH", detail="signal %d" % -done.returncode, ok=False)
        return result
    if done.returncode == 1:
        under_defects = relative.split(os.sep)[0] == "defects"
        if len(errors) == 1:
            result.update(status="rejected", detail=errors[0], ok=under_defects)
            if not under_defects:
                result["detail"] += " (rejection allowed only under defects/)"
        else:
            result.update(status="exit 1", detail="%d error lines on stderr" % len(errors), ok=False)
        return result
    if done.returncode != 0:
        result.update(status="exit %d" % done.returncode, detail=(errors or [stderr.strip()[:200]])[0], ok=False)
        return result
    try:
        with open(report_path) as handle:
            result["report"] = json.load(handle)
    except (OSError, ValueError) as error:
        result.update(status="INVALID", detail="report: %s" % error, ok=False)
        return result
    try:
        reason = validate(output, lines, result["report"])
    except Exception as error:  # a reader failing is an invalid output too
        reason = "validation failed: %s" % error
    if reason:
        result.update(status="INVALID", detail=reason, ok=False)
    else:
        result.update(status="valid", detail="", ok=True)
    return result


def number(value):
    if value is None:
        return "-"
    if isinstance(value, float) and not value.is_integer():
        return "%.3g" % value
    return str(int(value))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default=os.path.normpath(os.path.join(REPO, "..", "shared", "data")),
                        help="folder searched recursively for surfaces (default: %(default)s)")
    parser.add_argument("--tool", default=os.path.join(REPO, "build", "bin", "surface-remesh"),
                        help="surface-remesh executable (default: %(default)s)")
    parser.add_argument("--out-dir", default="/tmp/dsr-feature-counts",
                        help="scratch folder for outputs (default: %(default)s)")
    parser.add_argument("--timeout", type=float, default=600.0, help="seconds per file (default: %(default)s)")
    parser.add_argument("--threads", type=int, default=0, help="pass --threads N to the tool (default: all)")
    parser.add_argument("--json", default=None, help="also write all results to this JSON file")
    args = parser.parse_args(argv)
    args.data = os.path.abspath(args.data)
    args.tool = os.path.abspath(args.tool)
    if not os.access(args.tool, os.X_OK):
        parser.error("--tool %s is not an executable" % args.tool)
    if not os.path.isdir(args.data):
        parser.error("--data %s is not a folder" % args.data)
    os.makedirs(args.out_dir, exist_ok=True)

    files = surface_files(args.data)
    if not files:
        parser.error("no surface files (%s) under %s" % (" ".join(SURFACE_SUFFIXES), args.data))
    name_width = max(len(f) for f in files)
    headers = [c[0] for c in COLUMNS] + ["prep+feat s"]
    widths = [max(len(h), 9) for h in headers]
    print("%s  %s  outcome" % ("file".ljust(name_width), "  ".join(h.rjust(w) for h, w in zip(headers, widths))))
    results = []
    for relative in files:
        result = run_file(args, relative)
        results.append(result)
        report = result["report"] or {}
        values = [number(report.get(section, {}).get(key)) for _, section, key in COLUMNS]
        timings = report.get("timings_s", {})
        seconds = (timings.get("prepare", 0) + timings.get("features", 0)) if timings else None
        values.append("%.3f" % seconds if seconds is not None else "-")
        outcome = result["status"] + (" (%s)" % result["detail"] if result["detail"] else "")
        print("%s  %s  %s" % (relative.ljust(name_width), "  ".join(v.rjust(w) for v, w in zip(values, widths)),
                              outcome))
        sys.stdout.flush()

    bad = [r for r in results if not r["ok"]]
    counts = {}
    for r in results:
        counts[r["status"]] = counts.get(r["status"], 0) + 1
    print("\n%d files: %s" % (len(results), ", ".join("%d %s" % (n, s) for s, n in sorted(counts.items()))))
    for r in bad:
        print("problem: %s: %s %s\n  reproduce: %s" % (r["file"], r["status"], r["detail"],
                                                      " ".join(r["command"])))
    if args.json:
        with open(args.json, "w") as handle:
            json.dump(results, handle, indent=1)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
