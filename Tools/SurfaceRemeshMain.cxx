// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * surface-remesh INPUT OUTPUT [options]
 *
 * Reads a surface (format by extension), recovers its features and writes the
 * result and an optional JSON report. Exit codes: 0 success, 1 error (one line
 * naming the problem on stderr), 2 bad usage.
 */
#include "SurfaceRemeshIO.h"
#include "SurfaceRemeshReport.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDiscreteSurfaceRemesher.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSurfaceFeatureRecovery.h"
#include "vtkTimerLog.h"
#include "vtkVersion.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <malloc.h>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
const char* const Usage = R"(usage: surface-remesh INPUT OUTPUT [options]

Regrids a triangulated surface (R. Loehner, Regridding Surface Triangulations,
J. Comput. Phys. 126, 1996). Formats by extension: read .stl (ASCII, binary)
.obj .obj.gz .ply .vtp .vtk; write .vtp .vtk .stl .ply .obj.

Feature recovery:
  --feature-angle DEG        ridge when face normals differ by more (default 30)
  --corner-angle DEG         corner where a line turns by more (default 45)
  --region-array NAME        integer cell array whose borders are lines
                             (STL solids: STLSolidLabeling)
  --feature-edges FILE       extra feature edges: line cells on the surface
  --no-ridges                no ridges from the feature angle
  --merge-tolerance R        merge points closer than R x bbox diagonal (default 1e-6)
  --no-merge                 keep the input's points as they are
  --no-orientation-repair    keep face orientation as read
  --features-only            write the prepared surface with its PatchId array
  --lines FILE               write the recovered lines (.vtp or .vtk); when remeshing,
                             the lines of the new mesh (polylines on its points)

Remeshing (without --features-only):
  --edge-length H            target edge length (absolute, > 0)
  --relative-edge-length R   target edge length as a fraction of the diagonal
  --min-edge-length L        no size below L, wherever asked for (absolute; default 0: none)
  --max-edge-length L        no size above L, the target included (absolute; default 0: none)
  --smoothing-iterations N   rounds of smoothing + edge swaps after the front (default 3)
  --small-patch-area A       merge ridge-bounded patches smaller than A h^2 (default 0.25; 0: keep)
  --narrow-strip-width W     one sharp edge where two lines run closer than W h along
                             a whole line, e.g. 0.1 (default 0: keep both)
  --chord-error E            smaller edges where triangles or chords of size h would
                             leave the curved input by more than E h (down to h/10,
                             graded; default 0: uniform h everywhere)
  --size-array NAME          point array of desired edge lengths (absolute); where
                             below the target, the size drops to it (down to h/10,
                             graded); the target is the largest size
  --background-mesh FILE     a dataset (.vtu .vti .vts .vtr .vtp .vtk, or a surface)
                             whose point array --background-array NAME holds
                             desired edge lengths, used like --size-array
  --size-source X,Y,Z,R,S    edges at most S long within R of (X, Y, Z), graded beyond
                             (repeatable)
  --adaptive-size            smaller edges where the surface curves or a line bends
                             (down to h/10, graded; default: off)
  --curvature-angle DEG      with --adaptive-size: most an edge may turn the surface by (default 20)
  --stretch F                edges F times longer along --stretch-direction than across
                             (sizes are the length across; default 1: isotropic)
  --stretch-direction X,Y,Z  the stretch direction (default 1,0,0)
  --size-gradation G         size growth per unit distance where the size drops (default 0.3)
  --dangling-line-length L   drop dangling ridges shorter than L h (default 2; 0: keep)
  --short-line-length L      merge the corners of lines shorter than L h (default 0.2; 0: keep)
  --corner-turn-length L     a corner must also turn over L h each side, so the jags of
                             a scan's boundary are none (default 0: at the point; 0.25 for scans)
  --recovery MODE            none | closest-point | quadratic | cubic: move the new
                             points off the input's facets (default none)
  --no-fidelity              skip the sampled distance between output and input

General:
  --threads N                threads for data-parallel passes (default: all)
  --report FILE.json         write counts and timings
  --quiet                    no progress bar, no warnings
  --help, --version
)";

//------------------------------------------------------------------------------
struct Options
{
  std::string Input;
  std::string Output;
  double FeatureAngle = 30.0;
  double CornerAngle = 45.0;
  std::string RegionArray;
  std::string FeatureEdges;
  bool Ridges = true;
  double MergeTolerance = 1e-6;
  bool Merge = true;
  bool RepairOrientation = true;
  bool FeaturesOnly = false;
  std::string Lines;
  double EdgeLength = 0.0;
  double RelativeEdgeLength = 0.0;
  double MinimumEdgeLength = 0.0;
  double MaximumEdgeLength = 0.0;
  std::string Recovery = "none";
  int Threads = 0;
  int SmoothingIterations = 3;
  bool MeasureFidelity = true;
  double SmallPatchArea = 0.25;
  double NarrowStripWidth = 0.0;
  bool AdaptiveSize = false;
  double ChordError = 0.0;
  std::string SizeArray;
  std::string BackgroundMesh;
  std::string BackgroundArray;
  std::vector<std::array<double, 5>> SizeSources;
  double CurvatureAngle = 20.0;
  double StretchFactor = 1.0;
  std::array<double, 3> StretchDirection{ { 1.0, 0.0, 0.0 } };
  double SizeGradation = 0.3;
  double DanglingLineLength = 2.0;
  double ShortLineLength = 0.2;
  double CornerTurnLength = 0.0;
  std::string Report;
  bool Quiet = false;
};

//------------------------------------------------------------------------------
[[noreturn]] void BadUsage(const std::string& message)
{
  std::cerr << "surface-remesh: " << message << "\n(see surface-remesh --help)\n";
  std::exit(2);
}

//------------------------------------------------------------------------------
[[noreturn]] void Fail(const std::string& message)
{
  std::cerr << "surface-remesh: error: " << message << "\n";
  std::exit(1);
}

//------------------------------------------------------------------------------
// True if `text` is exactly `count` finite numbers separated by commas,
// stored in `values`.
bool ParseNumberList(const std::string& text, double* values, int count)
{
  std::stringstream stream(text);
  std::string item;
  int k = 0;
  while (std::getline(stream, item, ','))
  {
    char* end = nullptr;
    const double number = std::strtod(item.c_str(), &end);
    if (k == count || item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(number))
    {
      return false;
    }
    values[k++] = number;
  }
  return k == count;
}

//------------------------------------------------------------------------------
double ParseNumber(const std::string& option, const std::string& text, double low, double high)
{
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value))
  {
    BadUsage(option + " needs a number, got '" + text + "'");
  }
  if (value < low || value > high)
  {
    char range[96];
    std::snprintf(range, sizeof(range), "[%g, %g]", low, high);
    BadUsage(option + " " + text + " is out of range " + range);
  }
  return value;
}

//------------------------------------------------------------------------------
Options ParseArguments(int argc, char* argv[])
{
  Options options;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string
    {
      if (i + 1 >= argc)
      {
        BadUsage(arg + " needs a value");
      }
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h")
    {
      std::cout << Usage;
      std::exit(0);
    }
    else if (arg == "--version")
    {
      std::cout << "surface-remesh 0.1.0 (VTK " << vtkVersion::GetVTKVersion() << ")\n";
      std::exit(0);
    }
    else if (arg == "--feature-angle")
    {
      options.FeatureAngle = ParseNumber(arg, value(), 0.0, 180.0);
    }
    else if (arg == "--corner-angle")
    {
      options.CornerAngle = ParseNumber(arg, value(), 0.0, 180.0);
    }
    else if (arg == "--region-array")
    {
      options.RegionArray = value();
      if (options.RegionArray.empty())
      {
        BadUsage("--region-array needs a non-empty name");
      }
    }
    else if (arg == "--feature-edges")
    {
      options.FeatureEdges = value();
    }
    else if (arg == "--no-ridges")
    {
      options.Ridges = false;
    }
    else if (arg == "--merge-tolerance")
    {
      options.MergeTolerance = ParseNumber(arg, value(), 0.0, 0.01);
    }
    else if (arg == "--no-merge")
    {
      options.Merge = false;
    }
    else if (arg == "--no-orientation-repair")
    {
      options.RepairOrientation = false;
    }
    else if (arg == "--features-only")
    {
      options.FeaturesOnly = true;
    }
    else if (arg == "--lines")
    {
      options.Lines = value();
      const std::string format = surface_remesh::FormatOf(options.Lines);
      if (format != "vtp" && format != "vtk")
      {
        BadUsage("--lines writes polylines: give a .vtp or .vtk file, not '" + options.Lines + "'");
      }
    }
    else if (arg == "--edge-length")
    {
      options.EdgeLength = ParseNumber(arg, value(), 0.0, VTK_DOUBLE_MAX);
      if (!(options.EdgeLength > 0.0))
      {
        BadUsage("--edge-length must be greater than 0");
      }
    }
    else if (arg == "--relative-edge-length")
    {
      options.RelativeEdgeLength = ParseNumber(arg, value(), 0.0, 1.0);
      if (!(options.RelativeEdgeLength > 0.0))
      {
        BadUsage("--relative-edge-length must be in (0, 1]");
      }
    }
    else if (arg == "--min-edge-length")
    {
      options.MinimumEdgeLength = ParseNumber(arg, value(), 0.0, VTK_DOUBLE_MAX);
    }
    else if (arg == "--max-edge-length")
    {
      options.MaximumEdgeLength = ParseNumber(arg, value(), 0.0, VTK_DOUBLE_MAX);
    }
    else if (arg == "--adaptive-size")
    {
      options.AdaptiveSize = true;
    }
    else if (arg == "--size-array")
    {
      options.SizeArray = value();
      if (options.SizeArray.empty())
      {
        BadUsage("--size-array needs a non-empty name");
      }
    }
    else if (arg == "--background-mesh")
    {
      options.BackgroundMesh = value();
    }
    else if (arg == "--background-array")
    {
      options.BackgroundArray = value();
    }
    else if (arg == "--size-source")
    {
      // X,Y,Z,RADIUS,SIZE
      const std::string text = value();
      std::array<double, 5> source{};
      if (!ParseNumberList(text, source.data(), 5) || source[3] < 0.0 || !(source[4] > 0.0))
      {
        BadUsage(
          "--size-source needs X,Y,Z,RADIUS,SIZE (radius >= 0, size > 0), got '" + text + "'");
      }
      options.SizeSources.push_back(source);
    }
    else if (arg == "--chord-error")
    {
      options.ChordError = ParseNumber(arg, value(), 0.0, 1.0);
    }
    else if (arg == "--stretch")
    {
      options.StretchFactor = ParseNumber(arg, value(), 0.01, 100.0);
    }
    else if (arg == "--stretch-direction")
    {
      const std::string text = value();
      const auto& d = options.StretchDirection;
      if (!ParseNumberList(text, options.StretchDirection.data(), 3) ||
          d[0] * d[0] + d[1] * d[1] + d[2] * d[2] == 0.0)
      {
        BadUsage("--stretch-direction needs X,Y,Z, not all 0, got '" + text + "'");
      }
    }
    else if (arg == "--curvature-angle")
    {
      options.CurvatureAngle = ParseNumber(arg, value(), 1.0, 90.0);
    }
    else if (arg == "--size-gradation")
    {
      options.SizeGradation = ParseNumber(arg, value(), 0.05, 2.0);
    }
    else if (arg == "--small-patch-area")
    {
      options.SmallPatchArea = ParseNumber(arg, value(), 0.0, 100.0);
    }
    else if (arg == "--narrow-strip-width")
    {
      options.NarrowStripWidth = ParseNumber(arg, value(), 0.0, 0.5);
    }
    else if (arg == "--dangling-line-length")
    {
      options.DanglingLineLength = ParseNumber(arg, value(), 0.0, 100.0);
    }
    else if (arg == "--corner-turn-length")
    {
      options.CornerTurnLength = ParseNumber(arg, value(), 0.0, 1.0);
    }
    else if (arg == "--short-line-length")
    {
      options.ShortLineLength = ParseNumber(arg, value(), 0.0, 0.5);
    }
    else if (arg == "--no-fidelity")
    {
      options.MeasureFidelity = false;
    }
    else if (arg == "--smoothing-iterations")
    {
      options.SmoothingIterations = static_cast<int>(ParseNumber(arg, value(), 0.0, 20.0));
    }
    else if (arg == "--recovery")
    {
      options.Recovery = value();
      if (options.Recovery != "none" && options.Recovery != "closest-point" &&
          options.Recovery != "quadratic" && options.Recovery != "cubic")
      {
        BadUsage("--recovery takes none, closest-point, quadratic or cubic, not '" +
                 options.Recovery + "'");
      }
    }
    else if (arg == "--threads")
    {
      options.Threads = static_cast<int>(ParseNumber(arg, value(), 1.0, 1024.0));
    }
    else if (arg == "--report")
    {
      options.Report = value();
    }
    else if (arg == "--quiet" || arg == "-q")
    {
      options.Quiet = true;
    }
    else if (arg.size() > 1 && arg[0] == '-')
    {
      BadUsage("unknown option '" + arg + "'");
    }
    else
    {
      positional.push_back(arg);
    }
  }
  if (positional.size() != 2)
  {
    BadUsage(positional.size() < 2 ? "INPUT and OUTPUT are required"
                                   : "too many arguments: '" + positional[2] + "'");
  }
  options.Input = positional[0];
  options.Output = positional[1];
  if (!surface_remesh::CanRead(surface_remesh::FormatOf(options.Input)))
  {
    BadUsage(
      "'" + options.Input + "': unsupported input extension (.stl .obj .obj.gz .ply .vtp .vtk)");
  }
  if (!surface_remesh::CanWrite(surface_remesh::FormatOf(options.Output)))
  {
    BadUsage("'" + options.Output + "': unsupported output extension (.vtp .vtk .stl .ply .obj)");
  }
  if (options.EdgeLength > 0.0 && options.RelativeEdgeLength > 0.0)
  {
    BadUsage("give --edge-length or --relative-edge-length, not both");
  }
  if (options.MinimumEdgeLength > 0.0 && options.MaximumEdgeLength > 0.0 &&
      options.MinimumEdgeLength > options.MaximumEdgeLength)
  {
    BadUsage("--min-edge-length must not exceed --max-edge-length");
  }
  return options;
}

//------------------------------------------------------------------------------
// A progress bar on stderr, only when stderr is a terminal.
struct ProgressBar
{
  std::string Label;
  int Last = -1;
  static void Callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    auto* bar = static_cast<ProgressBar*>(clientData);
    const double fraction = *static_cast<double*>(callData);
    const int percent = static_cast<int>(100.0 * fraction);
    if (percent == bar->Last)
    {
      return;
    }
    bar->Last = percent;
    const int width = 30, filled = width * percent / 100;
    std::fprintf(stderr,
      "\r%-10s [%s%s] %3d%%",
      bar->Label.c_str(),
      std::string(filled, '#').c_str(),
      std::string(width - filled, ' ').c_str(),
      percent);
    if (percent >= 100)
    {
      std::fprintf(stderr, "\n");
    }
    std::fflush(stderr);
  }
};

//------------------------------------------------------------------------------
double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : 0.0;
}

//------------------------------------------------------------------------------
void PrintWarnings(const Options& options)
{
  const auto messages = surface_remesh::TakeVTKMessages();
  if (!options.Quiet)
  {
    for (const auto& warning : messages.Warnings)
    {
      std::cerr << "surface-remesh: warning: " << warning << "\n";
    }
  }
  if (!messages.Errors.empty())
  {
    Fail(messages.Errors.front());
  }
}
} // namespace

//------------------------------------------------------------------------------
int main(int argc, char* argv[])
{
  // The stages allocate and free several hundred MB on large surfaces. Keep
  // freed memory in the heap (no per-block mmap, no trimming) so that later
  // stages reuse pages already faulted in instead of zero-filling new ones.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  const Options options = ParseArguments(argc, argv);
  surface_remesh::CaptureVTKMessages();
  vtkNew<vtkTimerLog> total;
  vtkNew<vtkTimerLog> timer;
  total->StartTimer();
  if (options.Threads > 0)
  {
    vtkSMPTools::Initialize(options.Threads);
  }
  if (!options.FeaturesOnly && !options.FeatureEdges.empty())
  {
    Fail("--feature-edges is only used with --features-only in this version");
  }

  // Read.
  timer->StartTimer();
  std::string error;
  vtkSmartPointer<vtkPolyData> input = surface_remesh::ReadSurface(options.Input, error);
  if (!input)
  {
    Fail(error);
  }
  vtkSmartPointer<vtkPolyData> userLines;
  if (!options.FeatureEdges.empty())
  {
    userLines = surface_remesh::ReadSurface(options.FeatureEdges, error);
    if (!userLines)
    {
      Fail("feature edges: " + error);
    }
    if (userLines->GetNumberOfLines() == 0)
    {
      Fail("feature edges: '" + options.FeatureEdges + "' has no line cells");
    }
  }
  timer->StopTimer();
  const double readSeconds = timer->GetElapsedTime();

  // Recover features.
  timer->StartTimer();
  vtkNew<vtkSurfaceFeatureRecovery> recovery;
  recovery->SetInputData(input);
  if (userLines)
  {
    recovery->SetFeatureEdgesData(userLines);
  }
  recovery->SetFeatureAngle(options.FeatureAngle);
  recovery->SetCornerAngle(options.CornerAngle);
  recovery->SetDetectRidges(options.Ridges);
  recovery->SetMergePoints(options.Merge);
  recovery->SetRelativeMergeTolerance(options.MergeTolerance);
  recovery->SetRepairOrientation(options.RepairOrientation);
  if (!options.RegionArray.empty())
  {
    recovery->SetRegionArrayName(options.RegionArray.c_str());
  }
  ProgressBar bar{ "features" };
  vtkNew<vtkCallbackCommand> progress;
  progress->SetCallback(&ProgressBar::Callback);
  progress->SetClientData(&bar);
  if (!options.Quiet && isatty(2))
  {
    recovery->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  if (options.FeaturesOnly)
  {
    recovery->Update();
    PrintWarnings(options);
  }
  vtkSmartPointer<vtkPolyData> surface = recovery->GetOutput(0);
  vtkSmartPointer<vtkPolyData> lines = recovery->GetOutput(1);
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  vtkSmartPointer<vtkDataSet> background;
  if (!options.FeaturesOnly)
  {
    remesher->SetInputData(input);
    if (userLines)
    {
      remesher->SetFeatureEdgesData(userLines);
    }
    remesher->SetFeatureAngle(options.FeatureAngle);
    remesher->SetCornerAngle(options.CornerAngle);
    remesher->SetDetectRidges(options.Ridges);
    remesher->SetMergePoints(options.Merge);
    remesher->SetRelativeMergeTolerance(options.MergeTolerance);
    remesher->SetRepairOrientation(options.RepairOrientation);
    if (!options.RegionArray.empty())
    {
      remesher->SetRegionArrayName(options.RegionArray.c_str());
    }
    if (options.EdgeLength > 0.0)
    {
      remesher->SetTargetEdgeLength(options.EdgeLength);
    }
    else if (options.RelativeEdgeLength > 0.0)
    {
      remesher->SetRelativeEdgeLength(options.RelativeEdgeLength);
    }
    remesher->SetMinimumEdgeLength(options.MinimumEdgeLength);
    remesher->SetMaximumEdgeLength(options.MaximumEdgeLength);
    remesher->SetSmoothingIterations(options.SmoothingIterations);
    remesher->SetMeasureFidelity(options.MeasureFidelity);
    remesher->SetSmallPatchArea(options.SmallPatchArea);
    remesher->SetNarrowStripWidth(options.NarrowStripWidth);
    remesher->SetAdaptiveSize(options.AdaptiveSize);
    remesher->SetChordError(options.ChordError);
    if (!options.SizeArray.empty())
    {
      remesher->SetSizeArrayName(options.SizeArray.c_str());
    }
    for (const auto& source : options.SizeSources)
    {
      remesher->AddSizeSource(source[0], source[1], source[2], source[3], source[4]);
    }
    if (!options.BackgroundMesh.empty())
    {
      std::string backgroundError;
      background = surface_remesh::ReadDataSet(options.BackgroundMesh, backgroundError);
      if (!background)
      {
        Fail("background mesh: " + backgroundError);
      }
      remesher->SetBackgroundMeshData(background);
      remesher->SetBackgroundArrayName(options.BackgroundArray.c_str());
    }
    remesher->SetCurvatureAngle(options.CurvatureAngle);
    remesher->SetSizeGradation(options.SizeGradation);
    remesher->SetDanglingLineLength(options.DanglingLineLength);
    remesher->SetShortLineLength(options.ShortLineLength);
    remesher->SetCornerTurnLength(options.CornerTurnLength);
    remesher->SetStretchFactor(options.StretchFactor);
    remesher->SetStretchDirection(options.StretchDirection.data());
    const std::pair<const char*, int> recoveryModes[] = {
      { "none", vtkDiscreteSurfaceRemesher::RECOVERY_NONE },
      { "closest-point", vtkDiscreteSurfaceRemesher::RECOVERY_CLOSEST_POINT },
      { "quadratic", vtkDiscreteSurfaceRemesher::RECOVERY_QUADRATIC },
      { "cubic", vtkDiscreteSurfaceRemesher::RECOVERY_CUBIC },
    };
    for (const auto& mode : recoveryModes)
    {
      if (options.Recovery == mode.first)
      {
        remesher->SetRecoveryMode(mode.second);
      }
    }
    bar.Label = "remesh";
    if (!options.Quiet && isatty(2))
    {
      remesher->AddObserver(vtkCommand::ProgressEvent, progress);
    }
    remesher->Update();
    PrintWarnings(options);
    surface = remesher->GetOutput();
    lines = remesher->GetOutput(1);
  }
  timer->StopTimer();
  const double filterSeconds = timer->GetElapsedTime();
  if (surface->GetNumberOfCells() == 0)
  {
    Fail("'" + options.Input + "': " + (options.FeaturesOnly ? "feature recovery" : "remeshing") +
         " produced no surface");
  }

  // Write.
  timer->StartTimer();
  if (!surface_remesh::WriteSurface(options.Output, surface, error))
  {
    Fail(error);
  }
  if (!options.Lines.empty() && !surface_remesh::WriteSurface(options.Lines, lines, error))
  {
    Fail(error);
  }
  timer->StopTimer();
  const double writeSeconds = timer->GetElapsedTime();
  total->StopTimer();

  if (!options.Report.empty())
  {
    surface_remesh::Report report;
    auto count = [&](const char* name) { return FieldValue(surface, name); };
    report.Set("input", "file", options.Input);
    report.Set("input", "format", surface_remesh::FormatOf(options.Input));
    report.Set("input", "points", count("InputPoints"));
    report.Set("input", "cells", count("InputCells"));
    report.Set("input", "triangles", count("InputTriangles"));
    report.Set("input", "triangulated_polygons", count("TriangulatedPolygons"));
    report.Set("input", "triangulated_strips", count("TriangulatedStrips"));
    report.Set("input", "skipped_vertices", count("SkippedVertices"));
    report.Set("input", "skipped_lines", count("SkippedLines"));
    report.Set("input", "non_finite_points", count("NonFinitePoints"));
    report.Set("input", "merged_points", count("MergedPoints"));
    report.Set("input", "merge_tolerance", count("MergeTolerance"));
    report.Set("input",
      "removed_faces",
      count("DegenerateFaces") + count("DuplicateFaces") + count("NonFiniteFaces") +
        count("InvalidFaces"));
    report.Set("input", "degenerate_faces", count("DegenerateFaces"));
    report.Set("input", "duplicate_faces", count("DuplicateFaces"));
    report.Set("input", "non_finite_faces", count("NonFiniteFaces"));
    report.Set("input", "invalid_faces", count("InvalidFaces"));
    report.Set("input", "components", count("Components"));
    report.Set("input", "inconsistent_edges", count("InconsistentEdges"));
    report.Set("input", "reoriented_faces", count("ReorientedFaces"));
    report.Set("input", "non_orientable_edges", count("NonOrientableEdges"));
    report.Set("features", "feature_angle", options.FeatureAngle);
    report.Set("features", "corner_angle", options.CornerAngle);
    report.Set("features", "ridge_edges", count("RidgeEdges"));
    report.Set("features", "boundary_edges", count("BoundaryEdges"));
    report.Set("features", "non_manifold_edges", count("NonManifoldEdges"));
    report.Set("features", "region_edges", count("RegionEdges"));
    report.Set("features", "user_edges", count("UserEdges"));
    report.Set("features", "lines", count("NumberOfLines"));
    report.Set("features", "closed_lines", count("ClosedLines"));
    report.Set("features", "internal_lines", count("InternalLines"));
    report.Set("features", "corners", count("NumberOfCorners"));
    report.Set("features", "non_manifold_vertices", count("NonManifoldVertices"));
    report.Set("features", "patches", count("NumberOfPatches"));
    report.Set("features", "boundary_loops", count("BoundaryLoops"));
    report.Set("output", "file", options.Output);
    report.Set("output", "points", static_cast<double>(surface->GetNumberOfPoints()));
    report.Set("output", "triangles", static_cast<double>(surface->GetNumberOfPolys()));
    report.Set("output",
      "kind",
      options.FeaturesOnly ? "prepared surface (features only)" : "advancing-front mesh");
    if (!options.FeaturesOnly)
    {
      report.Set("output", "lines", count("NumberOfMeshLines"));
      report.Set("quality", "target_edge_length", count("TargetEdgeLength"));
      report.Set("quality", "mean_quality", count("MeanQuality"));
      report.Set("quality", "minimum_quality", count("MinimumQuality"));
      report.Set("quality", "low_quality_fraction", count("LowQualityFraction"));
      report.Set("quality", "minimum_angle", count("MinimumAngle"));
      report.Set("quality", "maximum_angle", count("MaximumAngle"));
      report.Set("quality", "edges_in_band", count("EdgesInBand"));
      report.Set("quality", "edges_in_local_band", count("EdgesInLocalBand"));
      report.Set(
        "quality", "minimum_angle_away_from_corners", count("MinimumAngleAwayFromCorners"));
      report.Set(
        "quality", "maximum_angle_away_from_corners", count("MaximumAngleAwayFromCorners"));
      report.Set("quality", "small_angle_triangles", count("SmallAngleTriangles"));
      report.Set(
        "quality", "small_angle_triangles_at_corners", count("SmallAngleTrianglesAtCorners"));
      report.Set("quality", "minimum_angle_unforced", count("MinimumAngleUnforced"));
      report.Set(
        "quality", "small_angle_triangles_forced", count("SmallAngleTrianglesForced"));
      report.Set("sizing", "adaptive", count("SizeAdaptive") > 0.0 ? "on" : "off");
      report.Set("sizing", "chord_error", options.ChordError);
      report.Set("sizing", "curvature_angle", options.CurvatureAngle);
      report.Set("sizing", "gradation", options.SizeGradation);
      report.Set("sizing", "stretch_factor", count("StretchFactor"));
      report.Set("sizing", "curvature_sources", count("SizeCurvatureSources"));
      report.Set("sizing", "line_sources", count("SizeLineSources"));
      report.Set("sizing", "size_array", options.SizeArray);
      report.Set("sizing", "data_sources", count("SizeDataSources"));
      report.Set("sizing", "background_mesh", options.BackgroundMesh);
      report.Set("sizing", "size_sources", static_cast<double>(options.SizeSources.size()));
      report.Set("sizing", "background_outside", count("SizeBackgroundOutside"));
      report.Set("sizing", "grid_nodes", count("SizeGridNodes"));
      report.Set("sizing", "smallest_ratio", count("SizeSmallestRatio"));
      report.Set("recovery", "mode", options.Recovery);
      report.Set("recovery", "moved_points", count("RecoveryMovedPoints"));
      report.Set("recovery", "undone_points", count("RecoveryUndonePoints"));
      report.Set("recovery", "bad_triangles", count("RecoveryBadTriangles"));
      report.Set("recovery", "intersecting_pairs", count("RecoveryIntersectingPairs"));
      report.Set("recovery", "flattened_ridges", count("RecoveryFlattenedRidges"));
      // Distances new mesh <-> input, absolute and divided by h.
      const std::pair<const char*, const char*> distances[] = { { "max_out_to_in", "MaxOutToIn" },
        { "mean_out_to_in", "MeanOutToIn" },
        { "max_in_to_out", "MaxInToOut" },
        { "mean_in_to_out", "MeanInToOut" } };
      for (const auto& distance : distances)
      {
        const std::string field = std::string("Distance") + distance.second;
        if (options.MeasureFidelity)
        {
          report.Set("distance", distance.first, count(field.c_str()));
          report.Set("distance",
            std::string(distance.first) + "_relative",
            count((field + "Relative").c_str()));
        }
      }
      if (options.MeasureFidelity)
      {
        report.Set("distance", "samples", count("DistanceSamples"));
      }
      report.Set("mesh", "new_points", count("FrontNewPoints"));
      report.Set("mesh", "existing_points", count("FrontExistingPoints"));
      report.Set("mesh", "retries", count("FrontRetries"));
      report.Set("mesh", "ear_clipped", count("FrontEarClipped"));
      report.Set("mesh", "reopened", count("FrontReopened"));
      report.Set("mesh", "turn_repairs", count("FrontTurnRepairs"));
      report.Set("mesh", "fanned_holes", count("FrontFannedHoles"));
      report.Set("mesh", "patch_retries", count("FrontPatchRetries"));
      report.Set("mesh", "local_remeshed_patches", count("LocalRemeshedPatches"));
      report.Set("features", "suppressed_ridge_edges", count("SuppressedRidgeEdges"));
      report.Set("features", "narrow_strip_ridge_edges", count("NarrowStripRidgeEdges"));
      report.Set("features", "pruned_dangling_lines", count("PrunedDanglingLines"));
      report.Set("mesh", "dropped_dangling_lines", count("DroppedDanglingLines"));
      report.Set("mesh", "split_line_chords", count("LineSplitChords"));
      report.Set("mesh", "collapsed_short_lines", count("CollapsedShortLines"));
      report.Set("mesh", "dropped_jagged_corners", count("DroppedJaggedCorners"));
      report.Set("mesh", "vanished_sliver_patches", count("VanishedSliverPatches"));
      report.Set("mesh", "short_line_retries", count("ShortLineRetries"));
      report.Set("mesh", "dropped_inner_lines", count("DroppedInnerLines"));
      report.Set("mesh", "intersecting_patch_meshes", count("IntersectingPatchMeshes"));
      report.Set("mesh", "improvement_swaps", count("ImprovementSwaps"));
      report.Set("mesh", "improvement_moves", count("ImprovementMoves"));
      report.Set("mesh", "improvement_collapses", count("ImprovementCollapses"));
      report.Set("mesh", "improvement_line_moves", count("ImprovementLineMoves"));
      report.Set("mesh", "improvement_undone_moves", count("ImprovementUndoneMoves"));
      report.Set("mesh", "locator_walks", count("LocatorWalks"));
      report.Set("mesh", "locator_octree", count("LocatorOctree"));
      report.Set("mesh", "locator_brute_force", count("LocatorBruteForce"));
      report.Set("timings_s", "sizing", count("TimeSize"));
      report.Set("timings_s", "lines", count("TimeLines"));
      report.Set("timings_s", "mesh", count("TimeFront"));
      report.Set("timings_s", "improvement", count("TimeImprovement"));
      report.Set("timings_s", "assembly", count("TimeAssembly"));
      report.Set("timings_s", "recovery", count("TimeRecovery"));
      report.Set("timings_s", "fidelity", count("TimeFidelity"));
    }
    report.Set("timings_s", "read", readSeconds);
    report.Set("timings_s", "prepare", count("TimePrepare") + count("TimeHost"));
    report.Set(
      "timings_s", "features", count("TimeFeatures") + count("TimePatches") + count("TimeOutput"));
    report.Set("timings_s", "filter", filterSeconds);
    report.Set("timings_s", "write", writeSeconds);
    report.Set("timings_s", "total", total->GetElapsedTime());
    report.Set("timings_s", "detail_host", count("TimeHost"));
    report.Set("timings_s", "detail_patches", count("TimePatches"));
    report.Set("timings_s", "detail_output", count("TimeOutput"));
    report.Set(
      "system", "threads", static_cast<double>(vtkSMPTools::GetEstimatedNumberOfThreads()));
    report.Set("system", "smp_backend", vtkSMPTools::GetBackend() ? vtkSMPTools::GetBackend() : "");
    report.Set("system", "vtk_version", vtkVersion::GetVTKVersion());
    if (!report.Write(options.Report))
    {
      Fail("cannot write the report '" + options.Report + "'");
    }
  }
  return 0;
}
