#!/usr/bin/python3
# SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
# SPDX-License-Identifier: BSD-3-Clause
"""Surfaces the remesher was never tuned on, made with VTK's own sources.

    /usr/bin/python3 bench/make_unseen_surfaces.py OUT_DIR
    /usr/bin/python3 bench/remesh_sweep.py --data OUT_DIR --json unseen.json
    /usr/bin/python3 bench/sweep_table.py unseen.json [--criteria]

Writes about two dozen .vtp files into OUT_DIR (never into the project):
parametric surfaces (open, self-intersecting, non-orientable), implicit
surfaces by marching cubes (high genus, open at a box), superquadrics with
nearly sharp rounded edges, an arrow (a cone tip), Platonic solids, a noisy
sphere (facet ridges everywhere), a plate thinner than the mesh size, two
cubes on one edge (non-manifold), a fan-capped cylinder full of slivers, a
needle-shaped ellipsoid, a tube along a helix, and a cube at 1e6 offset and
1e-6 scale (precision). The sweep judges them as it judges the shared data:
a valid mesh or a clear message (a non-orientable input must give the
latter). Deterministic: fixed seeds, no time-dependent input.
"""
import math
import os
import sys

import vtkmodules.vtkCommonComputationalGeometry as ccg
import vtkmodules.vtkCommonCore as cc
import vtkmodules.vtkCommonDataModel as cdm
import vtkmodules.vtkCommonTransforms as ct
import vtkmodules.vtkFiltersCore as fc
import vtkmodules.vtkFiltersGeneral as fg
import vtkmodules.vtkFiltersModeling as fm
import vtkmodules.vtkFiltersSources as fs
import vtkmodules.vtkImagingHybrid as ih
import vtkmodules.vtkIOXML as ioxml


def run(algorithm):
    algorithm.Update()
    return algorithm.GetOutput()


def triangles(data):
    """Triangles only, duplicate points merged (as a file from a mesher)."""
    tri = fc.vtkTriangleFilter()
    tri.SetInputData(data)
    clean = fc.vtkCleanPolyData()
    clean.SetInputConnection(tri.GetOutputPort())
    clean.SetTolerance(0.0)
    return run(clean)


def parametric(function, u=64, v=64):
    source = fs.vtkParametricFunctionSource()
    source.SetParametricFunction(function)
    source.SetUResolution(u)
    source.SetVResolution(v)
    source.GenerateTextureCoordinatesOff()
    return triangles(run(source))


def superquadric(toroidal, theta_roundness, phi_roundness, thickness=0.3):
    source = fs.vtkSuperquadricSource()
    source.SetToroidal(toroidal)
    source.SetThickness(thickness)
    source.SetThetaRoundness(theta_roundness)
    source.SetPhiRoundness(phi_roundness)
    source.SetThetaResolution(64)
    source.SetPhiResolution(64)
    return triangles(run(source))


def implicit_surface(function, bounds, samples=48, value=0.0):
    sample = ih.vtkSampleFunction()
    sample.SetImplicitFunction(function)
    sample.SetModelBounds(*bounds)
    sample.SetSampleDimensions(samples, samples, samples)
    sample.ComputeNormalsOff()
    contour = fc.vtkContourFilter()
    contour.SetInputConnection(sample.GetOutputPort())
    contour.SetValue(0, value)
    contour.ComputeNormalsOff()
    contour.ComputeScalarsOff()
    return triangles(run(contour))


def gyroid(bounds):
    """sin x cos y + sin y cos z + sin z cos x, clipped to a box (open, high genus)."""
    image = cdm.vtkImageData()
    n = 40
    image.SetDimensions(n, n, n)
    spacing = [(bounds[2 * c + 1] - bounds[2 * c]) / (n - 1) for c in range(3)]
    image.SetSpacing(*spacing)
    image.SetOrigin(bounds[0], bounds[2], bounds[4])
    values = cc.vtkDoubleArray()
    values.SetNumberOfTuples(n * n * n)
    for k in range(n):
        z = bounds[4] + k * spacing[2]
        for j in range(n):
            y = bounds[2] + j * spacing[1]
            for i in range(n):
                x = bounds[0] + i * spacing[0]
                g = math.sin(x) * math.cos(y) + math.sin(y) * math.cos(z) + math.sin(z) * math.cos(x)
                values.SetValue(i + n * (j + n * k), g)
    image.GetPointData().SetScalars(values)
    contour = fc.vtkContourFilter()
    contour.SetInputData(image)
    contour.SetValue(0, 0.0)
    contour.ComputeNormalsOff()
    contour.ComputeScalarsOff()
    return triangles(run(contour))


def metaballs():
    """Two overlapping spheres blended (a smooth closed marching-cubes surface)."""
    first, second = cdm.vtkSphere(), cdm.vtkSphere()
    first.SetCenter(-0.45, 0, 0)
    second.SetCenter(0.45, 0, 0)
    first.SetRadius(0.7)
    second.SetRadius(0.55)
    union = cdm.vtkImplicitBoolean()
    union.SetOperationTypeToUnion()
    union.AddFunction(first)
    union.AddFunction(second)
    return implicit_surface(union, (-1.4, 1.2, -0.9, 0.9, -0.9, 0.9), samples=56)


def noisy_sphere():
    sphere = fs.vtkSphereSource()
    sphere.SetThetaResolution(96)
    sphere.SetPhiResolution(48)
    sphere.SetRadius(1.0)
    data = triangles(run(sphere))
    random = cc.vtkMinimalStandardRandomSequence()
    random.SetSeed(7)
    points = data.GetPoints()
    for p in range(points.GetNumberOfPoints()):
        x = points.GetPoint(p)
        r = math.sqrt(sum(c * c for c in x))
        random.Next()
        scale = 1.0 + 0.01 * (random.GetValue() - 0.5)
        points.SetPoint(p, [c / r * scale for c in x])
    return data


def box(x, y, z, center=(0, 0, 0)):
    cube = fs.vtkCubeSource()
    cube.SetOutputPointsPrecision(1)  # double: the far, tiny cube needs it
    cube.SetXLength(x)
    cube.SetYLength(y)
    cube.SetZLength(z)
    cube.SetCenter(*center)
    return triangles(run(cube))


def append(*parts):
    together = fc.vtkAppendPolyData()
    for part in parts:
        together.AddInputData(part)
    return triangles(run(together))


def transformed(data, scales, offset=(0, 0, 0), double=False):
    """`data` scaled per axis, then moved by `offset`; double precision
    points when `double` (else as the input's)."""
    transform = ct.vtkTransform()
    transform.Translate(*offset)
    transform.Scale(*scales)
    apply = fg.vtkTransformPolyDataFilter()
    apply.SetInputData(data)
    apply.SetTransform(transform)
    if double:
        apply.SetOutputPointsPrecision(1)
    return run(apply)


def helix_tube():
    points = cc.vtkPoints()
    line = cdm.vtkCellArray()
    n = 200
    line.InsertNextCell(n)
    for i in range(n):
        t = 4.0 * math.pi * i / (n - 1)
        points.InsertNextPoint(math.cos(t), math.sin(t), 0.15 * t)
        line.InsertCellPoint(i)
    curve = cdm.vtkPolyData()
    curve.SetPoints(points)
    curve.SetLines(line)
    tube = fc.vtkTubeFilter()
    tube.SetInputData(curve)
    tube.SetRadius(0.12)
    tube.SetNumberOfSides(24)
    tube.CappingOn()
    return triangles(run(tube))


def cylinder_with_fan_caps():
    source = fs.vtkCylinderSource()
    source.SetResolution(200)
    source.SetHeight(0.3)
    source.SetRadius(1.0)
    source.CappingOn()
    return triangles(run(source))


def arrow():
    source = fs.vtkArrowSource()
    source.SetTipResolution(48)
    source.SetShaftResolution(48)
    return triangles(run(source))


def platonic(kind):
    source = fs.vtkPlatonicSolidSource()
    source.SetSolidType(kind)
    return triangles(run(source))


def needle():
    sphere = fs.vtkSphereSource()
    sphere.SetThetaResolution(48)
    sphere.SetPhiResolution(96)
    return transformed(triangles(run(sphere)), (1.0, 1.0, 40.0))


def annulus():
    disk = fs.vtkDiskSource()
    disk.SetInnerRadius(0.4)
    disk.SetOuterRadius(1.0)
    disk.SetRadialResolution(6)
    disk.SetCircumferentialResolution(96)
    return triangles(run(disk))


def surfaces():
    """(file name, maker) of every surface."""
    boy = ccg.vtkParametricBoy()
    cross_cap = ccg.vtkParametricCrossCap()
    dini = ccg.vtkParametricDini()
    enneper = ccg.vtkParametricEnneper()
    hills = ccg.vtkParametricRandomHills()
    hills.AllowRandomGenerationOff()
    klein = ccg.vtkParametricKlein()
    spiral = ccg.vtkParametricConicSpiral()
    super_ellipsoid = ccg.vtkParametricSuperEllipsoid()
    super_ellipsoid.SetN1(0.2)
    super_ellipsoid.SetN2(0.2)
    super_toroid = ccg.vtkParametricSuperToroid()
    super_toroid.SetN1(0.3)
    super_toroid.SetN2(3.0)
    return (
        ("parametric_boy.vtp", lambda: parametric(boy)),
        ("parametric_crosscap.vtp", lambda: parametric(cross_cap)),
        ("parametric_dini.vtp", lambda: parametric(dini, 96, 48)),
        ("parametric_enneper.vtp", lambda: parametric(enneper)),
        ("parametric_random_hills.vtp", lambda: parametric(hills, 80, 80)),
        ("parametric_klein.vtp", lambda: parametric(klein)),
        ("parametric_conic_spiral.vtp", lambda: parametric(spiral, 96, 48)),
        ("parametric_super_ellipsoid.vtp", lambda: parametric(super_ellipsoid)),
        ("parametric_super_toroid.vtp", lambda: parametric(super_toroid)),
        ("superquadric_boxy_torus.vtp", lambda: superquadric(True, 0.2, 0.2)),
        ("superquadric_rounded_box.vtp", lambda: superquadric(False, 0.1, 0.1)),
        ("implicit_gyroid_box.vtp", lambda: gyroid((0.1, 6.2, 0.1, 6.2, 0.1, 6.2))),
        ("implicit_metaballs.vtp", metaballs),
        ("noisy_sphere.vtp", noisy_sphere),
        ("arrow.vtp", arrow),
        ("platonic_tetrahedron.vtp", lambda: platonic(0)),
        ("platonic_dodecahedron.vtp", lambda: platonic(4)),
        ("thin_plate.vtp", lambda: box(10.0, 10.0, 0.05)),
        ("two_cubes_on_an_edge.vtp", lambda: append(box(1, 1, 1), box(1, 1, 1, (1, 1, 0)))),
        ("cylinder_fan_caps.vtp", cylinder_with_fan_caps),
        ("needle_ellipsoid.vtp", needle),
        ("helix_tube.vtp", helix_tube),
        ("annulus.vtp", annulus),
        ("cube_far_and_tiny.vtp", lambda: transformed(box(1, 1, 1), (1e-6,) * 3, (1e6,) * 3, double=True)),
    )


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) == 2 else 2
    if argv[1].startswith("-"):
        print("make_unseen_surfaces.py: unknown option %s (the one argument is OUT_DIR)" % argv[1], file=sys.stderr)
        return 2
    out = argv[1]
    os.makedirs(out, exist_ok=True)
    for name, make in surfaces():
        data = make()
        writer = ioxml.vtkXMLPolyDataWriter()
        writer.SetFileName(os.path.join(out, name))
        writer.SetInputData(data)
        writer.SetDataModeToBinary()
        writer.Write()
        print("%-34s %7d triangles" % (name, data.GetNumberOfCells()))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
