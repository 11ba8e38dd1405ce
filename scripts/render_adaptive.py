#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Picture of the adaptive size: a flat ellipsoid remeshed with a uniform
size and with AdaptiveSize.

    xvfb-run -a /usr/bin/python3 scripts/render_adaptive.py [--out doc/adaptive_ellipsoid.png]
        [--relative R] [--size WxH]

The input is a vtkParametricEllipsoid (radii 1, 0.6, 0.12; 96 x 48 quads,
triangulated): flat on top and below, its rim curved tighter than the mesh
size. It is remeshed at h = R x diagonal (default R = 0.03), once with the
uniform size and once with AdaptiveSize (CurvatureAngle 20), and both are
drawn side by side with their edges, with the triangle count and the largest
input-to-output distance (the filter's fidelity figure, relative to h).
The wrapped module is taken from build/lib/python3/dist-packages when it is
not on PYTHONPATH.
"""

import argparse
import os
import sys

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "build", "lib", "python3", "dist-packages"))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import discrete_surface_remesher as dsr  # noqa: E402
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricEllipsoid  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkTriangleFilter  # noqa: E402
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource  # noqa: E402
from render_common import has_display, panel, window_of, write_png  # noqa: E402


def ellipsoid():
    shape = vtkParametricEllipsoid()
    shape.SetXRadius(1.0)
    shape.SetYRadius(0.6)
    shape.SetZRadius(0.12)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(shape)
    source.SetUResolution(96)
    source.SetVResolution(48)
    source.GenerateTextureCoordinatesOff()
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    triangles.Update()
    return triangles.GetOutput()


def remesh(surface, relative, adaptive):
    remesher = dsr.vtkDiscreteSurfaceRemesher()
    remesher.SetInputData(surface)
    remesher.SetRelativeEdgeLength(relative)
    remesher.SetAdaptiveSize(adaptive)
    remesher.Update()
    return remesher.GetOutput()


def field(mesh, name):
    array = mesh.GetFieldData().GetArray(name)
    return array.GetTuple1(0) if array else float("nan")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default=os.path.join(REPO, "doc", "adaptive_ellipsoid.png"))
    parser.add_argument("--relative", type=float, default=0.03)
    parser.add_argument("--size", default="1200x520")
    args = parser.parse_args(argv)
    width, height = (int(v) for v in args.size.lower().split("x"))
    if not has_display(sys.argv[0]):
        return 1
    surface = ellipsoid()
    window = window_of(width, height)
    for index, (adaptive, name) in enumerate(((False, "uniform size"), (True, "AdaptiveSize"))):
        mesh = remesh(surface, args.relative, adaptive)
        label = "%s: %d triangles\nlargest input-to-output distance %.3f h" % (
            name, mesh.GetNumberOfPolys(), field(mesh, "DistanceMaxInToOutRelative"))
        panel(window, mesh, (0.5 * index, 0.0, 0.5 * (index + 1), 1.0), label,
              position=(0.9, -2.2, 1.1), zoom=1.6, edges=True)
        print(label.replace("\n", ", "))
    write_png(window, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
