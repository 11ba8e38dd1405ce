"""Renders doc/bracket-before-after.png for the README with the ParaView plugin.

Left: Data/bracket.stl as read (180 triangles), right: remeshed with the
default parameters; both coloured by PatchId (the same patch ids, so the same
colours), triangle edges drawn.

  python3 scripts/render_readme_picture.py [OUTPUT.png]

needs scripts/setup.sh to have run (build-pv/ and .deps/python3-paraview) and
xvfb-run (Debian's ParaView renders through X, also offscreen): run by plain
python3, the script starts itself again as
  xvfb-run -a .deps/python3-paraview/usr/bin/pvpython scripts/render_readme_picture.py
with PYTHONPATH unset.
"""
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PVPYTHON = os.path.join(ROOT, ".deps", "python3-paraview", "usr", "bin", "pvpython")
PLUGIN = os.path.join(ROOT, "build-pv", "lib", "paraview-5.11", "plugins",
                      "DiscreteSurfaceRemesherPlugin", "DiscreteSurfaceRemesherPlugin.so")
BRACKET = os.path.join(ROOT, "Data", "bracket.stl")
DEFAULT_OUTPUT = os.path.join(ROOT, "doc", "bracket-before-after.png")

# One colour per patch (the bracket has 9), light enough for black edges.
PATCH_COLOURS = [
    (0.55, 0.83, 0.78), (1.00, 1.00, 0.70), (0.75, 0.73, 0.85), (0.98, 0.50, 0.45),
    (0.50, 0.69, 0.83), (0.99, 0.71, 0.38), (0.70, 0.87, 0.41), (0.99, 0.80, 0.90),
    (0.85, 0.85, 0.85), (0.74, 0.50, 0.74), (0.80, 0.92, 0.77), (1.00, 0.93, 0.44),
]


def relaunch():
    """Runs this script again in the unpacked pvpython under a virtual X server."""
    environment = dict(os.environ)
    environment.pop("PYTHONPATH", None)
    command = ["xvfb-run", "-a", "-s", "-screen 0 1600x1200x24", PVPYTHON, os.path.abspath(__file__)] + sys.argv[1:]
    os.execvpe("xvfb-run", command, environment)


def render(output):
    from paraview import simple as pv

    pv.LoadPlugin(PLUGIN, ns=globals())
    reader = pv.OpenDataFile(BRACKET)
    before = SurfaceFeatureRecovery(Input=reader)  # noqa: F821 (from LoadPlugin)
    remeshed = DiscreteSurfaceRemesher(Input=reader)  # noqa: F821 (from LoadPlugin)
    remeshed.UpdatePipeline()
    after = pv.Transform(Input=remeshed)
    after.Transform.Translate = [75.0, 0.0, 0.0]

    view = pv.CreateRenderView()
    view.ViewSize = [1000, 460]
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0

    patches = pv.GetColorTransferFunction("PatchId")
    patches.InterpretValuesAsCategories = 1
    annotations, colours = [], []
    for patch, colour in enumerate(PATCH_COLOURS):
        annotations += [str(patch), str(patch)]
        colours += list(colour)
    patches.Annotations = annotations
    patches.IndexedColors = colours

    for source in (before, after):
        display = pv.Show(source, view)
        display.SetRepresentationType("Surface With Edges")
        display.Ambient = 0.25
        display.Diffuse = 0.8
        display.EdgeColor = [0.2, 0.2, 0.2]
        pv.ColorBy(display, ("CELLS", "PatchId"))
        display.LookupTable = patches
        display.SetScalarBarVisibility(view, False)

    triangles_before = before.GetDataInformation().GetNumberOfCells()
    triangles_after = remeshed.GetDataInformation().GetNumberOfCells()
    field = pv.servermanager.Fetch(remeshed).GetFieldData()
    label = pv.Text(Text="input: %d triangles, %d patches              remeshed: %d triangles, "
                    "mean quality %.2f" % (triangles_before,
                                           field.GetArray("NumberOfPatches").GetValue(0),
                                           triangles_after,
                                           field.GetArray("MeanQuality").GetValue(0)))
    label_display = pv.Show(label, view)
    label_display.Color = [0.0, 0.0, 0.0]
    label_display.FontSize = 14
    label_display.WindowLocation = "Upper Center"

    pv.Render(view)  # the first render resets the camera: place it afterwards
    view.CameraPosition = [100.0, -150.0, 110.0]
    view.CameraFocalPoint = [67.0, 20.0, 22.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    view.CameraViewAngle = 20.0  # ResetCamera frames a sphere around both: zoom in
    pv.Render(view)
    os.makedirs(os.path.dirname(os.path.abspath(output)), exist_ok=True)
    pv.SaveScreenshot(output, view, ImageResolution=[1000, 460], CompressionLevel="9")
    print("wrote %s (%d bytes)" % (output, os.path.getsize(output)), flush=True)
    # Leave without ParaView's finalisation, which opens a second X window and
    # dies with GLXBadContext under Xvfb after the picture is written.
    os._exit(0)


def main():
    if len(sys.argv) > 2 or (len(sys.argv) == 2 and sys.argv[1].startswith("-")):
        print(__doc__)
        return 0 if sys.argv[1:] in (["-h"], ["--help"]) else 2
    output = sys.argv[1] if len(sys.argv) > 1 else DEFAULT_OUTPUT
    try:
        import paraview.simple  # noqa: F401
    except ImportError:
        relaunch()
    render(output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
