// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
// Feature recovery over every surface of the shared data folder: each must
// load and give a valid decomposition (files under defects/ may instead be
// rejected with an error message). Prints the counts per file.
#include "RemeshTestChecks.h"
#include "RemeshTestShapes.h"
#include "vtkSurfaceFeatureRecovery.h"

#include "vtkExecutive.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
std::vector<std::string> SurfaceFiles(const std::filesystem::path& folder)
{
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(folder))
  {
    const std::string ext = entry.path().extension().string();
    if (entry.is_regular_file() &&
        (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".vtp" || ext == ".vtk"))
    {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}
}

TEST(SharedData, EveryFileLoadsAndYieldsAValidDecomposition)
{
  const std::filesystem::path folder(DSR_SHARED_DATA_DIR);
  if (!std::filesystem::is_directory(folder))
  {
    GTEST_SKIP() << "no shared data at " << folder;
  }
  const auto files = SurfaceFiles(folder);
  ASSERT_GT(files.size(), 10u);
  std::printf("%-48s %9s %7s %7s %7s %7s %6s\n",
    "file",
    "triangles",
    "ridges",
    "lines",
    "corners",
    "patches",
    "loops");
  for (const auto& file : files)
  {
    SCOPED_TRACE(file);
    const std::string name = std::filesystem::relative(file, folder).string();
    auto input = RemeshTestShapes::Read(file);
    ASSERT_NE(input, nullptr);
    ASSERT_GT(input->GetNumberOfCells(), 0) << "the reader gave no cells";
    vtkNew<vtkSurfaceFeatureRecovery> filter;
    vtkNew<RemeshTestChecks::MessageCounter> messages;
    messages->Watch(filter);
    messages->Watch(filter->GetExecutive());
    filter->SetInputData(input);
    filter->Update();
    vtkPolyData* surface = filter->GetOutput(0);
    if (name.rfind("defects/", 0) == 0 && messages->Errors > 0)
    {
      EXPECT_FALSE(messages->First.empty());
      EXPECT_EQ(surface->GetNumberOfCells(), 0);
      const std::string message = messages->First.substr(messages->First.find("): ") + 3);
      std::printf("%-48s rejected: %s", name.c_str(), message.c_str());
      continue;
    }
    EXPECT_EQ(messages->Errors, 0) << messages->First;
    EXPECT_EQ(RemeshTestChecks::CheckDecomposition(surface, filter->GetOutput(1)), "");
    auto count = [&](const char* what) { return RemeshTestChecks::Count(surface, what); };
    EXPECT_EQ(count("HostTriangles"), surface->GetNumberOfCells());
    std::printf("%-48s %9.0f %7.0f %7.0f %7.0f %7.0f %6.0f\n",
      name.c_str(),
      count("HostTriangles"),
      count("RidgeEdges"),
      count("NumberOfLines"),
      count("NumberOfCorners"),
      count("NumberOfPatches"),
      count("BoundaryLoops"));
  }
}
