// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
// Benchmark of host preparation + feature recovery, stage by stage.
//
//   dsr-bench-features FILE [--repeat N] [--threads N]
//
// Reads FILE once (reading is not timed), then runs the public filter and each
// internal stage N times and prints the best time of each and the input
// triangles per second of preparation + recovery together.
#include "SurfaceRemeshIO.h"
#include "vtkRemeshFeatureDetection.h"
#include "vtkRemeshHostPreparation.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshPatchRecovery.h"
#include "vtkSurfaceFeatureRecovery.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

namespace
{
double Best(int repeat, const std::function<void()>& work)
{
  double best = 1e300;
  for (int i = 0; i < repeat; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    work();
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
    best = std::min(best, elapsed.count());
  }
  return best;
}

}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: dsr-bench-features FILE [--repeat N] [--threads N]\n");
    return 2;
  }
  int repeat = 5, threads = 0;
  for (int i = 2; i + 1 < argc; i += 2)
  {
    const std::string option = argv[i];
    if (option == "--repeat")
    {
      repeat = std::max(1, std::atoi(argv[i + 1]));
    }
    else if (option == "--threads")
    {
      threads = std::max(0, std::atoi(argv[i + 1]));
    }
  }
  if (threads > 0)
  {
    vtkSMPTools::Initialize(threads);
  }
  std::string error;
  vtkSmartPointer<vtkPolyData> input = surface_remesh::ReadSurface(argv[1], error);
  if (!input)
  {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const double triangles = static_cast<double>(input->GetNumberOfPolys());
  if (triangles <= 0)
  {
    std::fprintf(stderr, "no polygons read from %s\n", argv[1]);
    return 1;
  }

  vtkRemeshPreparedSurface prepared;
  vtkRemeshHostSurface host;
  vtkRemeshFeatures features;
  const double prepare =
    Best(repeat, [&]() { prepared = vtkRemeshHostPreparation().Execute(input); });
  const double build = Best(repeat, [&]() { host = vtkRemeshHostSurface::Build(prepared); });
  const double detect =
    Best(repeat, [&]() { features = vtkRemeshFeatureDetection().Execute(host); });
  const double patches = Best(repeat,
    [&]()
    {
      vtkRemeshFeatures copy = features;
      vtkRemeshPatchRecovery().Execute(host, copy);
    });
  vtkNew<vtkSurfaceFeatureRecovery> filter;
  filter->SetInputData(input);
  const double total = Best(repeat,
    [&]()
    {
      filter->Modified();
      filter->Update();
    });
  std::printf("file                 %s\n", argv[1]);
  std::printf("input triangles      %.0f (after splitting polygons)\n", triangles);
  std::printf("threads              %d (%s)\n",
    vtkSMPTools::GetEstimatedNumberOfThreads(),
    vtkSMPTools::GetBackend());
  std::printf("prepare              %8.3f s\n", prepare);
  std::printf("host surface         %8.3f s\n", build);
  std::printf("feature detection    %8.3f s\n", detect);
  std::printf("patch recovery       %8.3f s\n", patches);
  std::printf("filter, all stages   %8.3f s  (with outputs)\n", total);
  for (const char* name :
    { "TimePrepare", "TimeHost", "TimeFeatures", "TimePatches", "TimeOutput" })
  {
    vtkDataArray* time = filter->GetOutput()->GetFieldData()->GetArray(name);
    std::printf("  filter %-13s %8.3f s  (last run)\n", name + 4, time ? time->GetTuple1(0) : -1.0);
  }
  std::printf(
    "triangles per second %8.2f M/s  (target 2 M/s on one core)\n", triangles / total * 1e-6);
  return 0;
}
