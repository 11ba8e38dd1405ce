#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Remesh sweep: quality, validity, fidelity and speed of surface-remesh.

    /usr/bin/python3 bench/remesh_sweep.py [--data DIR] [--defects]
        [--max-bytes N] [--only REGEX] [--relative R1,R2,...] [--timeout S]
        [--tool PATH] [--out-dir DIR] [--no-snapshot] [--threads N] [--json FILE]
        [--recovery MODE1,MODE2,...] [--tool-option OPTION ...] [--repeat N]

A measurement, not a test: it always exits 0 (2 on wrong arguments).

For every surface file (.stl .obj .obj.gz .ply .vtp .vtk) under ``--data``
(default ``../shared/data`` next to the repository; the ``defects/`` subfolder
only with ``--defects``; files larger than ``--max-bytes`` are skipped;
``--only REGEX`` keeps the files whose relative path matches) the tool runs
once as the reference::

    surface-remesh FILE PREP.vtp --features-only --quiet --report PREP.json

which writes the prepared input surface (merged, cleaned triangles), and
then once per relative edge length R of ``--relative`` (default 0.01,0.02)::

    surface-remesh FILE OUT.vtp --relative-edge-length R --quiet --report OUT.json

and, per mode M of ``--recovery`` (default none; e.g. none,quadratic,cubic),
with ``--recovery M`` added (a none run is added first as the baseline when
the list lacks it). Each ``--tool-option`` is passed on to every remesh run
(not to the reference run), in the order given. With ``--repeat N`` each
remesh runs N times (the repeats without the fidelity measurement, to a
scratch file) and its row keeps the timings of the fastest meshing
(``meshing_runs_s`` lists them all): the speed figures then depend less on
what else the machine does.

One process at a time; each is killed after ``--timeout`` seconds.  Outputs
go to ``--out-dir`` (default /tmp/dsr-sweep).  Unless ``--no-snapshot``,
the tool and the project libraries it loads (the remesher is in
libvtkDiscreteSurfaceRemesherFilters.so) are first copied to OUT_DIR/tool and
run from there, so that a rebuild during a long sweep cannot mix two builds;
the first line names the copy (version, sha256 of each file).  When
``dsr-check-intersections`` (bench/CheckSelfIntersections.cxx) stands next to
the tool, it is copied there too and run on every output (with ``--threads``
passed on, killed after ``--timeout``); without it the intersect check is n/a
and the x column "-".  One table row per file and R:

file, rel   input path (relative to --data) and R.
rec         the --recovery mode.
tris        output.triangles from the report.
meanQ       quality.mean_quality (report).
minAng      quality.minimum_angle in degrees (report).
minAngNC    quality.minimum_angle_away_from_corners: the same over triangles
            with no corner point (at a corner the input's angle may force less).
minAngUF    quality.minimum_angle_unforced: the same over triangles that no
            corner forces (a corner forces the triangles of a sector between
            two of its lines narrower than 25 degrees; the issue's measure,
            stricter than minAngNC).
maxAng      quality.maximum_angle in degrees (report): no corner forces an
            angle above 130 degrees (a wide sector can always be split).
maxAngNC    quality.maximum_angle_away_from_corners: the same over triangles
            with no corner point.
q<0.5       quality.low_quality_fraction: fraction of triangles with q < 0.5.
band        quality.edges_in_band: fraction of edges whose length is in the
            tool's accepted band around the target h.
lband       quality.edges_in_local_band: the same band around the size the
            sizing field asks for at each edge's midpoint (differs from band
            only with --adaptive-size).
bnd o/i     boundary edges (edges of one face) of the output / of the
            prepared input, counted here from the two files.
chi o/i     Euler characteristic V - E + F of the output / of the prepared
            input (whole mesh, unused points dropped), counted here.
dmax/h      maximum distance of the output's (used) points to the prepared
            input surface (vtkCellLocator.FindClosestPoint), divided by
            h = quality.target_edge_length.
dmean/h     mean of the same distances, divided by h.
dback/h     maximum distance of the prepared input's points (up to 20000,
            evenly picked) to the output surface, divided by h: with dmax/h
            the two-sided (vertex-sampled) Hausdorff distance.
recall      fraction of points sampled every 0.05 h along the input's sharp
            edges (vtkFeatureEdges at 30 degrees: ridges, boundary and
            non-manifold edges) that lie within 0.1 h of a sharp edge of the
            output (found the same way); "-" when the input has none.
prec        the reverse: output sharp-edge samples within 0.1 h of an input
            sharp edge.
rec lines   the recall against the lines the remesher kept (its second
            output, surface-remesh --lines) instead of the output's sharp
            edges: an input ridge kept as a line counts even where the new
            triangles beside it meet at less than 30 degrees (a ridge of a
            little more than 30 between curved faces); dangling ridges given
            up as shorter than the mesh can show do not.
rec+s, prec+s  the same within 0.1 h plus the sagitta l t / 8 of the input's
            sharp edge (l its length, t the angle by which the input's
            sharp-edge polyline turns at its ends): the input's polygon
            samples the true ridge only to within that, and a recovery that
            puts the ridge on a smooth curve through the polygon's vertices
            moves it off the chords by up to about that.
x           intersecting triangle pairs of the output (dsr-check-intersections:
            pairs of triangles that meet other than along their shared vertex
            or edge, including touching and coplanar folds; degenerate
            triangles are left out).
folds       edges whose two triangles turn by more than 120 degrees and one
            of them points against the prepared input under its centroid:
            the mesh turned over there (a tight bend that the mesh follows
            has both along the input). Reported, not judged.
flips       recovery rows: triangles whose normal points against the normal
            of the same triangle in the none run of the same file and R (the
            recovery moves points only, so the triangles correspond); "-"
            for none rows or when the connectivity differs.
ridge s/k   recovery rows: of the output edges that are ridges in the none
            run (their two triangles meet at more than 30 degrees), the
            fraction still ridges after the recovery (s) and the fraction
            whose angle kept at least half its size (k): ridges stay sharp.
            The recovery moves a ridge off the input's chords onto its
            recovered curve, so the recall against the input's sharp edges
            can drop where the input's chords sag more than 0.1 h; s and k
            measure on the same edges. The summary gives them again over
            the ridges between two patches only (on the remesher's lines):
            a ridge inside a patch is an output edge across a faceted
            fillet, which the recovery is meant to smooth.
moved/undone  the report's recovery.moved_points / undone_points.
corners     recovery rows (summary): the largest move, over h, of the points
            in three patches or more (where lines meet) from the none run.
tri/s       output triangles / (timings_s.prepare + features + lines + mesh + improvement
            + assembly): the filter's throughput, without reading/writing.
valid       "yes" when every check below holds, else the name of the first
            check that failed; "-" when the run produced no output.
status      ok; FAIL (first 60 characters of the tool's error message, or
            the exit status); TIMEOUT; CRASH (signal N) for a negative return
            code.

Validity, measured from the output .vtp with vtkmodules + numpy, in this
order (the name is what the valid column shows):

triangles   every cell is a polygon with 3 point ids, in range.
manifold    no edge has more than 2 faces; checked only where the prepared
            input is edge-manifold (else n/a).
oriented    every edge with 2 faces is used once in each direction; checked
            only where the prepared input is consistently oriented itself
            (else n/a; the tool repairs orientation, so this is the normal
            case).
boundary    the output is closed (0 boundary edges) exactly when the prepared
            input is closed.
euler       chi of the output equals chi of the prepared input (genus and
            component count kept).
degenerate  every triangle has area > 1e-12 * h^2.
intersect   no two triangles intersect (x is 0); n/a when the checker is
            absent or did not finish, or when the prepared input has
            intersecting pairs itself (column x_in).
flipped     recovery rows: flips == 0 (n/a without a comparable none run).

If the reference run fails, the checks that compare with it are n/a and
valid reads "no-ref" when the rest holds.

The summary gives the number of runs, how many were ok and valid, the
median meanQ over valid runs, the median tri/s over ok runs, the files with a
failed run, and (the important ones) the runs that exited 0 but whose output
failed a validity check.  ``--json FILE`` writes every row (with the full
report and all check results) and the summary.
"""

import argparse
import hashlib
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import reference
from vtkmodules.vtkCommonDataModel import vtkCellLocator
from vtkmodules.vtkFiltersCore import vtkFeatureEdges
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SURFACE_SUFFIXES = (".stl", ".obj", ".obj.gz", ".ply", ".vtp", ".vtk")
ERROR_PREFIX = "surface-remesh: error: "
CHECKS = ("triangles", "manifold", "oriented", "boundary", "euler", "degenerate", "intersect",
          "flipped")
CHECKER = "dsr-check-intersections"  # next to the tool
RECOVERY_MODES = ("none", "closest-point", "quadratic", "cubic")
SPEED_TIMINGS = ("prepare", "features", "sizing", "lines", "mesh", "improvement", "assembly")
DEGENERATE_AREA = 1e-12  # times h^2
FEATURE_ANGLE = 30.0  # degrees, for the sharp edges of input and output
FOLD_ANGLE = 120.0  # degrees between two faces of an edge: a fold unless the input has it
MAX_SAMPLES = 20000  # per distance measurement
FIDELITY = True  # --no-fidelity turns the two-sided and feature measures off


def cpu_counters():
    """The machine's CPU time counters (/proc/stat, all CPUs): (steal, total)
    in clock ticks, or None where there is no /proc/stat."""
    try:
        with open("/proc/stat") as stream:
            fields = [int(v) for v in stream.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    return (fields[7] if len(fields) > 7 else 0), sum(fields[:8])


def stage_seconds(rows):
    """Sums over the runs' reports: the meshing stages (SPEED_TIMINGS) and the fidelity measurement."""
    timings = [(r.get("report") or {}).get("timings_s", {}) for r in rows]
    return {"meshing": sum(sum(t.get(key, 0.0) for key in SPEED_TIMINGS) for t in timings),
            "fidelity": sum(t.get("fidelity", 0.0) for t in timings)}


# --------------------------------------------------------------------------
# Files and runs


def surface_files(root, with_defects, max_bytes, only):
    """(kept, skipped) relative paths of the surfaces under root, sorted."""
    kept, skipped = [], []
    pattern = re.compile(only) if only else None
    for folder, dirs, files in os.walk(root):
        dirs.sort()
        if not with_defects and os.path.relpath(folder, root) == ".":
            dirs[:] = [d for d in dirs if d != "defects"]
        for name in sorted(files):
            if not name.lower().endswith(SURFACE_SUFFIXES):
                continue
            path = os.path.join(folder, name)
            relative = os.path.relpath(path, root)
            if pattern and not pattern.search(relative):
                continue
            size = os.path.getsize(path)
            if size > max_bytes:
                skipped.append((relative, size))
            else:
                kept.append(relative)
    return sorted(kept), sorted(skipped)


def run_tool(command, timeout, env):
    """Run one tool process; return (status, message, wall seconds, peak resident MB or None)."""
    start = time.monotonic()
    with tempfile.TemporaryFile() as err:
        try:
            process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=err,
                                       stdin=subprocess.DEVNULL, env=env)
        except OSError as error:  # e.g. the executable is being relinked
            return "FAIL", "cannot start the tool: %s" % error, time.monotonic() - start, None
        # wait4 gives this one child's resource use (its peak resident set).
        while True:
            pid, code, usage = os.wait4(process.pid, os.WNOHANG)
            if pid == process.pid:
                break
            if time.monotonic() - start > timeout:
                process.kill()
                os.wait4(process.pid, 0)
                return "TIMEOUT", "no exit after %g s" % timeout, time.monotonic() - start, None
            time.sleep(0.005)
        process.returncode = os.waitstatus_to_exitcode(code)
        err.seek(0)
        stderr = err.read().decode("utf-8", "replace")
    wall = time.monotonic() - start
    peak = usage.ru_maxrss / 1024.0  # kB on Linux
    if process.returncode < 0:
        return "CRASH", "signal %d" % -process.returncode, wall, peak
    if process.returncode != 0:
        errors = [line[len(ERROR_PREFIX):] for line in stderr.splitlines() if line.startswith(ERROR_PREFIX)]
        message = errors[0] if errors else "exit %d: %s" % (process.returncode, stderr.strip()[:200])
        return "FAIL", message, wall, peak
    return "ok", "", wall, peak


SYSTEM_LIBRARY_DIRS = ("/lib/", "/lib64/", "/usr/")


def project_libraries(tool):
    """Shared libraries the tool loads from outside the system folders (ldd)."""
    done = subprocess.run(["ldd", tool], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, check=True)
    found = []
    for line in done.stdout.decode("utf-8", "replace").splitlines():
        match = re.search(r"=>\s*(/\S+)", line)
        if match and not match.group(1).startswith(SYSTEM_LIBRARY_DIRS):
            found.append(match.group(1))
    return found


def sha256(path):
    with open(path, "rb") as handle:
        return hashlib.sha256(handle.read()).hexdigest()


def checker_next_to(tool):
    """The intersection checker beside the tool, or None."""
    path = os.path.join(os.path.dirname(tool), CHECKER)
    return path if os.access(path, os.X_OK) else None


def snapshot_tool(tool, folder):
    """Copy the tool (and the checker beside it) and their project libraries into folder.

    Returns (tool, checker or None, env, identity).  The copies run with
    LD_LIBRARY_PATH on the copied libraries (the build's RUNPATH gives way to
    it), so a rebuild during the sweep does not mix two builds.  The copy's
    identity (sha256 of every file) goes to the summary.
    """
    bin_dir, lib_dir = os.path.join(folder, "bin"), os.path.join(folder, "lib")
    shutil.rmtree(folder, ignore_errors=True)
    os.makedirs(bin_dir)
    os.makedirs(lib_dir)
    executables = [tool] + [x for x in [checker_next_to(tool)] if x]
    libraries = sorted({library for executable in executables for library in project_libraries(executable)})
    copies = [os.path.join(bin_dir, os.path.basename(x)) for x in executables]
    for executable, copied in zip(executables, copies):
        shutil.copy2(executable, copied)
    for library in libraries:
        shutil.copy2(library, os.path.join(lib_dir, os.path.basename(library)))
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = lib_dir + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    for executable, copied in zip(executables, copies):
        check = subprocess.run(["ldd", copied], stdout=subprocess.PIPE, env=env, check=True).stdout.decode()
        for library in project_libraries(executable):
            if os.path.join(lib_dir, os.path.basename(library)) not in check:
                raise RuntimeError("the copy of %s does not load %s from %s"
                                   % (os.path.basename(copied), os.path.basename(library), lib_dir))
    copied = copies[0]
    version = subprocess.run([copied, "--version"], stdout=subprocess.PIPE, env=env, check=True)
    identity = {"source": tool, "version": version.stdout.decode().strip(), "files": {}}
    for path in copies + [os.path.join(lib_dir, os.path.basename(x)) for x in libraries]:
        identity["files"][os.path.basename(path)] = sha256(path)
    return copied, (copies[1] if len(copies) > 1 else None), env, identity


def remove_stale(*paths):
    for path in paths:
        if os.path.exists(path):
            os.remove(path)


def load_json(path):
    try:
        with open(path) as handle:
            return json.load(handle)
    except (OSError, ValueError):
        return None


# --------------------------------------------------------------------------
# Mesh analysis (independent of the tool)


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode():
        raise RuntimeError("cannot read %s" % path)
    return reader.GetOutput()


def topology(surface):
    """Counts and flags of a polydata; triangles=None when not all triangles."""
    points = surface.GetNumberOfPoints()
    cells = surface.GetNumberOfCells()
    info = {"cells": cells, "non_polygon_cells": cells - surface.GetNumberOfPolys()}
    polys = surface.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray()).astype(np.int64)
    connectivity = vtk_to_numpy(polys.GetConnectivityArray()).astype(np.int64)
    sizes = np.diff(offsets)
    info["non_triangles"] = int((sizes != 3).sum())
    bad_ids = connectivity.size and (connectivity.min() < 0 or connectivity.max() >= points)
    info["bad_ids"] = bool(bad_ids)
    if info["non_polygon_cells"] or info["non_triangles"] or bad_ids or cells == 0:
        info["triangles"] = None
        return info
    triangles = connectivity.reshape(-1, 3)
    info["triangles"] = triangles

    # Directed edges a -> b of every triangle, grouped by undirected edge.
    a = triangles.ravel()
    b = triangles[:, [1, 2, 0]].ravel()
    keys = np.minimum(a, b) * points + np.maximum(a, b)
    forward = (a < b).astype(np.int64)
    order = np.argsort(keys, kind="stable")
    keys, forward = keys[order], forward[order]
    starts = np.flatnonzero(np.r_[True, keys[1:] != keys[:-1]])
    faces = np.diff(np.r_[starts, keys.size])
    forwards = np.add.reduceat(forward, starts)
    two = faces == 2
    used = np.unique(triangles)

    info["vertices"] = int(used.size)
    info["edges"] = int(starts.size)
    info["faces"] = int(triangles.shape[0])
    info["euler"] = info["vertices"] - info["edges"] + info["faces"]
    info["boundary_edges"] = int((faces == 1).sum())
    info["non_manifold_edges"] = int((faces > 2).sum())
    info["misoriented_edges"] = int((two & (forwards != 1)).sum())
    info["used_points"] = used
    return info


def triangle_areas(surface, triangles):
    xyz = vtk_to_numpy(surface.GetPoints().GetData()).astype(np.float64)
    p, q, r = xyz[triangles[:, 0]], xyz[triangles[:, 1]], xyz[triangles[:, 2]]
    return 0.5 * np.linalg.norm(np.cross(q - p, r - p), axis=1)


class Reference:
    """The prepared input of one file: its topology and a cell locator."""

    def __init__(self, path):
        self.surface = read_vtp(path)
        self.info = topology(self.surface)
        if self.info["triangles"] is None:
            raise RuntimeError("prepared input is not a triangle mesh")
        self.locator = locator_of(self.surface)
        self.intersecting_pairs = None  # of the prepared input itself, when checked

    def distances(self, xyz):
        """Distance of every row of xyz to the prepared surface."""
        return distances_to(self.locator, xyz)


def locator_of(surface):
    locator = vtkCellLocator()
    locator.SetDataSet(surface)
    locator.BuildLocator()
    return locator


def distances_to(locator, xyz, cells=False):
    """Distance of every row of xyz to the cells of a locator (and, with
    cells, the id of the closest cell of each)."""
    closest = [0.0, 0.0, 0.0]
    cell, sub, dist2 = reference(0), reference(0), reference(0.0)
    out = np.empty(len(xyz))
    ids = np.empty(len(xyz), dtype=np.int64)
    find = locator.FindClosestPoint
    for i, point in enumerate(xyz.tolist()):
        find(point, closest, cell, sub, dist2)
        out[i] = float(dist2)
        ids[i] = int(cell)
    return (np.sqrt(out), ids) if cells else np.sqrt(out)


def sharp_edges(surface, angle=FEATURE_ANGLE):
    """Ridges (normals differ by more than `angle`), boundary and non-manifold edges."""
    edges = vtkFeatureEdges()
    edges.SetInputData(surface)
    edges.SetFeatureAngle(angle)
    edges.FeatureEdgesOn()
    edges.BoundaryEdgesOn()
    edges.NonManifoldEdgesOn()
    edges.ManifoldEdgesOff()
    edges.ColoringOff()
    edges.Update()
    return edges.GetOutput()


def sample_edges(lines, step, limit=MAX_SAMPLES, segments=False):
    """Points every `step` along the line cells of `lines` (ends included);
    with segments, also the cell each point is on."""
    if lines.GetNumberOfCells() == 0:
        return (np.zeros((0, 3)), np.zeros(0, dtype=np.int64)) if segments else np.zeros((0, 3))
    xyz = vtk_to_numpy(lines.GetPoints().GetData()).astype(np.float64)
    ids = vtk_to_numpy(lines.GetLines().GetData()).reshape(-1, 3)[:, 1:]
    a, b = xyz[ids[:, 0]], xyz[ids[:, 1]]
    length = np.linalg.norm(b - a, axis=1)
    counts = np.maximum(1, np.ceil(length / step).astype(int))
    samples = np.array([a[i] + (b[i] - a[i]) * (k / counts[i])
                        for i in range(len(ids)) for k in range(counts[i])])
    owners = np.repeat(np.arange(len(ids)), counts)
    if len(samples) > limit:
        keep = np.linspace(0, len(samples) - 1, limit).astype(int)
        samples, owners = samples[keep], owners[keep]
    return (samples, owners) if segments else samples


def edge_sagittas(lines):
    """Per line cell of `lines` (2-point segments): l t / 8, l its length and
    t the larger angle (radians) by which the polyline turns at its ends
    (where exactly two segments meet): the sagitta of a circular arc through
    the polyline, how far the curve that the segments sample may lie from
    them."""
    count = lines.GetNumberOfCells()
    if count == 0:
        return np.zeros(0)
    xyz = vtk_to_numpy(lines.GetPoints().GetData()).astype(np.float64)
    ids = vtk_to_numpy(lines.GetLines().GetData()).reshape(-1, 3)[:, 1:]
    d = xyz[ids[:, 1]] - xyz[ids[:, 0]]
    length = np.linalg.norm(d, axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        unit = np.nan_to_num(d / length[:, None])
    users = {}
    for segment, (p, q) in enumerate(ids.tolist()):
        users.setdefault(p, []).append(segment)
        users.setdefault(q, []).append(segment)
    turn = np.zeros(count)
    for point, segments in users.items():
        if len(segments) != 2:
            continue
        s, t = segments
        # directions through the point: s arrives or leaves, so compare as lines
        u = unit[s] if ids[s][1] == point else -unit[s]
        v = unit[t] if ids[t][0] == point else -unit[t]
        angle = math.acos(max(-1.0, min(1.0, float(np.dot(u, v)))))
        turn[s] = max(turn[s], angle)
        turn[t] = max(turn[t], angle)
    return length * turn / 8.0


def fidelity(surface, ref, h):
    """Two-sided distances and feature recall / precision (see the docstring)."""
    result = {}
    out_locator = locator_of(surface)
    ref_xyz = vtk_to_numpy(ref.surface.GetPoints().GetData()).astype(np.float64)
    if len(ref_xyz) > MAX_SAMPLES:
        ref_xyz = ref_xyz[np.linspace(0, len(ref_xyz) - 1, MAX_SAMPLES).astype(int)]
    back = distances_to(out_locator, ref_xyz)
    result["dback_max_h"] = float(back.max() / h)
    result["dback_mean_h"] = float(back.mean() / h)
    ref_edges, out_edges = sharp_edges(ref.surface), sharp_edges(surface)
    ref_samples, owners = sample_edges(ref_edges, 0.05 * h, segments=True)
    out_samples = sample_edges(out_edges, 0.05 * h)
    # Within 0.1 h, and within 0.1 h plus the sagitta of the input's sharp
    # edge (_chord): the input's polygon samples its true ridge only to
    # within that, and a recovery that puts the ridge on a curve through the
    # polygon's vertices moves it off the chords by up to it.
    sagitta = edge_sagittas(ref_edges)
    if len(ref_samples):
        if out_edges.GetNumberOfCells():
            distance = distances_to(locator_of(out_edges), ref_samples)
            result["feature_recall"] = float((distance <= 0.1 * h).mean())
            result["feature_recall_chord"] = float((distance <= 0.1 * h + sagitta[owners]).mean())
        else:
            result["feature_recall"] = 0.0
    if len(out_samples):
        if ref_edges.GetNumberOfCells():
            distance, cells = distances_to(locator_of(ref_edges), out_samples, cells=True)
            result["feature_precision"] = float((distance <= 0.1 * h).mean())
            result["feature_precision_chord"] = float((distance <= 0.1 * h + sagitta[cells]).mean())
        else:
            result["feature_precision"] = 0.0
    return result


def recall_on_lines(path, ref, h):
    """The recall of the input's sharp edges against the lines that the
    remesher kept (its second output, `--lines`) instead of the output's own
    sharp edges; None when the input has no sharp edge."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    lines = reader.GetOutput()
    samples = sample_edges(sharp_edges(ref.surface), 0.05 * h)
    if not len(samples):
        return None
    if lines.GetNumberOfCells() == 0:
        return 0.0
    return float((distances_to(locator_of(lines), samples) <= 0.1 * h).mean())


def count_intersections(checker, path, timeout, env, threads):
    """(pairs, checker's JSON, problem text) from dsr-check-intersections."""
    command = [checker, path, "--json"] + (["--threads", str(threads)] if threads else [])
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              stdin=subprocess.DEVNULL, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return None, None, "no exit after %g s" % timeout
    except OSError as error:
        return None, None, "cannot start %s: %s" % (CHECKER, error)
    if done.returncode != 0:
        return None, None, "exit %d: %s" % (done.returncode, done.stderr.decode("utf-8", "replace").strip()[:200])
    try:
        found = json.loads(done.stdout.decode())
        return int(found["intersecting_pairs"]), found, ""
    except (ValueError, KeyError, TypeError):
        return None, None, "unexpected output %r" % done.stdout[:200]


def triangle_normals(surface, triangles):
    xyz = vtk_to_numpy(surface.GetPoints().GetData()).astype(np.float64)
    p, q, r = xyz[triangles[:, 0]], xyz[triangles[:, 1]], xyz[triangles[:, 2]]
    return np.cross(q - p, r - p)


def edge_face_pairs(triangles):
    """The two faces (a, b) of every edge with exactly two faces."""
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    faces = np.tile(np.arange(len(triangles)), 3)
    keys = np.sort(edges, axis=1)
    order = np.lexsort((keys[:, 1], keys[:, 0]))
    keys, faces = keys[order], faces[order]
    same = np.concatenate([[False], (keys[1:] == keys[:-1]).all(axis=1), [False]])
    # a pair i, i+1 of one edge, and no third face on it
    first = np.nonzero(same[1:-1] & ~same[:-2] & ~same[2:])[0]
    return faces[first], faces[first + 1]


def unit_rows(vectors):
    """Each row over its length (nan for a zero row)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        return vectors / np.linalg.norm(vectors, axis=1)[:, None]


def ridge_sharpness(triangles, before, after, angle=FEATURE_ANGLE, patch=None):
    """Of the edges that are ridges before (faces meet at more than `angle`
    degrees, edges of exactly two faces), the fraction still ridges after
    and the fraction whose angle kept at least half its size; and their count.
    With `patch` (a patch id per triangle), the same again over the ridges
    between two patches only (keys line_...): edges on the remesher's lines."""
    a, b = edge_face_pairs(triangles)
    result = {}
    if patch is not None:
        between = patch[a] != patch[b]
        if between.any():
            sub = _ridge_figures(a[between], b[between], before, after, angle)
            result.update({"line_" + key: value for key, value in sub.items()})
    result.update(_ridge_figures(a, b, before, after, angle))
    return result


def _ridge_figures(a, b, before, after, angle):
    """ridge_sharpness over the edges of face pairs (a, b)."""

    def angles(normals):
        unit = unit_rows(normals)
        with np.errstate(invalid="ignore"):
            return np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", unit[a], unit[b]), -1.0, 1.0)))

    was, now = angles(before), angles(after)
    ridge = was > angle
    if not ridge.any():
        return {"ridges": 0}
    now = np.nan_to_num(now[ridge], nan=0.0)
    was = was[ridge]
    return {"ridges": int(ridge.sum()), "ridges_sharp": float((now > angle).mean()),
            "ridges_kept": float((now >= 0.5 * was).mean())}


def corner_moves(triangles, patch, before, after):
    """(count, largest move) of the points in three patches or more (the
    corners where lines meet), from `before` to `after`; None if there are
    none."""
    used = np.unique(np.stack([triangles.ravel(), np.repeat(patch, 3)], axis=1), axis=0)
    corners = np.nonzero(np.bincount(used[:, 0], minlength=len(before)) >= 3)[0]
    if len(corners) == 0 or len(before) != len(after):
        return None
    return int(len(corners)), float(np.abs(after[corners] - before[corners]).max())


def folds(triangles, normals, surface, ref):
    """Edges of two faces whose normals differ by more than FOLD_ANGLE degrees
    where one of the two faces points against the prepared input under its
    centroid (cosine below -0.5): the mesh turned over there. A tight bend
    that the mesh follows (a lip, a thin part's rounded edge) has both faces
    along the input and is not counted (without a reference every edge
    turning that much counts). Reported, not judged."""
    a, b = edge_face_pairs(triangles)
    unit = unit_rows(normals)
    cosine = np.einsum("ij,ij->i", unit[a], unit[b])
    sharp = np.nan_to_num(cosine, nan=1.0) < np.cos(np.radians(FOLD_ANGLE))
    if ref is None:
        return int(sharp.sum())
    if not sharp.any():
        return 0
    if not hasattr(ref, "face_normals"):
        ref.face_normals = np.nan_to_num(unit_rows(triangle_normals(ref.surface, ref.info["triangles"])))
    xyz = vtk_to_numpy(surface.GetPoints().GetData()).astype(np.float64)
    involved = np.unique(np.concatenate([a[sharp], b[sharp]]))
    _, closest = distances_to(ref.locator, xyz[triangles[involved]].mean(axis=1), cells=True)
    facing = dict(zip(involved.tolist(),
                      np.einsum("ij,ij->i", np.nan_to_num(unit[involved]), ref.face_normals[closest]).tolist()))
    return int(sum(1 for i, j in zip(a[sharp].tolist(), b[sharp].tolist())
                   if min(facing[i], facing[j]) < -0.5))


def validate(output_path, ref, h, checker=None, baseline=None):
    """Check the output against the reference; return a dict of results.

    checker: None, or (path, timeout, env, threads) of dsr-check-intersections;
    baseline: for a recovery row, the none output's (triangles, normals, points).
    """
    surface = read_vtp(output_path)
    info = topology(surface)
    result = {"checks": {}, "topology": {k: v for k, v in info.items()
                                         if k not in ("triangles", "used_points")}}
    checks = result["checks"]
    triangles = info["triangles"]
    if triangles is None:
        checks["triangles"] = False
        result["valid"] = "triangles"
        return result
    checks["triangles"] = True
    ref_info = ref.info if ref else None

    if ref_info is None or ref_info["non_manifold_edges"]:
        checks["manifold"] = None
    else:
        checks["manifold"] = info["non_manifold_edges"] == 0
    if ref_info is None or ref_info["misoriented_edges"]:
        checks["oriented"] = None
    else:
        checks["oriented"] = info["misoriented_edges"] == 0
    if ref_info is None:
        checks["boundary"] = checks["euler"] = None
    else:
        checks["boundary"] = (info["boundary_edges"] == 0) == (ref_info["boundary_edges"] == 0)
        checks["euler"] = info["euler"] == ref_info["euler"]
    areas = triangle_areas(surface, triangles)
    result["min_area_over_h2"] = float(areas.min() / (h * h)) if h else None
    checks["degenerate"] = bool(h) and bool((areas > DEGENERATE_AREA * h * h).all())
    checks["intersect"] = None
    if checker is not None:
        path, timeout, env, threads = checker
        pairs, found, problem = count_intersections(path, output_path, timeout, env, threads)
        result["intersecting_pairs"] = pairs
        result["intersections"] = found
        if problem:
            result["intersect_problem"] = problem
        elif ref is not None and ref.intersecting_pairs:
            # An input that intersects itself cannot give an output that
            # does not (the remesh stays on it): reported, not judged.
            result["intersect_problem"] = "input intersects itself (%d pairs)" % ref.intersecting_pairs
        else:
            checks["intersect"] = pairs == 0
    result["normals"] = triangle_normals(surface, triangles)
    result["triangle_ids"] = triangles
    result["xyz"] = vtk_to_numpy(surface.GetPoints().GetData()).astype(np.float64)
    result["folds"] = folds(triangles, result["normals"], surface, ref)
    patch_array = surface.GetCellData().GetArray("PatchId")
    patch = vtk_to_numpy(patch_array) if patch_array is not None else None
    if baseline is not None and np.array_equal(baseline[0], triangles):
        dots = np.einsum("ij,ij->i", baseline[1], result["normals"])
        result["flips"] = int((dots <= 0.0).sum())
        checks["flipped"] = result["flips"] == 0
        result.update(ridge_sharpness(triangles, baseline[1], result["normals"], patch=patch))
        if patch is not None and h:
            moved = corner_moves(triangles, patch, baseline[2], result["xyz"])
            if moved is not None:
                result["corners"], result["corners_moved_h"] = moved[0], moved[1] / h
    else:
        checks["flipped"] = None

    result["patch_ids"] = int(np.unique(patch).size) if patch is not None else None

    if ref is not None and h:
        distances = ref.distances(result["xyz"][info["used_points"]])
        result["dmax_h"] = float(distances.max() / h)
        result["dmean_h"] = float(distances.mean() / h)
        if FIDELITY:
            result.update(fidelity(surface, ref, h))

    failed = [name for name in CHECKS if checks.get(name) is False]
    if failed:
        result["valid"] = failed[0]
    elif ref is None:
        result["valid"] = "no-ref"
    else:
        result["valid"] = "yes"
    return result


# --------------------------------------------------------------------------
# Table


def fmt(value, spec):
    return "-" if value is None else spec % value


COLUMNS = [  # header, width, row -> text
    ("rel", 5, lambda r: "%g" % r["relative"]),
    ("tris", 8, lambda r: fmt(r.get("triangles"), "%d")),
    ("meanQ", 6, lambda r: fmt(r.get("mean_quality"), "%.3f")),
    ("minAng", 6, lambda r: fmt(r.get("minimum_angle"), "%.1f")),
    ("minAngNC", 8, lambda r: fmt(r.get("minimum_angle_away_from_corners"), "%.1f")),
    ("minAngUF", 8, lambda r: fmt(r.get("minimum_angle_unforced"), "%.1f")),
    ("maxAng", 6, lambda r: fmt(r.get("maximum_angle"), "%.1f")),
    ("maxAngNC", 8, lambda r: fmt(r.get("maximum_angle_away_from_corners"), "%.1f")),
    ("q<0.5", 6, lambda r: fmt(r.get("low_quality_fraction"), "%.4f")),
    ("band", 5, lambda r: fmt(r.get("edges_in_band"), "%.3f")),
    ("lband", 5, lambda r: fmt(r.get("edges_in_local_band"), "%.3f")),
    ("bnd o/i", 11, lambda r: "%s/%s" % (fmt(r.get("boundary_out"), "%d"), fmt(r.get("boundary_in"), "%d"))),
    ("chi o/i", 9, lambda r: "%s/%s" % (fmt(r.get("euler_out"), "%d"), fmt(r.get("euler_in"), "%d"))),
    ("dmax/h", 8, lambda r: fmt(r.get("dmax_h"), "%.3g")),
    ("dmean/h", 8, lambda r: fmt(r.get("dmean_h"), "%.3g")),
    ("dback/h", 8, lambda r: fmt(r.get("dback_max_h"), "%.3g")),
    ("recall", 6, lambda r: fmt(r.get("feature_recall"), "%.3f")),
    ("prec", 6, lambda r: fmt(r.get("feature_precision"), "%.3f")),
    ("rec+s", 6, lambda r: fmt(r.get("feature_recall_chord"), "%.3f")),
    ("recL", 6, lambda r: fmt(r.get("feature_recall_lines"), "%.3f")),
    ("prec+s", 6, lambda r: fmt(r.get("feature_precision_chord"), "%.3f")),
    ("x", 6, lambda r: fmt(r.get("intersecting_pairs"), "%d")),
    ("x_in", 6, lambda r: fmt(r.get("intersecting_pairs_in"), "%d")),
    ("folds", 5, lambda r: fmt(r.get("folds"), "%d")),
    ("rec", 13, lambda r: r.get("recovery", "none")),
    ("flips", 5, lambda r: fmt(r.get("flips"), "%d")),
    ("ridge s/k", 11, lambda r: "%s/%s" % (fmt(r.get("ridges_sharp"), "%.3f"), fmt(r.get("ridges_kept"), "%.3f"))),
    ("moved/undone", 13, lambda r: "%s/%s" % (fmt(r.get("moved"), "%d"), fmt(r.get("undone"), "%d"))),
    ("tri/s", 8, lambda r: fmt(r.get("triangles_per_s"), "%.0f")),
    ("MB", 6, lambda r: fmt(r.get("peak_mb"), "%.0f")),
    ("valid", 10, lambda r: r.get("valid") or "-"),
]


def status_text(row):
    if row["status"] == "FAIL":
        return "FAIL (%s)" % row["message"][:60]
    if row["status"] == "CRASH":
        return "CRASH (%s)" % row["message"]
    return row["status"]


def print_row(name, name_width, cells):
    print("%s  %s" % (name.ljust(name_width), "  ".join(cells)))
    sys.stdout.flush()


# --------------------------------------------------------------------------
# One file


def stem_of(relative):
    return relative.replace(os.sep, "__").replace(".", "_")


def prepare_reference(args, relative):
    """Run --features-only; return (Reference or None, problem text)."""
    stem = os.path.join(args.out_dir, stem_of(relative) + "__prepared")
    output, report = stem + ".vtp", stem + ".json"
    remove_stale(output, report)
    command = [args.run_tool, os.path.join(args.data, relative), output, "--features-only", "--quiet",
               "--report", report] + args.tool_extra
    status, message, _, _ = run_tool(command, args.timeout, args.env)
    if status != "ok":
        return None, "%s %s" % (status, message)
    try:
        ref = Reference(output)
    except Exception as error:  # unreadable or odd reference: compare nothing
        return None, str(error)
    if args.run_checker:
        pairs, _, problem = count_intersections(args.run_checker, output, args.timeout, args.env,
                                                args.threads)
        ref.intersecting_pairs = None if problem else pairs
    return ref, ""


def remesh(args, relative, relative_length, ref, ref_problem, mode="none", baseline=None):
    """Run one remesh and measure it; return the row dict."""
    stem = os.path.join(args.out_dir, "%s__r%g%s" % (stem_of(relative), relative_length,
                                                     "" if mode == "none" else "__" + mode))
    output, report_path, lines_path = stem + ".vtp", stem + ".json", stem + ".lines.vtp"
    remove_stale(output, report_path, lines_path)
    command = [args.run_tool, os.path.join(args.data, relative), output, "--relative-edge-length",
               "%g" % relative_length, "--quiet", "--report", report_path,
               "--lines", lines_path] + args.tool_extra + args.tool_option
    if mode != "none":
        command += ["--recovery", mode]
    status, message, wall, peak = run_tool(command, args.timeout, args.env)
    row = {"file": relative, "relative": relative_length, "status": status, "message": message,
           "wall_s": wall, "peak_mb": peak, "command": command, "reference_problem": ref_problem or None,
           "recovery": mode}
    if ref is not None:
        row["boundary_in"] = ref.info["boundary_edges"]
        row["euler_in"] = ref.info["euler"]
        row["intersecting_pairs_in"] = ref.intersecting_pairs
    if status != "ok":
        return row
    report = load_json(report_path)
    row["report"] = report
    if report is None:
        row["valid"] = "report"
        return row
    quality = report.get("quality", {})
    timings = report.get("timings_s", {})
    row["triangles"] = report.get("output", {}).get("triangles")
    if args.repeat > 1:
        # The same run again (without the fidelity measurement, to a scratch
        # file): the fastest meshing stages count, the machine's noise less.
        spent = [sum(timings.get(key, 0.0) for key in SPEED_TIMINGS)]
        scratch = stem + ".repeat"
        again = [scratch + ".vtp" if c == output else scratch + ".json" if c == report_path else
                 scratch + ".lines.vtp" if c == lines_path else c for c in command] + ["--no-fidelity"]
        for _ in range(args.repeat - 1):
            if run_tool(again, args.timeout, args.env)[0] != "ok":
                break
            other = load_json(scratch + ".json") or {}
            if other.get("output", {}).get("triangles") != row["triangles"]:
                row["repeat_problem"] = "a repeated run gave another mesh"
                break
            faster = other.get("timings_s", {})
            spent.append(sum(faster.get(key, 0.0) for key in SPEED_TIMINGS))
            if spent[-1] < min(spent[:-1]):
                timings.update({key: faster[key] for key in SPEED_TIMINGS if key in faster})
        remove_stale(scratch + ".vtp", scratch + ".json", scratch + ".lines.vtp")
        row["meshing_runs_s"] = spent
    for key in ("mean_quality", "minimum_angle", "maximum_angle", "low_quality_fraction", "edges_in_band",
                "edges_in_local_band",
                "target_edge_length", "minimum_angle_away_from_corners",
                "maximum_angle_away_from_corners", "small_angle_triangles",
                "small_angle_triangles_at_corners", "minimum_angle_unforced",
                "small_angle_triangles_forced"):
        row[key] = quality.get(key)
    seconds = sum(timings.get(key, 0.0) for key in SPEED_TIMINGS)
    if row["triangles"] is not None and seconds > 0:
        row["triangles_per_s"] = row["triangles"] / seconds
    h = row["target_edge_length"]
    recovery = report.get("recovery", {})
    row["moved"], row["undone"] = recovery.get("moved_points"), recovery.get("undone_points")
    try:
        checker = (args.run_checker, args.timeout, args.env, args.threads) if args.run_checker else None
        checked = validate(output, ref, h, checker, baseline)
    except Exception as error:  # a reader failing is an invalid output too
        checked = {"valid": "unreadable", "error": str(error), "checks": {}}
    row.update(checked)
    if FIDELITY and ref is not None and h and os.path.exists(lines_path):
        try:
            row["feature_recall_lines"] = recall_on_lines(lines_path, ref, h)
        except Exception as error:  # reported, not judged
            row["lines_problem"] = str(error)
    topo = checked.get("topology", {})
    row["boundary_out"] = topo.get("boundary_edges")
    row["euler_out"] = topo.get("euler")
    return row


# --------------------------------------------------------------------------


def parse_bytes(text):
    match = re.fullmatch(r"\s*([0-9.]+)\s*([kKmMgG]?)[bB]?\s*", text)
    if not match:
        raise argparse.ArgumentTypeError("not a size: %r (e.g. 6000000, 500k, 6M)" % text)
    scale = {"": 1, "k": 10 ** 3, "m": 10 ** 6, "g": 10 ** 9}[match.group(2).lower()]
    return int(float(match.group(1)) * scale)


def parse_recovery(text):
    modes = [m.strip() for m in text.split(",") if m.strip()]
    wrong = [m for m in modes if m not in RECOVERY_MODES]
    if not modes or wrong:
        raise argparse.ArgumentTypeError("recovery modes are %s, not %r" % (",".join(RECOVERY_MODES), text))
    return (["none"] if "none" not in modes else []) + sorted(modes, key=RECOVERY_MODES.index)


def parse_relative(text):
    try:
        values = [float(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError("not a comma-separated list of numbers: %r" % text)
    if not values or any(not 0 < v < 1 for v in values):
        raise argparse.ArgumentTypeError("relative edge lengths must be in (0, 1): %r" % text)
    return values


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", default=os.path.normpath(os.path.join(REPO, "..", "shared", "data")),
                        help="folder searched recursively for surfaces (default: %(default)s)")
    parser.add_argument("--defects", action="store_true", help="include the defects/ subfolder")
    parser.add_argument("--max-bytes", type=parse_bytes, default=6 * 10 ** 6,
                        help="skip files larger than this (default: 6M = 6000000 bytes)")
    parser.add_argument("--only", default=None, help="only files whose relative path matches this regex")
    parser.add_argument("--relative", type=parse_relative, default=parse_relative("0.01,0.02"),
                        help="comma-separated relative edge lengths (default: 0.01,0.02)")
    parser.add_argument("--timeout", type=float, default=120.0, help="seconds per run (default: %(default)s)")
    parser.add_argument("--tool", default=os.path.join(REPO, "build", "bin", "surface-remesh"),
                        help="surface-remesh executable (default: %(default)s)")
    parser.add_argument("--out-dir", default="/tmp/dsr-sweep", help="scratch folder (default: %(default)s)")
    parser.add_argument("--no-snapshot", action="store_true",
                        help="run --tool in place instead of a copy taken at the start")
    parser.add_argument("--threads", type=int, default=0, help="pass --threads N to the tool (default: all)")
    parser.add_argument("--adaptive-size", action="store_true",
                        help="pass --adaptive-size: sizes from curvature and bent lines")
    parser.add_argument("--json", default=None, help="also write all rows and the summary to this JSON file")
    parser.add_argument("--no-fidelity", action="store_true",
                        help="skip the two-sided distance and the feature recall / precision")
    parser.add_argument("--repeat", type=int, default=1, metavar="N",
                        help="run each remesh N times and keep the fastest meshing stages (default 1)")
    parser.add_argument("--tool-option", action="append", default=[], metavar="OPTION",
                        help="pass OPTION on to every remesh run (repeat it; e.g. "
                             "--tool-option=--dangling-line-length --tool-option=0)")
    parser.add_argument("--recovery", type=parse_recovery, default=["none"],
                        help="comma-separated --recovery modes to run (default: none; none is always run)")
    args = parser.parse_args(argv)
    global FIDELITY
    FIDELITY = not args.no_fidelity
    if args.only:
        try:
            re.compile(args.only)
        except re.error as error:
            parser.error("--only: %s" % error)
    if args.timeout <= 0:
        parser.error("--timeout must be > 0")
    if args.repeat < 1:
        parser.error("--repeat must be >= 1")
    args.data = os.path.abspath(args.data)
    args.tool = os.path.abspath(args.tool)
    if not os.access(args.tool, os.X_OK):
        parser.error("--tool %s is not an executable" % args.tool)
    if not os.path.isdir(args.data):
        parser.error("--data %s is not a folder" % args.data)
    args.tool_extra = ["--threads", str(args.threads)] if args.threads else []
    if args.adaptive_size:
        args.tool_extra.append("--adaptive-size")
    os.makedirs(args.out_dir, exist_ok=True)

    start = time.monotonic()
    counters = cpu_counters()
    if args.no_snapshot:
        args.run_tool, args.run_checker, args.env = args.tool, checker_next_to(args.tool), None
        identity = {"source": args.tool, "snapshot": False}
    else:
        try:
            args.run_tool, args.run_checker, args.env, identity = snapshot_tool(
                args.tool, os.path.join(args.out_dir, "tool"))
        except (OSError, RuntimeError, subprocess.CalledProcessError) as error:
            parser.error("cannot take a snapshot of %s: %s" % (args.tool, error))
        print("tool: snapshot of %s in %s (%s; %s)"
              % (args.tool, os.path.dirname(os.path.dirname(args.run_tool)), identity["version"],
                 ", ".join("%s %s" % (name, digest[:12]) for name, digest in identity["files"].items())))
    if not args.run_checker:
        print("no %s next to %s: intersect n/a" % (CHECKER, args.tool))
    files, skipped = surface_files(args.data, args.defects, args.max_bytes, args.only)
    for relative, size in skipped:
        print("skipped (%d bytes > --max-bytes %d): %s" % (size, args.max_bytes, relative))
    name_width = max([len(f) for f in files] + [4])
    print_row("file", name_width, [h.rjust(w) for h, w, _ in COLUMNS] + ["status"])

    rows = []
    for relative in files:
        ref, ref_problem = prepare_reference(args, relative)
        if ref_problem:
            print("reference (--features-only) of %s: %s" % (relative, ref_problem))
        for relative_length in args.relative:
            baseline = None
            for mode in args.recovery:
                row = remesh(args, relative, relative_length, ref, ref_problem, mode, baseline)
                if mode == "none" and row.get("triangle_ids") is not None:
                    baseline = (row["triangle_ids"], row["normals"], row["xyz"])
                row.pop("triangle_ids", None)
                row.pop("normals", None)
                row.pop("xyz", None)
                rows.append(row)
                print_row(relative, name_width,
                          [get(row).rjust(w) for _, w, get in COLUMNS] + [status_text(row)])
        del ref
    elapsed = time.monotonic() - start
    steal = None
    later = cpu_counters()
    if counters is not None and later is not None and later[1] > counters[1]:
        steal = (later[0] - counters[0]) / (later[1] - counters[1])

    ok = [r for r in rows if r["status"] == "ok"]
    valid = [r for r in ok if r.get("valid") == "yes"]
    qualities = [r["mean_quality"] for r in valid if r.get("mean_quality") is not None]
    speeds = [r["triangles_per_s"] for r in ok if r.get("triangles_per_s") is not None]
    peaks = [r["peak_mb"] for r in ok if r.get("peak_mb") is not None]
    failing = sorted({r["file"] for r in rows if r["status"] != "ok"})
    invalid_ok = [r for r in ok if r.get("valid") not in ("yes", "no-ref")]
    summary = {
        "runs": len(rows), "ok": len(ok), "valid": len(valid), "recovery": args.recovery,
        "median_mean_quality_valid": statistics.median(qualities) if qualities else None,
        "median_triangles_per_s": statistics.median(speeds) if speeds else None,
        "seconds": stage_seconds(ok),
        "peak_mb": {"median": statistics.median(peaks) if peaks else None,
                    "largest": max(peaks) if peaks else None},
        "failing_files": failing,
        "exit0_invalid": ["%s @ %g (%s): %s" % (r["file"], r["relative"], r["recovery"], r["valid"])
                          for r in invalid_ok],
        "skipped": [s[0] for s in skipped], "elapsed_s": elapsed, "cpu_steal_fraction": steal,
        "tool": identity,
    }
    print()
    print("runs: %d   ok: %d   valid: %d   (%d files x %d sizes x %d recovery modes, %.1f s)"
          % (len(rows), len(ok), len(valid), len(files), len(args.relative), len(args.recovery), elapsed))
    for mode in args.recovery[1:]:
        compared = [r for r in ok if r.get("recovery") == mode and r.get("flips") is not None]
        print("recovery %s: %d ok runs compared with none, flipped triangles %d, moved points %d, "
              "undone %d" % (mode, len(compared), sum(r["flips"] for r in compared),
                             sum(r.get("moved") or 0 for r in compared),
                             sum(r.get("undone") or 0 for r in compared)))
        for prefix, what in (("", "ridges of the none runs"),
                             ("line_", "of them between two patches (on lines)")):
            with_ridges = [r for r in compared if r.get(prefix + "ridges")]
            if not with_ridges:
                continue
            count, sharp, kept = (prefix + key for key in ("ridges", "ridges_sharp", "ridges_kept"))
            ridges = sum(r[count] for r in with_ridges)
            print("recovery %s: %s %d, still ridges %.4f, kept half their angle %.4f "
                  "(worst run %.3f / %.3f)" % (
                      mode, what, ridges, sum(r[count] * r[sharp] for r in with_ridges) / ridges,
                      sum(r[count] * r[kept] for r in with_ridges) / ridges,
                      min(r[sharp] for r in with_ridges), min(r[kept] for r in with_ridges)))
        with_corners = [r for r in compared if r.get("corners")]
        if with_corners:
            print("recovery %s: points in three patches or more (corners) %d over %d runs, largest move "
                  "%.3g h" % (mode, sum(r["corners"] for r in with_corners), len(with_corners),
                              max(r["corners_moved_h"] for r in with_corners)))
    print("median mean quality (valid runs): %s" % fmt(summary["median_mean_quality_valid"], "%.4f"))
    print("median triangles/s (ok runs): %s" % fmt(summary["median_triangles_per_s"], "%.0f"))
    print("seconds over the ok runs: meshing (%s) %.2f, fidelity measurement %.2f"
          % (" + ".join(SPEED_TIMINGS), summary["seconds"]["meshing"], summary["seconds"]["fidelity"]))
    if steal is not None:
        print("CPU time the hypervisor took from this machine during the sweep (/proc/stat steal): "
              "%.1f%%" % (100.0 * steal))
    print("peak resident memory of a run (ok runs): median %s MB, largest %s MB"
          % (fmt(summary["peak_mb"]["median"], "%.0f"), fmt(summary["peak_mb"]["largest"], "%.0f")))

    def median_of(key):
        values = [r[key] for r in valid if r.get(key) is not None]
        return statistics.median(values) if values else None

    def worst_of(key, pick):
        values = [r[key] for r in valid if r.get(key) is not None]
        return pick(values) if values else None

    for key, pick, label in (("minimum_angle_away_from_corners", min, "min angle away from corners"),
                             ("minimum_angle_unforced", min, "min angle no corner forces"),
                             ("maximum_angle", max, "max angle"),
                             ("maximum_angle_away_from_corners", max, "max angle away from corners"),
                             ("low_quality_fraction", max, "fraction q<0.5"),
                             ("edges_in_band", min, "edges in band"),
                             ("edges_in_local_band", min, "edges in local band"),
                             ("dmax_h", max, "dmax/h"), ("dback_max_h", max, "dback/h"),
                             ("feature_recall", min, "feature recall"),
                             ("feature_precision", min, "feature precision")):
        print("%s (valid runs): median %s, worst %s" % (label, fmt(median_of(key), "%.4g"),
                                                        fmt(worst_of(key, pick), "%.4g")))
    with_folds = [r for r in valid if r.get("folds")]
    print("folds (valid runs): %d in %d run(s)%s" % (sum(r["folds"] for r in with_folds), len(with_folds),
          "".join(" %s@%g:%d" % (r["file"], r["relative"], r["folds"]) for r in with_folds)))
    # How hard the patches were to close: whole-patch retries of the front
    # at other sizes, and patches the front gave up to the local remesher.
    for key, label in (("patch_retries", "whole-patch retries"),
                       ("local_remeshed_patches", "patches meshed from their host faces")):
        hit = [r for r in rows if r["status"] == "ok" and (r.get("report") or {}).get("mesh", {}).get(key)]
        print("%s (ok runs): %d in %d run(s)%s" % (
            label, sum(r["report"]["mesh"][key] for r in hit), len(hit),
            "".join(" %s@%g:%d" % (r["file"], r["relative"], r["report"]["mesh"][key]) for r in hit)))
    print("failing files (%d): %s" % (len(failing), ", ".join(failing) if failing else "none"))
    for r in rows:
        if r["status"] != "ok":
            print("  %s @ %g (%s): %s %s" % (r["file"], r["relative"], r["recovery"], r["status"], r["message"]))
    print("exit 0 but invalid (%d):%s" % (len(invalid_ok), "" if invalid_ok else " none"))
    for r in invalid_ok:
        t = r.get("topology", {})
        print("  %s @ %g (%s): %s (boundary %s/%s, chi %s/%s, non-manifold %s, misoriented %s, min area/h^2 %s,"
              " intersecting pairs %s)"
              % (r["file"], r["relative"], r["recovery"], r["valid"], r.get("boundary_out"), r.get("boundary_in"),
                 r.get("euler_out"), r.get("euler_in"), t.get("non_manifold_edges"),
                 t.get("misoriented_edges"), fmt(r.get("min_area_over_h2"), "%.3g"),
                 fmt(r.get("intersecting_pairs"), "%d")))
    if args.json:
        with open(args.json, "w") as handle:
            json.dump({"rows": rows, "summary": summary}, handle, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
