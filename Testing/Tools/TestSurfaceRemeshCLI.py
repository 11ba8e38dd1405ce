#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Black-box tests of the ``surface-remesh`` command-line tool.

Run by ctest (test ``SurfaceRemeshCLI``) as::

    /usr/bin/python3 TestSurfaceRemeshCLI.py --tool build/bin/surface-remesh \\
        --data Data --shared-data ../shared/data --work SCRATCHDIR [-k PATTERN] [-v]

The tool's contract, as tested here:

- exit 0 on success, 1 on an error, 2 on bad usage; never a signal, never
  a hang (every run is limited to 60 s);
- on exit 1, stderr holds exactly one line ``surface-remesh: error: ...``
  naming the problem, optionally preceded by ``surface-remesh: warning: ...``
  lines and nothing else;
- every input format (.stl ASCII and binary, .obj, .obj.gz, .ply ASCII and
  binary, .vtp, .vtk ASCII and binary) reads; missing, empty, truncated and
  garbage files are refused cleanly (truncated files may also succeed, with
  a valid output);
- ``--features-only`` writes triangles with a ``PatchId`` cell array, the
  same for any thread count.

Every input is generated in SCRATCHDIR with vtkmodules writers (a
tessellated unit cube: 12 ridges, 8 corners, 6 patches); the shared corpus
(``--shared-data``) adds the defect files, a multi-solid STL and fandisk;
cases that need it are skipped when it is absent. Each check is one case;
the last line printed is ``N passed, M failed`` and the exit status is
non-zero when M > 0.  ``-k REGEX`` runs a subset; ``-v`` prints each
case's detail; ``--tolerate-vtk-log`` (diagnosis only, not for CI) ignores
VTK's own colour-coded log blocks on stderr, to see what else fails.
"""

import argparse
import gzip
import json
import os
import random
import re
import shlex
import subprocess
import sys
import time
import traceback

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersCore import vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkTessellatedBoxSource
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkOBJWriter, vtkSTLReader, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataReader, vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYReader, vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

ERROR_PREFIX = "surface-remesh: error: "
WARNING_PREFIX = "surface-remesh: warning: "
TIMEOUT_S = 60
TRUNCATE_FRACTION = 0.4

# Input formats: name -> (file suffix, writer function name). The writers
# are defined below; each writes the test cube in that encoding.
FORMATS = [
    ("stl-ascii", ".stl"),
    ("stl-binary", ".stl"),
    ("obj", ".obj"),
    ("obj-gz", ".obj.gz"),
    ("ply-ascii", ".ply"),
    ("ply-binary", ".ply"),
    ("vtp", ".vtp"),
    ("vtk-ascii", ".vtk"),
    ("vtk-binary", ".vtk"),
]


class Failure(Exception):
    """A case's check did not hold."""


class Skip(Exception):
    """A case cannot run here (missing optional data)."""


# ------------------------------------------------------------------------------
# Running the tool


class Result:
    """Outcome of one tool run."""

    def __init__(self, command, returncode, stdout, stderr, seconds, timed_out):
        self.command = command
        self.returncode = returncode
        self.stdout = stdout
        self.stderr = stderr
        self.seconds = seconds
        self.timed_out = timed_out

    def describe(self):
        """Exit status and stderr, for failure messages."""
        status = "timed out after %d s" % TIMEOUT_S if self.timed_out else "exit %s" % self.returncode
        text = "%s; command: %s" % (status, " ".join(shlex.quote(c) for c in self.command))
        if self.stderr.strip():
            text += "\n      stderr: " + "\n              ".join(self.stderr.strip().splitlines()[:6])
        return text


class Tool:
    """Runs surface-remesh and remembers every command (for reproduction)."""

    def __init__(self, path, work):
        self.path = path
        self.work = work

    def run(self, *args):
        command = [self.path] + [str(a) for a in args]
        start = time.monotonic()
        try:
            done = subprocess.run(command, cwd=self.work, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  stdin=subprocess.DEVNULL, timeout=TIMEOUT_S)
        except subprocess.TimeoutExpired as timeout:
            return Result(command, None, (timeout.stdout or b"").decode("utf-8", "replace"),
                          (timeout.stderr or b"").decode("utf-8", "replace"), TIMEOUT_S, True)
        return Result(command, done.returncode, done.stdout.decode("utf-8", "replace"),
                      done.stderr.decode("utf-8", "replace"), time.monotonic() - start, False)


def require_no_crash(result):
    """Fail on a hang, a signal or an exit status outside 0, 1, 2."""
    if result.timed_out:
        raise Failure("HANG: " + result.describe())
    if result.returncode < 0:
        raise Failure("CRASH (signal %d): %s" % (-result.returncode, result.describe()))
    if result.returncode not in (0, 1, 2):
        raise Failure("unexpected exit status: " + result.describe())


def error_message(result):
    """Check a clean exit-1 refusal; return the error message (without prefix).

    stderr must be zero or more warning lines followed by exactly one error
    line with a non-empty message; any other line (e.g. VTK's own log
    output) is a failure.
    """
    require_no_crash(result)
    if result.returncode != 1:
        raise Failure("expected exit 1: " + result.describe())
    lines = stderr_lines(result)
    errors = [line for line in lines if line.startswith(ERROR_PREFIX)]
    if len(errors) != 1:
        raise Failure("expected exactly one '%s' line, got %d: %s" % (ERROR_PREFIX.strip(), len(errors),
                                                                       result.describe()))
    stray = [line for line in lines if not line.startswith((ERROR_PREFIX, WARNING_PREFIX))]
    if stray:
        raise Failure("stderr has %d line(s) that are neither error nor warning lines, first: %r; %s"
                      % (len(stray), stray[0][:160], result.describe()))
    if lines[-1] != errors[0]:
        raise Failure("the error line is not the last line on stderr: " + result.describe())
    message = errors[0][len(ERROR_PREFIX):].strip()
    if not message:
        raise Failure("empty error message: " + result.describe())
    if UNPRINTABLE.search(message):
        raise Failure("the error line carries unprintable bytes (raw file contents?): %r" % message[:160])
    return message


# Control characters (not tab), DEL, C1 controls, and U+FFFD from bytes that
# are not UTF-8: an error line should be readable text.
UNPRINTABLE = re.compile(r"[\x00-\x08\x0a-\x1f\x7f-\x9f\ufffd]")

# VTK's own logger (loguru) output: colour-wrapped blocks, possibly spanning
# several lines. Only removed with --tolerate-vtk-log (a diagnosis aid).
VTK_LOG_BLOCK = re.compile(r"\x1b\[0m\x1b\[[0-9;]*m.*?\x1b\[0m\n?", re.S)
TOLERATE_VTK_LOG = False


def stderr_lines(result):
    """Non-empty stderr lines, split at newlines only (a \\r inside a line stays in it)."""
    text = result.stderr
    if TOLERATE_VTK_LOG:
        text = VTK_LOG_BLOCK.sub("", text)
    return [line for line in text.split("\n") if line.strip()]


def require_success(result):
    require_no_crash(result)
    if result.returncode != 0:
        raise Failure("expected exit 0: " + result.describe())


# ------------------------------------------------------------------------------
# Reading results back


def read_polydata(path):
    """Read a surface written by the tool with the VTK reader for its extension."""
    lower = path.lower()
    if lower.endswith(".vtp"):
        reader = vtkXMLPolyDataReader()
    elif lower.endswith(".vtk"):
        reader = vtkPolyDataReader()
    elif lower.endswith(".stl"):
        reader = vtkSTLReader()
    elif lower.endswith(".ply"):
        reader = vtkPLYReader()
    elif lower.endswith(".obj"):
        reader = vtkOBJReader()
    else:
        raise Failure("no reader for %s" % path)
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def triangle_count(data):
    """Number of polygon cells with exactly three points."""
    polys = data.GetPolys()
    if polys.GetNumberOfCells() == 0:
        return 0
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    return int(((offsets[1:] - offsets[:-1]) == 3).sum())


def require_valid_output(path, patch_ids=True):
    """The output exists, reads, has triangles and (optionally) a full PatchId array."""
    if not os.path.isfile(path) or os.path.getsize(path) == 0:
        raise Failure("output %s missing or empty" % path)
    data = read_polydata(path)
    triangles = triangle_count(data)
    if triangles == 0:
        raise Failure("output %s has no triangles (%d cells)" % (path, data.GetNumberOfCells()))
    if patch_ids:
        array = data.GetCellData().GetArray("PatchId")
        if array is None:
            raise Failure("output %s has no PatchId cell array" % path)
        if array.GetNumberOfTuples() != data.GetNumberOfCells():
            raise Failure("PatchId has %d values for %d cells" % (array.GetNumberOfTuples(),
                                                                  data.GetNumberOfCells()))
        if data.GetNumberOfCells() and array.GetRange()[0] < 0:
            raise Failure("PatchId has negative values")
    return data


def read_report(path):
    """Parse the --report JSON and check its sections."""
    if not os.path.isfile(path):
        raise Failure("report %s was not written" % path)
    try:
        with open(path) as handle:
            report = json.load(handle)
    except ValueError as error:
        raise Failure("report %s is not valid JSON: %s" % (path, error))
    for section in ("input", "features", "output", "timings_s"):
        if not isinstance(report.get(section), dict):
            raise Failure("report has no '%s' section" % section)
    return report


# ------------------------------------------------------------------------------
# Generating inputs


def cube(quads=True):
    """Unit cube, 4 x 4 quads per face, shared points (98 points, 96 quads)."""
    box = vtkTessellatedBoxSource()
    box.SetLevel(3)
    box.QuadsOn()
    box.Update()
    if quads:
        return box.GetOutput()
    triangles = vtkTriangleFilter()
    triangles.SetInputData(box.GetOutput())
    triangles.Update()
    return triangles.GetOutput()


def write_format(name, path):
    """Write the test cube to ``path`` in format ``name`` (see FORMATS)."""
    if name.startswith("stl"):
        writer = vtkSTLWriter()
        writer.SetInputData(cube(quads=False))
        writer.SetFileTypeToASCII() if name == "stl-ascii" else writer.SetFileTypeToBinary()
    elif name == "obj":
        writer = vtkOBJWriter()
        writer.SetInputData(cube())
    elif name == "obj-gz":
        plain = path[:-3]
        write_format("obj", plain)
        with open(plain, "rb") as source, gzip.GzipFile(path, "wb", mtime=0) as target:
            target.write(source.read())
        os.remove(plain)
        return
    elif name.startswith("ply"):
        writer = vtkPLYWriter()
        writer.SetInputData(cube())
        writer.SetFileTypeToASCII() if name == "ply-ascii" else writer.SetFileTypeToBinary()
    elif name == "vtp":
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(cube())
    elif name.startswith("vtk"):
        writer = vtkPolyDataWriter()
        writer.SetInputData(cube())
        writer.SetFileTypeToASCII() if name == "vtk-ascii" else writer.SetFileTypeToBinary()
    else:
        raise ValueError(name)
    writer.SetFileName(path)
    if not writer.Write():
        raise RuntimeError("could not write %s" % path)


def write_bytes(path, data):
    with open(path, "wb") as handle:
        handle.write(data)
    return path


CUBE_POINTS = "0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1"
CUBE_QUADS = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]


def nan_cube_points():
    """The 8 cube corners as text rows, with NaN in points 5 and 7."""
    values = CUBE_POINTS.split()
    rows = [values[3 * i:3 * i + 3] for i in range(8)]
    rows[5][0] = "nan"
    rows[7][1] = "nan"
    return [" ".join(row) for row in rows]


def write_nan_vtk(path):
    """ASCII legacy .vtk cube with 2 of its 8 points having a NaN coordinate."""
    lines = ["# vtk DataFile Version 3.0", "cube with two NaN points", "ASCII", "DATASET POLYDATA",
             "POINTS 8 float"] + nan_cube_points() + ["POLYGONS 6 30"]
    lines += ["4 %d %d %d %d" % quad for quad in CUBE_QUADS]
    return write_bytes(path, ("\n".join(lines) + "\n").encode())


def write_nan_obj(path):
    """ASCII .obj cube with 2 of its 8 points having a NaN coordinate."""
    lines = ["# cube with two NaN points"] + ["v " + row for row in nan_cube_points()]
    lines += ["f %d %d %d %d" % tuple(i + 1 for i in quad) for quad in CUBE_QUADS]
    return write_bytes(path, ("\n".join(lines) + "\n").encode())


def write_nan_vtp(path):
    """Binary .vtp triangulated cube with 2 points NaN/infinite (exact bits)."""
    data = cube(quads=False)
    data.GetPoints().SetPoint(5, float("nan"), 0.0, 0.0)
    data.GetPoints().SetPoint(17, 0.0, float("inf"), 1.0)
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(path)
    writer.Write()
    return path


def write_lines_only(path):
    """Legacy .vtk polydata with points and LINES, no polygons."""
    lines = ["# vtk DataFile Version 3.0", "lines only", "ASCII", "DATASET POLYDATA", "POINTS 8 float",
             CUBE_POINTS, "LINES 2 10", "4 0 1 2 3", "4 4 5 6 7"]
    return write_bytes(path, ("\n".join(lines) + "\n").encode())


def write_vertices_only(path):
    """Legacy .vtk polydata with points and VERTICES, no polygons."""
    lines = ["# vtk DataFile Version 3.0", "vertices only", "ASCII", "DATASET POLYDATA", "POINTS 8 float",
             CUBE_POINTS, "VERTICES 1 9", "8 0 1 2 3 4 5 6 7"]
    return write_bytes(path, ("\n".join(lines) + "\n").encode())


def header_garbage(name, generator):
    """Bytes that start like a file of format ``name`` and go on at random."""
    def noise(count):
        return bytes(generator.getrandbits(8) for _ in range(count))
    ply = ("ply\nformat %s 1.0\nelement vertex 50\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 40\nproperty list uchar int vertex_indices\nend_header\n")
    if name == "stl-ascii":
        return b"solid garbage\n facet normal 0 0 1\n  outer loop\n" + noise(3000)
    if name == "stl-binary":  # the announced count matches the size: random floats
        return b"binary STL with random facets".ljust(80) + (60).to_bytes(4, "little") + noise(60 * 50)
    if name == "obj":
        return b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n" + noise(3000)
    if name == "obj-gz":
        return gzip.compress(header_garbage("obj", generator), mtime=0)
    if name == "ply-ascii":
        return (ply % "ascii").encode() + noise(3000)
    if name == "ply-binary":
        return (ply % "binary_little_endian").encode() + noise(3000)
    if name == "vtp":
        return (b'<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">\n'
                b'<PolyData>\n<Piece NumberOfPoints="50" NumberOfPolys="40">\n' + noise(3000))
    if name.startswith("vtk"):
        mode = b"ASCII" if name == "vtk-ascii" else b"BINARY"
        return (b"# vtk DataFile Version 3.0\nrandom\n" + mode + b"\nDATASET POLYDATA\nPOINTS 50 float\n"
                + noise(600) + b"\nPOLYGONS 40 160\n" + noise(640))
    raise ValueError(name)


TETRA_POINTS = "0 0 0  1 0 0  0 1 0  0 0 1"
TETRA_FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
BAD_ID = 99999  # replaces the last id of the second face


def write_bad_ids_obj(path):
    lines = ["v %s %s %s" % tuple(TETRA_POINTS.split()[3 * i:3 * i + 3]) for i in range(4)]
    faces = [list(face) for face in TETRA_FACES]
    faces[1][2] = BAD_ID
    lines += ["f %d %d %d" % tuple(i + 1 for i in face) for face in faces]
    return write_bytes(path, ("\n".join(lines) + "\n").encode())


def write_bad_ids_ply(path):
    faces = [list(face) for face in TETRA_FACES]
    faces[1][2] = BAD_ID
    lines = ["ply", "format ascii 1.0", "element vertex 4", "property float x", "property float y",
             "property float z", "element face 4", "property list uchar int vertex_indices", "end_header"]
    lines += ["%s %s %s" % tuple(TETRA_POINTS.split()[3 * i:3 * i + 3]) for i in range(4)]
    lines += ["3 %d %d %d" % tuple(face) for face in faces]
    return write_bytes(path, ("\n".join(lines) + "\n").encode())


def write_bad_ids_vtk(path, bad=BAD_ID):
    faces = [list(face) for face in TETRA_FACES]
    faces[1][2] = bad
    lines = ["# vtk DataFile Version 3.0", "point id out of range", "ASCII", "DATASET POLYDATA",
             "POINTS 4 float", TETRA_POINTS, "POLYGONS 4 16"] + ["3 %d %d %d" % tuple(face) for face in faces]
    return write_bytes(path, ("\n".join(lines) + "\n").encode())


def write_negative_ids_vtk(path):
    return write_bad_ids_vtk(path, bad=-5)


def write_bad_ids_vtp(path):
    """Binary .vtp (written by VTK, which does not check ids) with one bad id."""
    reader = vtkPolyDataReader()
    reader.SetFileName(write_bad_ids_vtk(path + ".source.vtk"))
    reader.Update()
    writer = vtkXMLPolyDataWriter()
    writer.SetInputData(reader.GetOutput())
    writer.SetFileName(path)
    writer.Write()
    os.remove(path + ".source.vtk")
    return path


# ------------------------------------------------------------------------------
# The cases


class Suite:
    """Holds the options and the registered cases; runs them in order."""

    def __init__(self, args):
        self.args = args
        self.work = os.path.abspath(args.work)
        os.makedirs(self.work, exist_ok=True)
        self.tool = Tool(os.path.abspath(args.tool), self.work)
        self.shared = os.path.abspath(args.shared_data) if args.shared_data else None
        if self.shared and not os.path.isdir(self.shared):
            self.shared = None
        self.cases = []
        self._valid_vtp = None

    def case(self, name, function, *args):
        self.cases.append((name, function, args))

    def path(self, name):
        return os.path.join(self.work, name)

    def valid_vtp(self):
        """A valid input (the cube as .vtp), written once."""
        if self._valid_vtp is None:
            self._valid_vtp = self.path("valid_cube.vtp")
            write_format("vtp", self._valid_vtp)
        return self._valid_vtp

    def need_shared(self, relative):
        if not self.shared:
            raise Skip("no shared data folder (--shared-data %s)" % self.args.shared_data)
        path = os.path.join(self.shared, relative)
        if not os.path.isfile(path):
            raise Skip("%s not found" % path)
        return path

    # -- bad usage -------------------------------------------------------------

    def bad_usage(self, *args):
        """Exit 2, a message on stderr, no output written."""
        output = self.path("bad_usage_out.vtp")
        if os.path.exists(output):
            os.remove(output)
        result = self.tool.run(*[a.replace("{IN}", self.valid_vtp()).replace("{OUT}", output) for a in args])
        require_no_crash(result)
        if result.returncode != 2:
            raise Failure("expected exit 2 (bad usage): " + result.describe())
        if not result.stderr.strip():
            raise Failure("no message on stderr")
        if os.path.exists(output):
            raise Failure("bad usage still wrote %s" % output)
        return result.stderr.strip().splitlines()[0]

    def help(self):
        result = self.tool.run("--help")
        require_success(result)
        if "usage: surface-remesh" not in result.stdout:
            raise Failure("--help does not print 'usage: surface-remesh' on stdout")

    # -- formats -----------------------------------------------------------------

    def format_file(self, name, suffix):
        path = self.path("cube_%s%s" % (name, suffix))
        if not os.path.exists(path):
            write_format(name, path)
        return path

    def format_valid(self, name, suffix):
        source = self.format_file(name, suffix)
        output, report = self.path("out_%s.vtp" % name), self.path("report_%s.json" % name)
        for stale in (output, report):
            if os.path.exists(stale):
                os.remove(stale)
        result = self.tool.run(source, output, "--features-only", "--report", report)
        require_success(result)
        data = require_valid_output(output)
        counts = read_report(report)["features"]
        # Topology decides these for a cube with 90-degree edges.
        expected = {"corners": 8, "patches": 6, "lines": 12, "boundary_edges": 0, "non_manifold_edges": 0}
        wrong = {k: counts.get(k) for k, v in expected.items() if counts.get(k) != v}
        if wrong:
            raise Failure("cube feature counts %s, expected %s" % (wrong, expected))
        return "%d triangles, %d patches" % (triangle_count(data), counts["patches"])

    def format_missing(self, name, suffix):
        missing = self.path("does_not_exist_%s%s" % (name, suffix))
        message = error_message(self.tool.run(missing, self.path("out.vtp"), "--features-only"))
        if os.path.basename(missing) not in message:
            raise Failure("message does not name the file: %r" % message)
        return message

    def format_empty(self, name, suffix):
        empty = write_bytes(self.path("empty_%s%s" % (name, suffix)), b"")
        return error_message(self.tool.run(empty, self.path("out.vtp"), "--features-only"))

    def accepted_or_refused(self, path, prefix="out_"):
        """No crash, no hang; exit 0 with a valid output or a clean exit-1 refusal."""
        output = self.path("%s%s.vtp" % (prefix, os.path.basename(path).replace(".", "_")))
        if os.path.exists(output):
            os.remove(output)
        result = self.tool.run(path, output, "--features-only")
        require_no_crash(result)
        if result.returncode == 0:
            data = require_valid_output(output)
            return "accepted: %d triangles (%.2f s)" % (triangle_count(data), result.seconds)
        return "refused: %s (%.2f s)" % (error_message(result), result.seconds)

    def format_truncated(self, name, suffix):
        with open(self.format_file(name, suffix), "rb") as handle:
            data = handle.read()
        cut = write_bytes(self.path("truncated_%s%s" % (name, suffix)), data[:int(len(data) * TRUNCATE_FRACTION)])
        return self.accepted_or_refused(cut)

    def format_header_garbage(self, name, suffix):
        """A plausible header of the format followed by random bytes."""
        generator = random.Random(40960 + FORMATS.index((name, suffix)))
        path = write_bytes(self.path("header_garbage_%s%s" % (name, suffix)), header_garbage(name, generator))
        return self.accepted_or_refused(path)

    def bad_point_ids(self, writer, suffix):
        """A face refers to a point that does not exist."""
        return self.accepted_or_refused(writer(self.path("bad_point_ids%s" % suffix)))

    def format_garbage(self, name, suffix):
        generator = random.Random(20240 + FORMATS.index((name, suffix)))
        garbage = bytes(generator.getrandbits(8) for _ in range(4096))
        path = write_bytes(self.path("garbage_%s%s" % (name, suffix)), garbage)
        return error_message(self.tool.run(path, self.path("out_garbage.vtp"), "--features-only"))

    def output_format(self, suffix):
        """Each writable output extension gives a file VTK reads back."""
        output = self.path("out_format%s" % suffix)
        if os.path.exists(output):
            os.remove(output)
        require_success(self.tool.run(self.valid_vtp(), output, "--features-only"))
        data = require_valid_output(output, patch_ids=suffix in (".vtp", ".vtk"))
        return "%d triangles" % triangle_count(data)

    def lines_output(self, suffix):
        """--lines writes polylines with LineId and LineKind cell arrays."""
        lines = self.path("lines%s" % suffix)
        if os.path.exists(lines):
            os.remove(lines)
        require_success(self.tool.run(self.valid_vtp(), self.path("out.vtp"), "--features-only",
                                      "--lines", lines))
        if not os.path.isfile(lines):
            raise Failure("lines file not written")
        data = read_polydata(lines)
        if data.GetNumberOfLines() == 0:
            raise Failure("no line cells in %s" % lines)
        for array in ("LineId", "LineKind"):
            values = data.GetCellData().GetArray(array)
            if values is None or values.GetNumberOfTuples() != data.GetNumberOfCells():
                raise Failure("%s cell array missing or incomplete" % array)
        return "%d lines" % data.GetNumberOfLines()

    # -- bad contents ----------------------------------------------------------------

    def nan_points(self, writer, suffix, count):
        """NaN coordinates: a warning or an error that says NaN and how many points."""
        path = writer(self.path("nan_points%s" % suffix))
        output = self.path("out_nan.vtp")
        if os.path.exists(output):
            os.remove(output)
        result = self.tool.run(path, output, "--features-only")
        require_no_crash(result)
        number = re.compile(r"(?<![\d.])%d(?![\d.])" % count)
        if result.returncode == 0:
            warnings = [line for line in stderr_lines(result) if line.startswith(WARNING_PREFIX)]
            nan = [line for line in warnings if re.search(r"\bnan\b", line, re.I)]
            if not nan:
                raise Failure("exit 0 without a warning line mentioning NaN: " + result.describe())
            if not number.search(nan[0]):
                raise Failure("the NaN warning does not say %d points: %r" % (count, nan[0]))
            stray = [line for line in stderr_lines(result) if not line.startswith((ERROR_PREFIX, WARNING_PREFIX))]
            if stray:
                raise Failure("stderr has %d stray line(s) besides the warning, first: %r"
                              % (len(stray), stray[0][:160]))
            require_valid_output(output)
            return "accepted with warning: " + nan[0]
        message = error_message(result)
        if not re.search(r"\bnan\b|infinite|non-finite", message, re.I):
            raise Failure("error does not mention NaN/infinite: %r" % message)
        if not number.search(message):
            raise Failure("error does not say %d points: %r" % (count, message))
        return "refused: " + message

    def no_polygons(self, writer, name):
        path = writer(self.path("%s.vtk" % name))
        return error_message(self.tool.run(path, self.path("out.vtp"), "--features-only"))

    # -- options -----------------------------------------------------------------

    def remesh(self):
        """Without --features-only the advancing-front remesher runs: a closed,
        triangulated cube comes out closed, with PatchId and a quality section."""
        output = self.path("out_remesh.vtp")
        report = self.path("report_remesh.json")
        result = self.tool.run(self.valid_vtp(), output, "--relative-edge-length", "0.1",
                               "--report", report)
        require_no_crash(result)
        if result.returncode != 0:
            raise Failure("remeshing failed: " + result.describe())
        data = require_valid_output(output)
        with open(report) as handle:
            document = json.load(handle)
        quality = document.get("quality", {})
        for key in ("mean_quality", "minimum_angle", "maximum_angle", "edges_in_band"):
            if key not in quality:
                raise Failure("report has no quality.%s" % key)
        mesh = document.get("mesh", {})
        for key in ("retries", "ear_clipped", "turn_repairs", "fanned_holes", "local_remeshed_patches",
                    "intersecting_patch_meshes"):
            if key not in mesh:
                raise Failure("report has no mesh.%s" % key)
        if mesh["intersecting_patch_meshes"] != 0:
            raise Failure("a cube's patch mesh was refused for crossing triangles")
        if quality["mean_quality"] < 0.9:
            raise Failure("mean quality %.3f < 0.9 on a cube" % quality["mean_quality"])
        return "%d triangles, mean quality %.3f" % (triangle_count(data), quality["mean_quality"])

    def edge_length_bounds(self):
        """--max-edge-length caps the target: asked for edges of 0.5 on the
        unit cube with at most 0.2, the report's target is 0.2 and the band
        holds round it."""
        output = self.path("out_remesh_bounds.vtp")
        report = self.path("report_remesh_bounds.json")
        result = self.tool.run(self.valid_vtp(), output, "--edge-length", "0.5",
                               "--max-edge-length", "0.2", "--report", report)
        require_no_crash(result)
        if result.returncode != 0:
            raise Failure("remeshing with --max-edge-length failed: " + result.describe())
        require_valid_output(output)
        quality = read_report(report).get("quality", {})
        target = quality.get("target_edge_length")
        if target is None or abs(target - 0.2) > 1e-9:
            raise Failure("--max-edge-length 0.2 ignored: target %r" % target)
        if quality.get("edges_in_band", 0.0) < 0.9:
            raise Failure("edges in band %.3f < 0.9 round the capped size" % quality["edges_in_band"])
        return "target %.3f, edges in band %.3f" % (target, quality["edges_in_band"])

    def stretch(self):
        """--stretch and --stretch-direction reach the remesher: the cube
        stretched twice along z comes out valid, with the factor reported."""
        output = self.path("out_remesh_stretch.vtp")
        report = self.path("report_remesh_stretch.json")
        result = self.tool.run(self.valid_vtp(), output, "--relative-edge-length", "0.1",
                               "--stretch", "2", "--stretch-direction", "0,0,1", "--report", report)
        require_no_crash(result)
        if result.returncode != 0:
            raise Failure("remeshing with --stretch failed: " + result.describe())
        require_valid_output(output)
        sizing = read_report(report).get("sizing", {})
        if sizing.get("stretch_factor") != 2:
            raise Failure("--stretch 2 not reported: %r" % sizing.get("stretch_factor"))
        return "stretch factor %s" % sizing["stretch_factor"]

    def remesh_preparation_options(self):
        """--no-ridges, --no-merge and --no-orientation-repair reach the remesher
        too (they were taken and ignored without --features-only): the cube
        without ridges is one patch without lines."""
        output = self.path("out_remesh_no_ridges.vtp")
        report = self.path("report_remesh_no_ridges.json")
        result = self.tool.run(self.valid_vtp(), output, "--relative-edge-length", "0.1",
                               "--no-ridges", "--no-orientation-repair", "--report", report)
        require_no_crash(result)
        if result.returncode != 0:
            raise Failure("remeshing with --no-ridges failed: " + result.describe())
        require_valid_output(output)
        with open(report) as handle:
            features = json.load(handle).get("features", {})
        if features.get("ridge_edges") != 0 or features.get("lines") != 0 or features.get("patches") != 1:
            raise Failure("--no-ridges ignored by the remesher: %r" % features)
        return "ridges %d, lines %d, patches %d" % (features["ridge_edges"], features["lines"],
                                                  features["patches"])

    def recovery_modes(self):
        """Every --recovery mode remeshes the cube; the report names the mode and
        has a distance section, and a cube stays a cube (flat faces stay flat,
        straight ridges straight, corners fixed): distance to the input ~ 0."""
        figures = []
        for mode in ("none", "closest-point", "quadratic", "cubic"):
            output = self.path("out_recovery_%s.vtp" % mode)
            report = self.path("report_recovery_%s.json" % mode)
            result = self.tool.run(self.valid_vtp(), output, "--relative-edge-length", "0.1",
                                   "--recovery", mode, "--report", report)
            require_no_crash(result)
            if result.returncode != 0:
                raise Failure("--recovery %s failed: %s" % (mode, result.describe()))
            require_valid_output(output)
            with open(report) as handle:
                document = json.load(handle)
            if document.get("recovery", {}).get("mode") != mode:
                raise Failure("report recovery.mode is %r, not %r" % (document.get("recovery"), mode))
            distance = document.get("distance", {})
            for key in ("max_out_to_in", "mean_out_to_in", "max_in_to_out", "mean_in_to_out",
                        "max_out_to_in_relative", "max_in_to_out_relative", "samples"):
                if key not in distance:
                    raise Failure("report has no distance.%s" % key)
            if distance["samples"] <= 0:
                raise Failure("distance.samples is %r" % distance["samples"])
            worst = max(distance["max_out_to_in_relative"], distance["max_in_to_out_relative"])
            if worst > 1e-6:
                raise Failure("--recovery %s moves a cube off itself: distance/h %.3g" % (mode, worst))
            figures.append("%s %.1e" % (mode, worst))
        return "distance/h: " + ", ".join(figures)

    def missing_region_array(self):
        message = error_message(self.tool.run(self.valid_vtp(), self.path("out.vtp"), "--features-only",
                                              "--region-array", "NoSuchArray"))
        if "NoSuchArray" not in message:
            raise Failure("message does not name the array: %r" % message)
        return message

    def refused(self, *args):
        """A clean exit-1 refusal; ``{IN}`` is a valid input, ``{WORK}`` the scratch folder."""
        args = [a.replace("{IN}", self.valid_vtp()).replace("{WORK}", self.work) for a in args]
        return error_message(self.tool.run(*args))

    def sample_data(self):
        """Data/bracket.stl: closed, 9 patches (see Data/README.md)."""
        path = os.path.join(os.path.abspath(self.args.data), "bracket.stl")
        if not os.path.isfile(path):
            raise Skip("%s not found" % path)
        report = self.path("report_bracket.json")
        output = self.path("out_bracket.vtp")
        require_success(self.tool.run(path, output, "--features-only", "--report", report))
        require_valid_output(output)
        counts = read_report(report)["features"]
        expected = {"patches": 9, "closed_lines": 2, "boundary_edges": 0, "non_manifold_edges": 0}
        wrong = {k: counts.get(k) for k, v in expected.items() if counts.get(k) != v}
        if wrong:
            raise Failure("bracket feature counts %s, expected %s" % (wrong, expected))
        return "%d ridge edges, %d lines, %d corners, %d patches" % (
            counts["ridge_edges"], counts["lines"], counts["corners"], counts["patches"])

    # -- shared data -------------------------------------------------------------

    def defect_file(self, relative):
        return self.accepted_or_refused(self.need_shared(relative), prefix="out_defect_")

    def multi_solid_stl(self):
        relative = self.find_multi_solid_stl()
        path = self.need_shared(relative)
        report = self.path("report_solids.json")
        output = self.path("out_solids.vtp")
        require_success(self.tool.run(path, output, "--features-only", "--region-array", "STLSolidLabeling",
                                      "--report", report))
        require_valid_output(output)
        features = read_report(report)["features"]
        if not features.get("region_edges", 0) > 0:
            raise Failure("features.region_edges = %r, expected > 0" % features.get("region_edges"))
        return "%s: %d region edges, %d patches" % (relative, features["region_edges"], features["patches"])

    def find_multi_solid_stl(self):
        """defects/heatedDuct_openfoam.stl, else the first ASCII STL with >= 2 solids."""
        preferred = os.path.join("defects", "heatedDuct_openfoam.stl")
        if not self.shared or os.path.isfile(os.path.join(self.shared, preferred)):
            return preferred
        for folder, _, files in sorted(os.walk(self.shared)):
            for name in sorted(files):
                if not name.lower().endswith(".stl"):
                    continue
                with open(os.path.join(folder, name), "rb") as handle:
                    text = handle.read(1 << 20)
                if text[:5].lower() == b"solid" and len(re.findall(rb"(?m)^\s*solid\b", text)) >= 2:
                    return os.path.relpath(os.path.join(folder, name), self.shared)
        raise Skip("no multi-solid ASCII STL in %s" % self.shared)

    def threads_identical(self):
        path = self.need_shared(os.path.join("cad", "fandisk.obj"))
        runs = {}
        for threads in (1, 2):
            report, output = self.path("report_threads%d.json" % threads), self.path("out_threads%d.vtp" % threads)
            require_success(self.tool.run(path, output, "--features-only", "--threads", threads, "--report", report))
            data = require_valid_output(output)
            runs[threads] = (read_report(report), data)
        (report1, data1), (report2, data2) = runs[1], runs[2]
        for section in ("input", "features"):
            first = {k: v for k, v in report1[section].items() if k != "file"}
            second = {k: v for k, v in report2[section].items() if k != "file"}
            if first != second:
                diff = {k: (first.get(k), second.get(k)) for k in set(first) | set(second)
                        if first.get(k) != second.get(k)}
                raise Failure("report.%s differs between 1 and 2 threads: %s" % (section, diff))
        for name, attributes in (("PatchId", "cell"), ("Corner", "point")):
            get = (lambda d: d.GetCellData()) if attributes == "cell" else (lambda d: d.GetPointData())
            a1, a2 = get(data1).GetArray(name), get(data2).GetArray(name)
            if a1 is None or a2 is None:
                raise Failure("%s %s array missing" % (attributes, name))
            if not (vtk_to_numpy(a1) == vtk_to_numpy(a2)).all() or a1.GetNumberOfTuples() != a2.GetNumberOfTuples():
                raise Failure("%s array differs between 1 and 2 threads" % name)
        return "%d patches, identical" % report1["features"]["patches"]

    # -- registration ------------------------------------------------------------

    def register(self):
        usage = [
            ("no-arguments", []),
            ("unknown-option", ["{IN}", "{OUT}", "--features-only", "--no-such-option"]),
            ("feature-angle-not-a-number", ["{IN}", "{OUT}", "--features-only", "--feature-angle", "abc"]),
            ("feature-angle-out-of-range", ["{IN}", "{OUT}", "--features-only", "--feature-angle", "200"]),
            ("edge-length-negative", ["{IN}", "{OUT}", "--edge-length", "-1"]),
            ("recovery-unknown", ["{IN}", "{OUT}", "--recovery", "bogus"]),
            ("stretch-direction-zero", ["{IN}", "{OUT}", "--stretch", "2", "--stretch-direction", "0,0,0"]),
            ("stretch-direction-two-numbers", ["{IN}", "{OUT}", "--stretch-direction", "1,0"]),
            ("min-edge-length-above-max", ["{IN}", "{OUT}", "--min-edge-length", "0.2",
                                           "--max-edge-length", "0.1"]),
            ("threads-zero", ["{IN}", "{OUT}", "--features-only", "--threads", "0"]),
            ("input-extension-xyz", [self.path("cube.xyz"), "{OUT}", "--features-only"]),
            ("output-extension-xyz", ["{IN}", self.path("out.xyz"), "--features-only"]),
            ("lines-not-polydata-format", ["{IN}", "{OUT}", "--features-only", "--lines", self.path("lines.stl")]),
            ("option-value-missing", ["{IN}", "{OUT}", "--features-only", "--feature-angle"]),
        ]
        for name, args in usage:
            self.case("usage.%s" % name, self.bad_usage, *args)
        self.case("usage.help", self.help)

        for name, suffix in FORMATS:
            self.case("format.%s.valid" % name, self.format_valid, name, suffix)
            self.case("format.%s.missing" % name, self.format_missing, name, suffix)
            self.case("format.%s.empty" % name, self.format_empty, name, suffix)
            self.case("format.%s.truncated" % name, self.format_truncated, name, suffix)
            self.case("format.%s.garbage" % name, self.format_garbage, name, suffix)
            self.case("format.%s.header-garbage" % name, self.format_header_garbage, name, suffix)
        for suffix in (".vtp", ".vtk", ".stl", ".ply", ".obj"):
            self.case("output%s" % suffix, self.output_format, suffix)
        for suffix in (".vtp", ".vtk"):
            self.case("lines-output%s" % suffix, self.lines_output, suffix)

        self.case("contents.nan-points.vtk-ascii", self.nan_points, write_nan_vtk, ".vtk", 2)
        self.case("contents.nan-points.obj", self.nan_points, write_nan_obj, ".obj", 2)
        self.case("contents.nan-points.vtp", self.nan_points, write_nan_vtp, ".vtp", 2)
        self.case("contents.bad-point-ids.obj", self.bad_point_ids, write_bad_ids_obj, ".obj")
        self.case("contents.bad-point-ids.ply", self.bad_point_ids, write_bad_ids_ply, ".ply")
        self.case("contents.bad-point-ids.vtk", self.bad_point_ids, write_bad_ids_vtk, ".vtk")
        self.case("contents.negative-point-ids.vtk", self.bad_point_ids, write_negative_ids_vtk, ".vtk")
        self.case("contents.bad-point-ids.vtp", self.bad_point_ids, write_bad_ids_vtp, ".vtp")
        self.case("contents.lines-only", self.no_polygons, write_lines_only, "lines_only")
        self.case("contents.vertices-only", self.no_polygons, write_vertices_only, "vertices_only")

        self.case("options.remesh", self.remesh)
        self.case("options.recovery-modes", self.recovery_modes)
        self.case("options.remesh-preparation", self.remesh_preparation_options)
        self.case("options.edge-length-bounds", self.edge_length_bounds)
        self.case("options.stretch", self.stretch)
        self.case("options.region-array-missing", self.missing_region_array)
        refusals = [
            ("output-folder-missing", ["{IN}", "{WORK}/no/such/folder/out.vtp", "--features-only"]),
            ("lines-folder-missing", ["{IN}", "{WORK}/out.vtp", "--features-only", "--lines",
                                      "{WORK}/no/such/folder/lines.vtp"]),
            ("report-folder-missing", ["{IN}", "{WORK}/out.vtp", "--features-only", "--report",
                                       "{WORK}/no/such/folder/report.json"]),
            ("feature-edges-missing", ["{IN}", "{WORK}/out.vtp", "--features-only", "--feature-edges",
                                       "{WORK}/no_such_edges.vtp"]),
            ("feature-edges-without-lines", ["{IN}", "{WORK}/out.vtp", "--features-only", "--feature-edges", "{IN}"]),
            ("input-is-a-folder", ["{WORK}/folder.vtp", "{WORK}/out.vtp", "--features-only"]),
        ]
        os.makedirs(self.path("folder.vtp"), exist_ok=True)
        for name, args in refusals:
            self.case("options.%s" % name, self.refused, *args)
        self.case("data.bracket", self.sample_data)

        defects = os.path.join(self.shared, "defects") if self.shared else None
        if defects and os.path.isdir(defects):
            for name in sorted(os.listdir(defects)):
                if os.path.isfile(os.path.join(defects, name)):
                    self.case("shared.defects.%s" % name, self.defect_file, os.path.join("defects", name))
        else:
            print("note: shared defects skipped: %s/defects does not exist" % self.args.shared_data)
        self.case("shared.multi-solid-region-array", self.multi_solid_stl)
        self.case("shared.threads-identical", self.threads_identical)

    def run(self):
        self.register()
        pattern = re.compile(self.args.k) if self.args.k else None
        passed = failed = skipped = 0
        start = time.monotonic()
        for name, function, args in self.cases:
            if pattern and not pattern.search(name):
                continue
            case_start = time.monotonic()
            try:
                detail = function(*args)
            except Skip as skip:
                skipped += 1
                print("SKIP  %s: %s" % (name, skip))
                continue
            except Failure as failure:
                failed += 1
                print("FAIL  %s: %s" % (name, failure))
                continue
            except Exception:  # a bug in the test or the environment: count it, keep going
                failed += 1
                print("FAIL  %s: test error\n%s" % (name, traceback.format_exc()))
                continue
            passed += 1
            line = "PASS  %s (%.2f s)" % (name, time.monotonic() - case_start)
            if detail and (self.args.verbose or name.startswith(("shared.", "data.", "contents."))
                           or name.endswith(("truncated", "header-garbage"))):
                line += ": " + detail
            print(line)
        print("%d skipped, %.1f s" % (skipped, time.monotonic() - start))
        print("%d passed, %d failed" % (passed, failed))
        return 1 if failed else 0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tool", required=True, help="path of the surface-remesh executable")
    parser.add_argument("--data", required=True, help="the project's Data/ folder")
    parser.add_argument("--shared-data", default=None, help="shared test surfaces (cases skipped when absent)")
    parser.add_argument("--work", required=True, help="scratch folder (created; files in it are overwritten)")
    parser.add_argument("-k", default=None, metavar="REGEX", help="run only cases whose name matches")
    parser.add_argument("-v", "--verbose", action="store_true", help="print the detail of every passing case")
    parser.add_argument("--tolerate-vtk-log", action="store_true",
                        help="diagnosis aid: ignore VTK's own colour-coded log lines on stderr (not for CI)")
    args = parser.parse_args(argv)
    global TOLERATE_VTK_LOG
    TOLERATE_VTK_LOG = args.tolerate_vtk_log
    if not os.access(args.tool, os.X_OK):
        print("error: --tool %s is not an executable" % args.tool)
        print("0 passed, 1 failed")
        return 1
    sys.stdout.reconfigure(line_buffering=True)
    return Suite(args).run()


if __name__ == "__main__":
    sys.exit(main())
