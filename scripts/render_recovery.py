#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Picture of the surface recovery: a coarse torus remeshed without and with it.

    xvfb-run -a /usr/bin/python3 scripts/render_recovery.py [--out doc/recovery_torus.png]
        [--resolution N] [--factor F] [--size WxH]

The input is a vtkParametricTorus (ring 1, tube 0.25) of N x max(6, N/3)
quads (default 24: facets at 15 and 45 degrees); it is remeshed with
h = (2 pi / N) / F (default F = 4) and --feature-angle 60, once with
RECOVERY_NONE and once with RECOVERY_CUBIC, and the two results are drawn
side by side, smooth-shaded (point normals from vtkPolyDataNormals, no
splitting), with the largest distance of their points to the exact torus.
The wrapped module is taken from build/lib/python3/dist-packages when it is
not on PYTHONPATH.

Needs an OpenGL context: Debian's VTK 9.1 has only the X render window, so
without a display run it under xvfb-run (package xvfb); it says so and exits
1 when no window can be made.
"""

import argparse
import math
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "build", "lib", "python3", "dist-packages"))
sys.path.insert(0, os.path.join(REPO, "bench"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import discrete_surface_remesher as dsr  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from recovery_convergence import Torus, torus_input  # noqa: E402  (the same inputs as the benchmark)
from render_common import has_display, panel, window_of, write_png  # noqa: E402


def remesh(surface, h, mode):
    remesher = dsr.vtkDiscreteSurfaceRemesher()
    remesher.SetInputData(surface)
    remesher.SetTargetEdgeLength(h)
    remesher.SetFeatureAngle(60.0)
    remesher.SetRecoveryMode(mode)
    remesher.SetOutputPointsPrecision(1)  # double
    remesher.Update()
    return remesher.GetOutput()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default=os.path.join(REPO, "doc", "recovery_torus.png"))
    parser.add_argument("--resolution", type=int, default=24)
    parser.add_argument("--factor", type=float, default=4.0)
    parser.add_argument("--size", default="1200x520")
    args = parser.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))
    if not has_display(sys.argv[0]):
        return 1
    surface = torus_input(args.resolution)
    exact = Torus(1.0, 0.25)
    h = 2.0 * math.pi / args.resolution / args.factor
    meshes = [(remesh(surface, h, mode), name) for mode, name in
              ((dsr.vtkDiscreteSurfaceRemesher.RECOVERY_NONE, "none"),
               (dsr.vtkDiscreteSurfaceRemesher.RECOVERY_CUBIC, "cubic"))]
    window = window_of(width, height)
    for index, (mesh, name) in enumerate(meshes):
        distance = exact.distance(vtk_to_numpy(mesh.GetPoints().GetData()).astype(float)).max()
        label = "recovery %s: max distance to the torus %.2g\n%d triangles, h = %.3g" % (
            name, distance, mesh.GetNumberOfPolys(), h)
        panel(window, mesh, (0.5 * index, 0.0, 0.5 * (index + 1), 1.0), label)
        print(label.replace("\n", ", "))
    write_png(window, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
