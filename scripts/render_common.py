# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""What the picture scripts share: a smooth-shaded panel per mesh, the
display check and the PNG writer.

Needs an OpenGL context: Debian's VTK 9.1 has only the X render window, so
without a display run the scripts under xvfb-run (package xvfb).
"""

import os
import sys

import vtkmodules.vtkRenderingFreeType  # noqa: F401  (text)
import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (the render window factory)
from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import (
    vtkActor, vtkPolyDataMapper, vtkRenderer, vtkRenderWindow, vtkTextActor, vtkWindowToImageFilter)


def has_display(script):
    """False (and says how to run `script`) when there is no X display."""
    if os.environ.get("DISPLAY"):
        return True
    # Debian's VTK 9.1 renders through X only (no EGL / OSMesa window).
    print("%s: no DISPLAY; run it as xvfb-run -a /usr/bin/python3 %s" % (os.path.basename(script), script),
          file=sys.stderr)
    return False


def window_of(width, height):
    window = vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.SetMultiSamples(8)
    return window


def panel(window, mesh, viewport, label, position=(0.0, -3.2, 2.2), zoom=1.5, edges=False):
    """`mesh` smooth-shaded (point normals, no splitting) in `viewport` of
    `window`, seen from `position` towards the origin, with `label`; with
    `edges`, its triangle edges drawn over it."""
    normals = vtkPolyDataNormals()
    normals.SetInputData(mesh)
    normals.SplittingOff()
    normals.ComputePointNormalsOn()
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(normals.GetOutputPort())
    mapper.ScalarVisibilityOff()
    actor = vtkActor()
    actor.SetMapper(mapper)
    prop = actor.GetProperty()
    prop.SetInterpolationToGouraud()
    prop.SetColor(0.85, 0.78, 0.62)
    prop.SetSpecular(0.6)
    prop.SetSpecularPower(40.0)
    if edges:
        prop.EdgeVisibilityOn()
        prop.SetEdgeColor(0.25, 0.22, 0.18)
        prop.SetLineWidth(0.6)
    renderer = vtkRenderer()
    renderer.SetViewport(*viewport)
    renderer.SetBackground(1.0, 1.0, 1.0)
    renderer.AddActor(actor)
    text = vtkTextActor()
    text.SetInput(label)
    text.GetTextProperty().SetFontSize(20)
    text.GetTextProperty().SetColor(0.1, 0.1, 0.1)
    text.SetPosition(12, 12)
    renderer.AddViewProp(text)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*position)
    camera.SetFocalPoint(0.0, 0.0, 0.0)
    camera.SetViewUp(0.0, 0.0, 1.0)
    renderer.ResetCamera()
    camera.Zoom(zoom)
    renderer.ResetCameraClippingRange()
    window.AddRenderer(renderer)
    return renderer


def write_png(window, path):
    """Renders `window` into the PNG file `path` (its folder made)."""
    window.Render()
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.Update()
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()
    print("wrote %s (%d bytes)" % (path, os.path.getsize(path)))
