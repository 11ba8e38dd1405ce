"""The wrapped filter in an ordinary VTK pipeline (Debian's python3 and VTK)."""
import sys

from vtkmodules.vtkFiltersSources import vtkCubeSource, vtkSphereSource
from vtkmodules.vtkFiltersCore import vtkTriangleFilter

import discrete_surface_remesher as dsr


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


def main():
    failures = []

    def check(condition, what):
        print(("ok   " if condition else "FAIL ") + what)
        if not condition:
            failures.append(what)

    cube = vtkCubeSource()
    recovery = dsr.vtkSurfaceFeatureRecovery()
    recovery.SetInputConnection(cube.GetOutputPort())
    recovery.SetFeatureAngle(30.0)
    recovery.Update()
    surface = recovery.GetOutput(0)
    lines = recovery.GetOutput(1)
    check(field(surface, "NumberOfLines") == 12, "cube: 12 lines")
    check(field(surface, "NumberOfCorners") == 8, "cube: 8 corners")
    check(field(surface, "NumberOfPatches") == 6, "cube: 6 patches")
    check(surface.GetCellData().GetArray("PatchId") is not None, "cube: PatchId array")
    check(lines.GetNumberOfLines() == 12, "cube: 12 polylines on output 1")

    sphere = vtkSphereSource()
    sphere.SetThetaResolution(40)
    sphere.SetPhiResolution(20)
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(sphere.GetOutputPort())
    recovery.SetInputConnection(triangles.GetOutputPort())
    recovery.Update()
    check(field(recovery.GetOutput(), "NumberOfPatches") == 1, "sphere: one patch")
    check(field(recovery.GetOutput(), "NumberOfLines") == 0, "sphere: no line")
    check(recovery.GetOutput().GetNumberOfPolys() == triangles.GetOutput().GetNumberOfPolys(),
          "sphere: every triangle kept")

    remesher = dsr.vtkDiscreteSurfaceRemesher()
    remesher.SetInputConnection(triangles.GetOutputPort())
    remesher.SetRelativeEdgeLength(0.08)
    remesher.Update()
    mesh = remesher.GetOutput()
    check(mesh.GetNumberOfPolys() > 100, "sphere remeshed: %d triangles" % mesh.GetNumberOfPolys())
    check(field(mesh, "MeanQuality") > 0.9, "sphere remeshed: mean quality > 0.9")
    edges = {}
    for c in range(mesh.GetNumberOfCells()):
        ids = mesh.GetCell(c).GetPointIds()
        for k in range(3):
            a, b = ids.GetId(k), ids.GetId((k + 1) % 3)
            edges[(a, b)] = edges.get((a, b), 0) + 1
    closed = all(edges.get((b, a), 0) == 1 and n == 1 for (a, b), n in edges.items())
    check(closed, "sphere remeshed: closed and consistently oriented")
    check(remesher.GetNumberOfOutputPorts() == 2 and remesher.GetOutput(1).GetNumberOfLines() == 0,
          "sphere remeshed: a lines output, with no line")

    # The recovery modes are wrapped as constants; cubic moves the points.
    remesher.SetRecoveryModeToCubic()
    check(remesher.GetRecoveryMode() == dsr.vtkDiscreteSurfaceRemesher.RECOVERY_CUBIC,
          "recovery mode cubic set")
    remesher.Update()
    check(field(remesher.GetOutput(), "RecoveryMovedPoints") > 0, "cubic recovery moved points")

    # Adaptive size: 5 degrees per edge asks for less than h on this sphere.
    uniform = remesher.GetOutput().GetNumberOfPolys()
    remesher.SetRecoveryModeToNone()
    remesher.AdaptiveSizeOn()
    remesher.SetCurvatureAngle(5.0)
    remesher.Update()
    adaptive = remesher.GetOutput()
    check(field(adaptive, "SizeAdaptive") == 1 and field(adaptive, "SizeCurvatureSources") > 0,
          "adaptive size on, from the curvature")
    check(adaptive.GetNumberOfPolys() > 2 * uniform,
          "adaptive size: %d triangles against %d" % (adaptive.GetNumberOfPolys(), uniform))

    # Stretching through the wrapping: the sphere stretched 3 times along z
    # has its triangles longer along z, against across, than without (the
    # vector property takes three numbers). Measured: 1.18 against 0.73, less
    # than 3 times as the poles, whose tangent planes are across z, keep theirs.
    def extent_ratio(mesh):
        along, across = [], []
        for c in range(mesh.GetNumberOfCells()):
            ids = mesh.GetCell(c).GetPointIds()
            xyz = [mesh.GetPoint(ids.GetId(k)) for k in range(3)]
            zs = [x[2] for x in xyz]
            along.append(max(zs) - min(zs))
            across.append(max(((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5
                              for a in xyz for b in xyz))
        return sum(along) / sum(across)

    remesher.AdaptiveSizeOff()
    remesher.Update()
    isotropic = extent_ratio(remesher.GetOutput())
    remesher.SetStretchFactor(3.0)
    remesher.SetStretchDirection(0.0, 0.0, 1.0)
    check(remesher.GetStretchDirection() == (0.0, 0.0, 1.0), "stretch direction set")
    remesher.Update()
    stretched = extent_ratio(remesher.GetOutput())
    check(field(remesher.GetOutput(), "StretchFactor") == 3.0 and stretched > 1.4 * isotropic,
          "stretched 3 along z: extent along / across %.2f against %.2f" % (stretched, isotropic))

    passed = 18 - len(failures)
    print(f"{passed} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
