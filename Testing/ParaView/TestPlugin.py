"""The plugin in pvpython: LoadPlugin by path, both filters on a sphere and the bracket.

Run with the unpacked pvpython, --force-offscreen-rendering, PYTHONPATH unset:
  pvpython --force-offscreen-rendering TestPlugin.py PLUGIN.so BRACKET.stl
"""
import sys

from paraview.simple import (Calculator, LoadPlugin, OpenDataFile, Sphere, Wavelet, servermanager)


def main(plugin, bracket):
    results = []

    def check(condition, what):
        print(("ok   " if condition else "FAIL ") + what)
        results.append(bool(condition))

    # Raises (and so fails the test) when the path is not a loadable plugin.
    LoadPlugin(plugin, ns=globals())
    remesher_type = globals()["DiscreteSurfaceRemesher"]
    features_type = globals()["SurfaceFeatureRecovery"]

    sphere = Sphere(ThetaResolution=40, PhiResolution=20)
    remesher = remesher_type(Input=sphere)
    check(remesher.TargetEdgeLength == 0 and remesher.RelativeEdgeLength == 0.02,
          "remesher defaults: TargetEdgeLength 0, RelativeEdgeLength 0.02")
    remesher.TargetEdgeLength = 0.08
    remesher.UpdatePipeline()
    mesh = servermanager.Fetch(remesher)
    check(500 < mesh.GetNumberOfCells() < 2500,
          "sphere remeshed: %d cells" % mesh.GetNumberOfCells())
    check(mesh.GetCellData().GetArray("PatchId") is not None, "sphere remeshed: PatchId")
    quality = mesh.GetFieldData().GetArray("MeanQuality").GetValue(0)
    check(quality > 0.9, "sphere remeshed: MeanQuality %.3f" % quality)

    # Adaptive Size reaches the filter: 5 degrees per edge refines the sphere.
    check(remesher.AdaptiveSize == 0 and remesher.CurvatureAngle == 20.0,
          "remesher defaults: AdaptiveSize off, CurvatureAngle 20")
    uniform = mesh.GetNumberOfCells()
    remesher.AdaptiveSize = 1
    remesher.CurvatureAngle = 5.0
    remesher.UpdatePipeline()
    mesh = servermanager.Fetch(remesher)
    adaptive = mesh.GetFieldData().GetArray("SizeAdaptive").GetValue(0)
    check(adaptive == 1 and mesh.GetNumberOfCells() > 2 * uniform,
          "sphere remeshed with Adaptive Size: %d cells against %d" % (mesh.GetNumberOfCells(), uniform))

    # Chord Error reaches the filter: at h = 0.3 the sphere's (radius 0.5)
    # triangles would leave it by about h^2 / 3 = 0.1 h, more than 0.05 h.
    check(remesher.ChordError == 0.0, "remesher defaults: ChordError 0")
    remesher.AdaptiveSize = 0
    remesher.TargetEdgeLength = 0.3
    remesher.UpdatePipeline()
    coarse = servermanager.Fetch(remesher).GetNumberOfCells()
    remesher.ChordError = 0.05
    remesher.UpdatePipeline()
    mesh = servermanager.Fetch(remesher)
    chord = mesh.GetFieldData().GetArray("SizeChordError").GetValue(0)
    check(chord == 0.05 and mesh.GetNumberOfCells() > coarse,
          "sphere remeshed with Chord Error 0.05: %d cells against %d" % (mesh.GetNumberOfCells(), coarse))

    def check_refined(proxy, at_least, what):
        """The proxy's mesh has more than `at_least` cells and sources in its sizes."""
        proxy.UpdatePipeline()
        mesh = servermanager.Fetch(proxy)
        sources = mesh.GetFieldData().GetArray("SizeDataSources").GetValue(0)
        check(sources > 0 and mesh.GetNumberOfCells() > at_least,
              "sphere remeshed with %s: %d cells against %d, %d sources"
              % (what, mesh.GetNumberOfCells(), coarse, sources))

    # Size Array reaches the filter: a point array asking for 0.05-0.15
    # (below the target 0.3) refines the sphere where it asks.
    sized = Calculator(Input=sphere, ResultArrayName="Size", Function="0.1+0.1*coordsX")
    by_data = remesher_type(Input=sized, TargetEdgeLength=0.3)
    check(by_data.SizeArray == "", "remesher defaults: Size Array empty")
    by_data.SizeArray = "Size"
    check_refined(by_data, 2 * coarse, "Size Array")

    # Background Mesh reaches the filter: the same sizes from an image
    # round the sphere (its Size point array).
    image = Calculator(Input=Wavelet(WholeExtent=[-6, 6, -6, 6, -6, 6]),
                       ResultArrayName="Size", Function="0.1+0.01*coordsX")
    by_background = remesher_type(Input=sphere, TargetEdgeLength=0.3, BackgroundMesh=image)
    check(by_background.BackgroundArray == "", "remesher defaults: Background Array empty")
    by_background.BackgroundArray = "Size"
    check_refined(by_background, 2 * coarse, "a Background Mesh")

    # Size Sources reach the filter: 0.05 within 0.2 of a point on the sphere.
    by_source = remesher_type(Input=sphere, TargetEdgeLength=0.3)
    check(len(by_source.SizeSources) == 0, "remesher defaults: no Size Sources")
    by_source.SizeSources = [0.5, 0.0, 0.0, 0.2, 0.05]
    check_refined(by_source, coarse, "a Size Source")

    reader = OpenDataFile(bracket)
    features = features_type(Input=reader)
    features.UpdatePipeline()
    surface = servermanager.Fetch(features, idx=0)
    lines = servermanager.Fetch(features, idx=1)
    check(surface.GetNumberOfCells() == 180, "bracket features: 180 triangles")
    check(surface.GetCellData().GetArray("PatchId") is not None, "bracket features: PatchId")
    patches = surface.GetFieldData().GetArray("NumberOfPatches").GetValue(0)
    check(patches == 9, "bracket features: %d patches" % patches)
    check(lines.GetNumberOfCells() == 20, "bracket features: %d lines" % lines.GetNumberOfCells())

    bracket_mesh = remesher_type(Input=reader, FeatureAngle=30.0)
    bracket_mesh.UpdatePipeline()
    mesh = servermanager.Fetch(bracket_mesh)
    mesh_lines = servermanager.Fetch(bracket_mesh, idx=1)
    check(mesh_lines.GetNumberOfLines() == mesh.GetFieldData().GetArray("NumberOfMeshLines").GetValue(0) > 0
          and mesh_lines.GetNumberOfPoints() == mesh.GetNumberOfPoints(),
          "bracket remeshed: %d lines on the mesh's points" % mesh_lines.GetNumberOfLines())
    h = mesh.GetFieldData().GetArray("TargetEdgeLength").GetValue(0)
    diagonal = (60.0 ** 2 + 40.0 ** 2 + 50.0 ** 2) ** 0.5
    check(abs(h - 0.02 * diagonal) < 1e-3, "bracket remeshed: edge length %g = 0.02 x diagonal" % h)
    check(4000 < mesh.GetNumberOfCells() < 15000,
          "bracket remeshed: %d cells" % mesh.GetNumberOfCells())
    check(mesh.GetCellData().GetArray("PatchId") is not None, "bracket remeshed: PatchId")
    quality = mesh.GetFieldData().GetArray("MeanQuality").GetValue(0)
    check(quality > 0.9, "bracket remeshed: MeanQuality %.3f" % quality)

    failed = results.count(False)
    print("%d passed, %d failed" % (len(results) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
