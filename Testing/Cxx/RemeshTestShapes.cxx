// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "RemeshTestShapes.h"
#include "SurfaceRemeshIO.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkCubeSource.h"
#include "vtkCylinderSource.h"
#include "vtkDelaunay2D.h"
#include "vtkIdList.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkMinimalStandardRandomSequence.h"
#include "vtkNew.h"
#include "vtkParametricDini.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPlaneSource.h"
#include "vtkPoints.h"
#include "vtkSphereSource.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Copy(vtkAlgorithm* source)
{
  source->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(vtkPolyData::SafeDownCast(source->GetOutputDataObject(0)));
  return result;
}

vtkSmartPointer<vtkPolyData> Make(const std::vector<double>& coordinates,
  const std::vector<std::vector<vtkIdType>>& faces)
{
  vtkNew<vtkPoints> points;
  for (std::size_t i = 0; i < coordinates.size(); i += 3)
  {
    points->InsertNextPoint(coordinates[i], coordinates[i + 1], coordinates[i + 2]);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& face : faces)
  {
    polys->InsertNextCell(static_cast<vtkIdType>(face.size()), face.data());
  }
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->SetPoints(points);
  result->SetPolys(polys);
  return result;
}

/// `square` with an integer cell array "Region": 1 on its first face, 0 on
/// the others.
vtkSmartPointer<vtkPolyData> WithRegionOnFirstFace(vtkSmartPointer<vtkPolyData> square)
{
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  for (vtkIdType c = 0; c < square->GetNumberOfCells(); ++c)
  {
    region->InsertNextValue(c == 0 ? 1 : 0);
  }
  square->GetCellData()->AddArray(region);
  return square;
}

/// The flat square [0, 4]^2 in z = 0 round the triangle (apex, lower,
/// upper), counterclockwise, in 8 faces, with "Region" 1 on the triangle.
vtkSmartPointer<vtkPolyData> SquareAroundTriangle(const std::array<double, 2>& apex,
  const std::array<double, 2>& lower,
  const std::array<double, 2>& upper)
{
  // 0-3 the square's corners, 4 the apex, 5 the lower and 6 the upper end.
  return WithRegionOnFirstFace(Make({ 0,
                                      0,
                                      0,
                                      4,
                                      0,
                                      0,
                                      4,
                                      4,
                                      0,
                                      0,
                                      4,
                                      0,
                                      apex[0],
                                      apex[1],
                                      0,
                                      lower[0],
                                      lower[1],
                                      0,
                                      upper[0],
                                      upper[1],
                                      0 },
    { { 4, 5, 6 },
      { 0, 1, 5 },
      { 0, 5, 4 },
      { 1, 2, 6 },
      { 1, 6, 5 },
      { 2, 3, 6 },
      { 3, 4, 6 },
      { 3, 0, 4 } }));
}
}

namespace RemeshTestShapes
{
vtkSmartPointer<vtkPolyData> Cube()
{
  vtkNew<vtkCubeSource> cube;
  return Copy(cube);
}

vtkSmartPointer<vtkPolyData> TriangulatedCube()
{
  return Make({ 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1 },
    { { 0, 2, 1 },
      { 0, 3, 2 },
      { 4, 5, 6 },
      { 4, 6, 7 },
      { 0, 1, 5 },
      { 0, 5, 4 },
      { 1, 2, 6 },
      { 1, 6, 5 },
      { 2, 3, 7 },
      { 2, 7, 6 },
      { 3, 0, 4 },
      { 3, 4, 7 } });
}

vtkSmartPointer<vtkPolyData> CappedCylinder(int resolution)
{
  vtkNew<vtkCylinderSource> cylinder;
  cylinder->SetResolution(resolution);
  cylinder->CappingOn();
  return Copy(cylinder);
}

vtkSmartPointer<vtkPolyData> Sphere(int theta, int phi)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  return Copy(sphere);
}

vtkSmartPointer<vtkPolyData> NoisySphere()
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(48);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(sphere->GetOutputPort());
  vtkNew<vtkCleanPolyData> clean;
  clean->SetInputConnection(triangles->GetOutputPort());
  clean->SetTolerance(0.0);
  auto data = Copy(clean);
  vtkNew<vtkMinimalStandardRandomSequence> random;
  random->SetSeed(7);
  vtkPoints* points = data->GetPoints();
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    double x[3];
    points->GetPoint(p, x);
    const double r = vtkMath::Norm(x);
    random->Next();
    const double scale = 1.0 + 0.01 * (random->GetValue() - 0.5);
    for (double& c : x)
    {
      c = c / r * scale;
    }
    points->SetPoint(p, x);
  }
  return data;
}

vtkSmartPointer<vtkPolyData> Torus()
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.3);
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(torus);
  source->SetUResolution(48);
  source->SetVResolution(16);
  source->GenerateTextureCoordinatesOff();
  return Copy(source);
}

vtkSmartPointer<vtkPolyData> PinchedDini()
{
  vtkNew<vtkParametricDini> dini;
  vtkNew<vtkParametricFunctionSource> source;
  source->SetParametricFunction(dini);
  source->SetUResolution(96);
  source->SetVResolution(48);
  source->GenerateTextureCoordinatesOff();
  return Copy(source);
}

vtkSmartPointer<vtkPolyData> OpenSquare(int resolution)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(resolution, resolution);
  return Copy(plane);
}

vtkSmartPointer<vtkPolyData> SquareWithJaggedBoundary(int resolution, double amplitude)
{
  auto square = OpenSquare(resolution);
  vtkPoints* points = square->GetPoints();
  const double step = 1.0 / resolution;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    // Indices along the two sides, from the plane's origin (-0.5, -0.5).
    const long u = std::lround((x[0] + 0.5) / step);
    const long v = std::lround((x[1] + 0.5) / step);
    const bool cornerPoint = (u == 0 || u == resolution) && (v == 0 || v == resolution);
    if (cornerPoint)
    {
      continue;
    }
    if (v == 0 || v == resolution)
    {
      x[1] += (u % 2 ? amplitude : -amplitude);
    }
    else if (u == 0 || u == resolution)
    {
      x[0] += (v % 2 ? amplitude : -amplitude);
    }
    points->SetPoint(i, x);
  }
  return square;
}

vtkSmartPointer<vtkPolyData> ThreeFacesOnOneEdge()
{
  return Make({ 0, 0, 0, 0, 0, 1, 1, 0, 0.5, -0.5, 0.8, 0.5, -0.5, -0.8, 0.5 },
    { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 1, 4 } });
}

vtkSmartPointer<vtkPolyData> SliverTube(int n, double length)
{
  std::vector<double> coordinates;
  std::vector<std::vector<vtkIdType>> faces;
  for (int k = 0; k < n; ++k)
  {
    const double phi = 2.0 * M_PI * k / n;
    coordinates.insert(coordinates.end(),
      { std::cos(phi), std::sin(phi), 0.0, std::cos(phi), std::sin(phi), length });
  }
  for (vtkIdType k = 0; k < n; ++k)
  {
    const vtkIdType next = (k + 1) % n;
    faces.push_back({ 2 * k, 2 * next, 2 * k + 1 });
    faces.push_back({ 2 * next, 2 * next + 1, 2 * k + 1 });
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> StripWithFillet()
{
  std::vector<double> coordinates;
  std::vector<std::vector<vtkIdType>> faces;
  const int segments = 8;
  for (int k = -1; k <= segments; ++k)
  {
    const double phi = k < 0 ? 0.0 : 0.5 * M_PI * k / segments;
    const double x = k < 0 ? 0.0 : 10.0 + std::sin(phi);
    const double z = k < 0 ? 0.0 : 1.0 - std::cos(phi);
    coordinates.insert(coordinates.end(), { x, 0.0, z, x, 1.0, z });
  }
  for (vtkIdType k = 0; k <= segments; ++k)
  {
    faces.push_back({ 2 * k, 2 * k + 2, 2 * k + 3, 2 * k + 1 });
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> PlateBetweenFillets()
{
  std::vector<double> coordinates;
  std::vector<std::vector<vtkIdType>> faces;
  const int segments = 3;
  // Cross-section from x = -5 - sin(45 deg) to 5 + sin(45 deg), 2 (segments + 1) points.
  for (int k = -segments; k <= segments + 1; ++k)
  {
    const int away = k <= 0 ? -k : k - 1; // facets from the flat part
    const double phi = 0.25 * M_PI * away / segments;
    const double side = k <= 0 ? -1.0 : 1.0;
    const double x = side * (5.0 + std::sin(phi));
    const double z = std::cos(phi) - 1.0;
    coordinates.insert(coordinates.end(), { x, 0.0, z, x, 10.0, z });
  }
  for (vtkIdType k = 0; k < 2 * segments + 1; ++k)
  {
    faces.push_back({ 2 * k, 2 * k + 2, 2 * k + 3, 2 * k + 1 });
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> CreasedPlate()
{
  const int n = 40;
  std::vector<double> coordinates;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      const double fade = std::min(1.0, std::max(0.0, (0.8 - std::abs(y)) / 0.3));
      coordinates.insert(
        coordinates.end(), { x, y, 2.0 * (x * x + y * y) + 0.6 * std::abs(x) * fade });
    }
  }
  std::vector<std::vector<vtkIdType>> faces;
  for (vtkIdType j = 0; j < n; ++j)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      const vtkIdType a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      faces.push_back({ a, b, c });
      faces.push_back({ a, c, d });
    }
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> TeardropPrism()
{
  // The section, counter-clockwise seen from +z: the sharp edge, the upper
  // tangent, the arc round the front, the lower tangent.
  const int arc = 24;
  const double tangent = std::acos(1.0 / 3.0); // polar angle of the tangent points
  const double upper[2] = { std::cos(tangent), std::sin(tangent) };
  std::vector<std::array<double, 2>> section;
  for (int k = 0; k < 4; ++k)
  {
    const double t = k / 4.0;
    section.push_back({ { 3.0 + t * (upper[0] - 3.0), t * upper[1] } });
  }
  for (int k = 0; k < arc; ++k)
  {
    const double phi = tangent + 2.0 * (vtkMath::Pi() - tangent) * k / arc;
    section.push_back({ { std::cos(phi), std::sin(phi) } });
  }
  for (int k = 0; k < 4; ++k)
  {
    const double t = k / 4.0;
    section.push_back({ { upper[0] + t * (3.0 - upper[0]), -upper[1] * (1.0 - t) } });
  }
  const vtkIdType n = static_cast<vtkIdType>(section.size());
  std::vector<double> coordinates;
  for (int layer = 0; layer < 3; ++layer)
  {
    for (const auto& xy : section)
    {
      coordinates.insert(coordinates.end(), { xy[0], xy[1], 1.0 * layer });
    }
  }
  std::vector<std::vector<vtkIdType>> faces;
  for (vtkIdType layer = 0; layer < 2; ++layer)
  {
    for (vtkIdType k = 0; k < n; ++k)
    {
      const vtkIdType a = layer * n + k, b = layer * n + (k + 1) % n;
      faces.push_back({ a, b, b + n, a + n }); // outward: the section runs counter-clockwise
    }
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> RoundedSlab()
{
  // The outline, counter-clockwise seen from +z: the right half circle from
  // (4, -1) to (4, 1), then the left one from (-4, 1) to (-4, -1); the
  // straight sides y = 1 and y = -1 are one edge each.
  const int half = 12;
  std::vector<std::array<double, 2>> outline;
  for (int side = 0; side < 2; ++side)
  {
    for (int k = 0; k <= half; ++k)
    {
      const double phi = vtkMath::Pi() * (side - 0.5 + static_cast<double>(k) / half);
      outline.push_back({ { (side == 0 ? 4.0 : -4.0) + std::cos(phi), std::sin(phi) } });
    }
  }
  const vtkIdType n = static_cast<vtkIdType>(outline.size());
  std::vector<double> coordinates;
  for (int layer = 0; layer < 2; ++layer)
  {
    for (const auto& xy : outline)
    {
      coordinates.insert(coordinates.end(), { xy[0], xy[1], 1.0 * layer });
    }
  }
  coordinates.insert(coordinates.end(), { 0.0, 0.0, 0.0, 0.0, 0.0, 1.0 });
  const vtkIdType bottom = 2 * n, top = 2 * n + 1;
  std::vector<std::vector<vtkIdType>> faces;
  for (vtkIdType k = 0; k < n; ++k)
  {
    const vtkIdType a = k, b = (k + 1) % n;
    faces.push_back({ a, b, b + n });      // the wall, outward
    faces.push_back({ a, b + n, a + n });
    faces.push_back({ top, a + n, b + n }); // the caps: fans from their centres
    faces.push_back({ bottom, b, a });
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> Fold(double angle)
{
  const double a = (180.0 - angle) * M_PI / 180.0;
  // Square 1 in the plane z = 0 for x in [0, 1]; square 2 turned about the y axis.
  return Make({ 0,
                0,
                0,
                0,
                1,
                0,
                1,
                0,
                0,
                1,
                1,
                0,
                std::cos(a),
                0,
                std::sin(a),
                std::cos(a),
                1,
                std::sin(a) },
    { { 0, 2, 3 }, { 0, 3, 1 }, { 0, 1, 5 }, { 0, 5, 4 } });
}

vtkSmartPointer<vtkPolyData> RoofWithSliverHole()
{
  std::vector<double> coordinates;
  for (int j = 0; j <= 4; ++j)
  {
    for (int i = 0; i <= 4; ++i)
    {
      const double y = j - 2.0;
      coordinates.insert(coordinates.end(), { static_cast<double>(i), y, -std::abs(y) });
    }
  }
  const vtkIdType v = 25; // the sliver's third point, near the ridge
  coordinates.insert(coordinates.end(), { 1.5, 0.05, -0.05 });
  auto id = [](int i, int j) { return static_cast<vtkIdType>(5 * j + i); };
  std::vector<std::vector<vtkIdType>> faces;
  for (int j = 0; j < 4; ++j)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (i == 1 && j == 2)
      {
        // (1, 0) (2, 0) (2, 1) (1, 1) round v, without the face (1, 0) (2, 0) v.
        faces.push_back({ id(1, 2), v, id(1, 3) });
        faces.push_back({ v, id(2, 2), id(2, 3) });
        faces.push_back({ v, id(2, 3), id(1, 3) });
        continue;
      }
      faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      faces.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> GableWithShortTop(double top)
{
  const double half = 0.5 * top;
  return Make({ 0, 0, 0, 2, 0, 0, 2, 1, 0, 1 + half, 3, 0, 1 - half, 3, 0, 0, 1, 0 },
    { { 0, 1, 2 }, { 0, 2, 3 }, { 0, 3, 4 }, { 0, 4, 5 } });
}

vtkSmartPointer<vtkPolyData> ChamferedBlock(double chamfer)
{
  const double c = chamfer;
  std::vector<double> coordinates;
  for (double x : { 0.0, 4.0 })
  {
    coordinates.insert(coordinates.end(), { x, 0, 0, x, 2, 0, x, 2, 1 - c, x, 2 - c, 1, x, 0, 1 });
  }
  std::vector<std::vector<vtkIdType>> faces{ { 4, 3, 2, 1, 0 }, { 5, 6, 7, 8, 9 } };
  for (vtkIdType k = 0; k < 5; ++k)
  {
    faces.push_back({ k, (k + 1) % 5, (k + 1) % 5 + 5, k + 5 });
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> ExtrudedProfile(const std::vector<std::array<double, 2>>& profile)
{
  std::vector<double> coordinates;
  for (double x : { 0.0, 4.0 })
  {
    for (const auto& yz : profile)
    {
      coordinates.insert(coordinates.end(), { x, yz[0], yz[1] });
    }
  }
  const vtkIdType n = static_cast<vtkIdType>(profile.size());
  std::vector<std::vector<vtkIdType>> faces;
  for (vtkIdType k = 0; k + 1 < n; ++k)
  {
    faces.push_back({ k, k + n, k + n + 1, k + 1 });
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> SquareWithObtuseRegion()
{
  // 0-3 the square's corners, 4 B, 5 C, 6 A.
  auto square = Make({ 0, 0, 0, 4, 0, 0, 4, 4, 0, 0, 4, 0, 1, 2, 0, 3, 2, 0, 2, 2.3, 0 },
    { { 4, 5, 6 },
      { 0, 1, 5 },
      { 0, 5, 4 },
      { 1, 2, 5 },
      { 5, 2, 6 },
      { 6, 2, 3 },
      { 6, 3, 4 },
      { 4, 3, 0 } });
  return WithRegionOnFirstFace(square);
}

vtkSmartPointer<vtkPolyData> SquareWithWedgeRegion(double angle)
{
  const double d = 3.0 * std::tan(vtkMath::RadiansFromDegrees(0.5 * angle));
  return SquareAroundTriangle({ 0.5, 2.0 }, { 3.5, 2.0 - d }, { 3.5, 2.0 + d });
}

vtkSmartPointer<vtkPolyData> SquareWithSliverRegion()
{
  return SquareAroundTriangle({ 2.5, 2.0 }, { 3.0, 2.0 }, { 3.0, 2.01 });
}

vtkSmartPointer<vtkPolyData> SquareWithRegionStep(double step, bool strip)
{
  std::vector<double> xs, ys;
  for (int i = 0; i <= 10; ++i)
  {
    xs.push_back(0.1 * i);
    ys.push_back(0.1 * i);
    if (i == 5)
    {
      xs.push_back(0.5 + step);
    }
  }
  std::vector<double> coordinates;
  for (double y : ys)
  {
    for (double x : xs)
    {
      coordinates.insert(coordinates.end(), { x, y, 0.0 });
    }
  }
  const vtkIdType nx = static_cast<vtkIdType>(xs.size());
  std::vector<std::vector<vtkIdType>> faces;
  std::vector<int> regions;
  for (std::size_t j = 0; j + 1 < ys.size(); ++j)
  {
    for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    {
      const vtkIdType a = static_cast<vtkIdType>(j) * nx + static_cast<vtkIdType>(i);
      faces.push_back({ a, a + 1, a + nx + 1 });
      faces.push_back({ a, a + nx + 1, a + nx });
      const double cx = 0.5 * (xs[i] + xs[i + 1]);
      const bool below = 0.5 * (ys[j] + ys[j + 1]) < 0.5;
      const bool column = cx > 0.5 && cx < 0.5 + step;
      const int region = strip ? (column && below ? 1 : 0)
                               : (cx < 0.5 ? 0 : (column ? (below ? 1 : 0) : (below ? 1 : 2)));
      regions.insert(regions.end(), { region, region });
    }
  }
  auto square = Make(coordinates, faces);
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  for (int value : regions)
  {
    region->InsertNextValue(value);
  }
  square->GetCellData()->AddArray(region);
  return square;
}

vtkSmartPointer<vtkPolyData> SquareWithTwoShortLinesInARow(double s1, double s2)
{
  const double b = 0.5 + s1, c = 0.5 + s1 + s2;
  // 0 P0, 1 D1, 2 D2, 3 P1, 4 R, 5 P2, 6 U, 7 P3, 8 L, 9 A, 10 B, 11 C
  const std::vector<double> coordinates = { 0,
    0,
    0,
    0.25,
    0,
    0,
    0.75,
    0,
    0,
    1,
    0,
    0,
    1,
    0.5,
    0,
    1,
    1,
    0,
    b,
    1,
    0,
    0,
    1,
    0,
    0,
    0.5,
    0,
    0.5,
    0.5,
    0,
    b,
    0.5,
    0,
    c,
    0.5,
    0 };
  // Convex regions, counter-clockwise, each fanned from its first point.
  const std::vector<std::pair<int, std::vector<vtkIdType>>> regions = { { 0, { 0, 1, 9, 8 } },
    { 1, { 1, 2, 11, 10, 9 } },
    { 3, { 2, 3, 4, 11 } },
    { 2, { 6, 10, 11, 4, 5 } },
    { 0, { 7, 8, 9, 10, 6 } } };
  std::vector<std::vector<vtkIdType>> faces;
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  for (const auto& polygon : regions)
  {
    const auto& ids = polygon.second;
    for (std::size_t k = 1; k + 1 < ids.size(); ++k)
    {
      faces.push_back({ ids[0], ids[k], ids[k + 1] });
      region->InsertNextValue(polygon.first);
    }
  }
  auto square = Make(coordinates, faces);
  square->GetCellData()->AddArray(region);
  return square;
}

vtkSmartPointer<vtkPolyData> DiscWithNarrowArc(double gap)
{
  std::vector<double> radii;
  for (int k = 1; k <= 10; ++k)
  {
    radii.push_back(0.1 * k);
  }
  radii.push_back(1.0 + gap);
  for (int k = 0; k < 9; ++k)
  {
    radii.push_back(1.0 + gap + 0.1 + k * (0.9 - gap) / 8.0);
  }
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0.0, 0.0, 0.0);
  for (double r : radii)
  {
    const int n = std::max(8, static_cast<int>(120 * r));
    for (int i = 0; i < n; ++i)
    {
      const double t = 2.0 * M_PI * i / n + 0.37 * r;
      points->InsertNextPoint(r * std::cos(t), r * std::sin(t), 0.0);
    }
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkDelaunay2D> delaunay;
  delaunay->SetInputData(cloud);
  delaunay->Update();
  auto disc = vtkSmartPointer<vtkPolyData>::New();
  disc->DeepCopy(delaunay->GetOutput());
  vtkNew<vtkIntArray> region;
  region->SetName("Region");
  for (vtkIdType c = 0; c < disc->GetNumberOfCells(); ++c)
  {
    vtkIdType n;
    const vtkIdType* ids;
    disc->GetCellPoints(c, n, ids);
    double x = 0.0, y = 0.0;
    for (vtkIdType k = 0; k < n; ++k)
    {
      x += disc->GetPoint(ids[k])[0] / n;
      y += disc->GetPoint(ids[k])[1] / n;
    }
    const double r = std::hypot(x, y);
    region->InsertNextValue(r < 1.0 ? 1 : (r < 1.0 + gap && y > -0.5 ? 2 : 0));
  }
  disc->GetCellData()->AddArray(region);
  return disc;
}

vtkSmartPointer<vtkPolyData> MoebiusStrip()
{
  const int nu = 48, nv = 4;
  std::vector<double> coordinates;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2.0 * M_PI * i / nu;
    for (int j = 0; j <= nv; ++j)
    {
      const double v = -0.25 + 0.5 * j / nv;
      const double r = 1.0 + v * std::cos(0.5 * u);
      coordinates.insert(coordinates.end(), { r * std::cos(u), r * std::sin(u), v * std::sin(0.5 * u) });
    }
  }
  // Column nu is column 0 turned over: row j there is row nv - j.
  auto id = [&](int i, int j)
  { return static_cast<vtkIdType>(i < nu ? (nv + 1) * i + j : nv - j); };
  std::vector<std::vector<vtkIdType>> faces;
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      faces.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      faces.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> LShape()
{
  // L profile in z = 0 (counter-clockwise seen from +z), extruded to z = 1.
  const double profile[6][2] = { { 0, 0 }, { 2, 0 }, { 2, 1 }, { 1, 1 }, { 1, 2 }, { 0, 2 } };
  std::vector<double> coordinates;
  for (int level = 0; level < 2; ++level)
  {
    for (const auto& p : profile)
    {
      coordinates.insert(coordinates.end(), { p[0], p[1], static_cast<double>(level) });
    }
  }
  std::vector<std::vector<vtkIdType>> faces;
  // Bottom (facing -z) and top (facing +z), split into convex triangles.
  faces.push_back({ 0, 3, 1 });
  faces.push_back({ 1, 3, 2 });
  faces.push_back({ 0, 5, 3 });
  faces.push_back({ 3, 5, 4 });
  faces.push_back({ 6, 7, 9 });
  faces.push_back({ 7, 8, 9 });
  faces.push_back({ 6, 9, 11 });
  faces.push_back({ 9, 10, 11 });
  for (vtkIdType i = 0; i < 6; ++i)
  {
    const vtkIdType j = (i + 1) % 6;
    faces.push_back({ i, j, j + 6 });
    faces.push_back({ i, j + 6, i + 6 });
  }
  return Make(coordinates, faces);
}

vtkSmartPointer<vtkPolyData> TetrahedraTouchingAtAVertex()
{
  return Make({ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1 },
    { { 0, 2, 1 },
      { 0, 1, 3 },
      { 0, 3, 2 },
      { 1, 2, 3 },
      { 0, 4, 5 },
      { 0, 6, 4 },
      { 0, 5, 6 },
      { 4, 6, 5 } });
}

vtkSmartPointer<vtkPolyData> RotatedAndScaled(vtkPolyData* input, double scale)
{
  vtkNew<vtkTransform> transform;
  transform->Scale(scale, scale, scale);
  transform->RotateWXYZ(37.0, 1.0, 2.0, 3.0);
  vtkNew<vtkTransformPolyDataFilter> filter;
  filter->SetTransform(transform);
  filter->SetInputData(input);
  filter->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  return Copy(filter);
}

vtkSmartPointer<vtkPolyData> WithCellReversed(vtkPolyData* input, vtkIdType cell)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(input);
  result->ReverseCell(cell);
  return result;
}

vtkSmartPointer<vtkPolyData> Read(const std::string& path)
{
  std::string error;
  return surface_remesh::ReadSurface(path, error);
}
}
