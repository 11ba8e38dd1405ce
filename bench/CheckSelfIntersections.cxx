// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
// Self-intersection check of a triangle surface.
//
//   dsr-check-intersections FILE [--json] [--threads N]
//
// Reads FILE (.vtp .vtk .stl .ply .obj .obj.gz, by extension), splits
// polygons and strips into triangles and prints
//
//   intersecting_pairs N degenerate M triangles T seconds S
//
// (or one JSON object with --json). Exit 0 when the check ran, whatever it
// found; 1 when FILE cannot be read (one line on stderr says why); 2 on bad
// usage.
//
// The test itself is vtkRemeshSelfIntersection (Filters/, also used by the
// surface recovery); this program reads the file, merges points with equal
// coordinates into one vertex (an STL file has no shared points of its own),
// fans polygons and splits strips, and prints the figures. Seconds S is the
// time of the check without reading.
#include "SurfaceRemeshIO.h"
#include "SurfaceRemeshReport.h"
#include "vtkRemeshSelfIntersection.h"

#include "vtkCellArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace
{
using Point = std::array<double, 3>;
using Triangle = std::array<vtkIdType, 3>;

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Surface
{
  std::vector<Point> Points;
  std::vector<Triangle> Triangles;
  vtkIdType MergedPoints = 0;
};


/// Points in doubles with exact duplicates merged; polygons fanned and strips split.
Surface TrianglesOf(vtkPolyData* input)
{
  Surface surface;
  const vtkIdType numberOfPoints = input->GetNumberOfPoints();
  std::vector<Point> points(numberOfPoints);
  for (vtkIdType i = 0; i < numberOfPoints; ++i)
  {
    input->GetPoint(i, points[i].data());
  }
  std::vector<vtkIdType> order(numberOfPoints);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(),
    order.end(),
    [&](vtkIdType i, vtkIdType j)
    { return points[i] < points[j] || (points[i] == points[j] && i < j); });
  std::vector<vtkIdType> vertexOf(numberOfPoints);
  for (vtkIdType k = 0; k < numberOfPoints; ++k)
  {
    if (k > 0 && points[order[k]] == points[order[k - 1]])
    {
      vertexOf[order[k]] = vertexOf[order[k - 1]];
      ++surface.MergedPoints;
    }
    else
    {
      vertexOf[order[k]] = static_cast<vtkIdType>(surface.Points.size());
      surface.Points.push_back(points[order[k]]);
    }
  }

  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = input->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(ids);)
  {
    for (vtkIdType k = 2; k < ids->GetNumberOfIds(); ++k)
    {
      surface.Triangles.push_back(
        { vertexOf[ids->GetId(0)], vertexOf[ids->GetId(k - 1)], vertexOf[ids->GetId(k)] });
    }
  }
  vtkCellArray* strips = input->GetStrips();
  for (strips->InitTraversal(); strips->GetNextCell(ids);)
  {
    for (vtkIdType k = 2; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType a = vertexOf[ids->GetId(k - 2)], b = vertexOf[ids->GetId(k - 1)],
                      c = vertexOf[ids->GetId(k)];
      surface.Triangles.push_back(k % 2 == 0 ? Triangle{ a, b, c } : Triangle{ b, a, c });
    }
  }
  return surface;
}

} // namespace

int main(int argc, char* argv[])
{
  const char* const usage = "usage: dsr-check-intersections FILE [--json] [--threads N]\n";
  std::string file;
  bool json = false;
  int threads = 0;
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument == "--json")
    {
      json = true;
    }
    else if (argument == "--threads" && i + 1 < argc)
    {
      threads = std::max(0, std::atoi(argv[++i]));
    }
    else if (argument == "-h" || argument == "--help")
    {
      std::fputs(usage, stdout);
      return 0;
    }
    else if (file.empty() && (argument.empty() || argument[0] != '-'))
    {
      file = argument;
    }
    else
    {
      std::fprintf(
        stderr, "dsr-check-intersections: unexpected argument '%s'\n%s", argument.c_str(), usage);
      return 2;
    }
  }
  if (file.empty())
  {
    std::fputs(usage, stderr);
    return 2;
  }
  if (threads > 0)
  {
    vtkSMPTools::Initialize(threads);
  }

  const auto readStart = std::chrono::steady_clock::now();
  std::string error;
  vtkSmartPointer<vtkPolyData> input = surface_remesh::ReadSurface(file, error);
  if (!input)
  {
    std::fprintf(stderr, "dsr-check-intersections: error: %s\n", error.c_str());
    return 1;
  }
  const double readSeconds = SecondsSince(readStart);

  const auto checkStart = std::chrono::steady_clock::now();
  const Surface surface = TrianglesOf(input);
  std::vector<double> coordinates;
  coordinates.reserve(3 * surface.Points.size());
  for (const Point& x : surface.Points)
  {
    coordinates.insert(coordinates.end(), x.begin(), x.end());
  }
  std::vector<vtkIdType> ids;
  ids.reserve(3 * surface.Triangles.size());
  for (const Triangle& t : surface.Triangles)
  {
    ids.insert(ids.end(), t.begin(), t.end());
  }
  const vtkRemeshSelfIntersection::Result result =
    vtkRemeshSelfIntersection().Execute(coordinates, ids);
  const double seconds = SecondsSince(checkStart);

  if (json)
  {
    std::string examples;
    for (const auto& pair : result.Examples)
    {
      examples += (examples.empty() ? "[" : ", [") + std::to_string(pair.first) + ", " +
                  std::to_string(pair.second) + "]";
    }
    std::printf("{\"file\": %s, \"intersecting_pairs\": %lld, \"degenerate\": %lld, "
                "\"triangles\": %lld, \"seconds\": %.6g, \"read_seconds\": %.6g, "
                "\"merged_points\": %lld, \"grid_cells\": %lld, \"cell_entries\": %lld, "
                "\"threads\": %d, \"tolerance\": %g, \"first_pairs\": [%s]}\n",
      surface_remesh::JsonQuote(file).c_str(),
      static_cast<long long>(result.Pairs),
      static_cast<long long>(result.Degenerate),
      static_cast<long long>(result.Triangles),
      seconds,
      readSeconds,
      static_cast<long long>(surface.MergedPoints),
      static_cast<long long>(result.GridCells),
      static_cast<long long>(result.CellEntries),
      vtkSMPTools::GetEstimatedNumberOfThreads(),
      vtkRemeshSelfIntersection::Tolerance,
      examples.c_str());
  }
  else
  {
    std::printf("intersecting_pairs %lld degenerate %lld triangles %lld seconds %.3f\n",
      static_cast<long long>(result.Pairs),
      static_cast<long long>(result.Degenerate),
      static_cast<long long>(result.Triangles),
      seconds);
  }
  return 0;
}
