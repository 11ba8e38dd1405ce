// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
// Feature recovery over every surface of the shared data folder: each must
// load and give a valid decomposition (files under defects/ may instead be
// rejected with an error message). Prints the counts per file.
#include "RemeshTestChecks.h"
#include "RemeshTestShapes.h"
#include "vtkDiscreteSurfaceRemesher.h"
#include "vtkRemeshSelfIntersection.h"
#include "vtkSurfaceFeatureRecovery.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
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

namespace
{
// `input` remeshed at `relative` times its diagonal, without the fidelity
// measure.
// The shared-data surface at `relative` (below the shared data folder) in
// `input`: the test is skipped when the file is absent and fails when it
// cannot be read; `input` stays null in both cases.
void ReadSharedSurface(const std::string& relative, vtkSmartPointer<vtkPolyData>& input)
{
  const std::filesystem::path file = std::filesystem::path(DSR_SHARED_DATA_DIR) / relative;
  if (!std::filesystem::is_regular_file(file))
  {
    GTEST_SKIP() << "no " << file;
  }
  input = RemeshTestShapes::Read(file.string());
  ASSERT_NE(input, nullptr) << file;
}

RemeshTestChecks::Run RemeshAt(
  vtkPolyData* input, double relative, bool adaptive = false, bool fidelity = false)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(input);
  remesher->SetRelativeEdgeLength(relative);
  remesher->SetAdaptiveSize(adaptive);
  remesher->SetMeasureFidelity(fidelity);
  return RemeshTestChecks::Update(remesher);
}

// As RemeshAt (uniform size, no fidelity), with `configure` setting more.
RemeshTestChecks::Run RemeshWith(vtkPolyData* input,
  double relative,
  const std::function<void(vtkDiscreteSurfaceRemesher*)>& configure)
{
  vtkNew<vtkDiscreteSurfaceRemesher> remesher;
  remesher->SetInputData(input);
  remesher->SetRelativeEdgeLength(relative);
  remesher->SetMeasureFidelity(false);
  configure(remesher);
  return RemeshTestChecks::Update(remesher);
}
}

TEST(SharedData, FootbonesStayEdgeManifold)
{
  // Small patches of the footbones scan that share all of their boundary
  // (two sheets of a flattened part) must not both take the same chord
  // between two of its points: four triangles would meet on it.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("medical/footbones_vtk.ply", input);
  if (!input)
  {
    return; // skipped or failed
  }
  for (double relative : { 0.01, 0.02 })
  {
    const RemeshTestChecks::Run result = RemeshAt(input, relative);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0)
      << "relative edge length " << relative;
  }
}

TEST(SharedData, WingTrailingEdgeIsMeshedByTheFront)
{
  // The wing's trailing edge is an internal line of its one patch, thinner
  // than h over several h: the holes left at it on either side must close
  // as holes of their own side (measured before: the front failed at both
  // sizes and the patch went to the local remesher, smallest angle 0.01).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("aero/wing_5degrees_openfoam.obj", input);
  if (!input)
  {
    return; // skipped or failed
  }
  for (double relative : { 0.01, 0.02 })
  {
    const RemeshTestChecks::Run result = RemeshAt(input, relative);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_EQ(result.Count("LocalRemeshedPatches"), 0) << "relative edge length " << relative;
    EXPECT_GE(result.Count("MinimumAngleAwayFromCorners"), 25.0)
      << "relative edge length " << relative;
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  }
}

TEST(SharedData, AdaptiveSizeResolvesTheCurvedPartsOfAShipHull)
{
  // The DTC hull at h = diagonal / 50: its bilge, bulb and stern curve
  // tighter than 2 h, so the uniform mesh cuts them (measured: input-to-
  // output distance 1.1 h at first, 0.32 h since the front's reopenings
  // rescale: its first try closes now) and their edges fold by more than 30
  // degrees.
  // With AdaptiveSize the mesh follows them (measured 0.04 h) and keeps to
  // the size it asks for (measured: 93% of edges in its band).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("marine/DTC_hull_openfoam.stl", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run uniform = RemeshAt(input, 0.02, false, true);
  const RemeshTestChecks::Run adaptive = RemeshAt(input, 0.02, true, true);
  ASSERT_EQ(uniform.Errors, 0) << uniform.Message;
  ASSERT_EQ(adaptive.Errors, 0) << adaptive.Message;
  EXPECT_GT(uniform.Count("DistanceMaxInToOutRelative"), 0.25);
  EXPECT_LT(adaptive.Count("DistanceMaxInToOutRelative"), 0.15);
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(adaptive.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(adaptive.Mesh));
  EXPECT_GT(adaptive.Count("EdgesInLocalBand"), 0.9); // measured 0.93
  EXPECT_GT(adaptive.Count("SizeCurvatureSources"), 0.0);
  EXPECT_GT(adaptive.Count("MeanQuality"), 0.96);

  // A chord error of 0.1 h refines only where the uniform mesh would cut
  // the hull by more (measured: 0.15 h from the input, 3178 triangles
  // against 2336 uniform and 9382 with AdaptiveSize).
  const RemeshTestChecks::Run chord = RemeshWith(input,
    0.02,
    [](vtkDiscreteSurfaceRemesher* remesher)
    {
      remesher->SetChordError(0.1);
      remesher->SetMeasureFidelity(true);
    });
  ASSERT_EQ(chord.Errors, 0) << chord.Message;
  EXPECT_LT(chord.Count("DistanceMaxInToOutRelative"), 0.25);
  EXPECT_EQ(chord.Count("SizeAdaptive"), 0.0);
  EXPECT_GT(chord.Count("SizeCurvatureSources"), 0.0);
  EXPECT_LT(chord.Mesh->GetNumberOfCells(), adaptive.Mesh->GetNumberOfCells());
  EXPECT_GT(chord.Mesh->GetNumberOfCells(), uniform.Mesh->GetNumberOfCells());
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(chord.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(chord.Mesh));
  EXPECT_GT(chord.Count("MeanQuality"), 0.96);
}

TEST(SharedData, NoChordPassesALinePointByOnTheFirstTry)
{
  // A chord between two front points that passes within 2% of its length
  // of a third one joined to both by live sides (the middle point of a
  // short stretch of front: on a scan at d/400, a line point 0.2% off the
  // chord) passes that point by; the fronts on both sides of it then left
  // those sides open. Before, only a chord within 0.1% of its length of a
  // front point was refused, and the aorta at d/50 was meshed again three
  // times, the last time at 0.85 of the size (measured: 4192 triangles,
  // 96.4% of edges in the band). Now the first try closes (measured: 3054
  // triangles, 99.8%).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("medical/aorta_vmtk.vtp", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.02);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Count("FrontPatchRetries"), 0.0);
  EXPECT_GT(result.Count("EdgesInBand"), 0.99);
  EXPECT_GT(result.Count("MeanQuality"), 0.985);
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(SharedData, AStuckSpotIsRemeshedAtAnotherSizeBeforeTheWholePatch)
{
  // Where a front stays stuck, the triangles round the spot are removed and
  // the front advances again there. From the second such round on, the
  // region is remeshed at the sizes the whole-patch retries use (0.85,
  // 1.08, ...), so the spot gets another size before the whole patch does.
  // Before, the bumper's main patch closed only on the fourth whole-patch
  // try, at 0.85 of the size (measured at d/50: 3 retries, 3205 triangles,
  // 91.9% of edges in the band), and the wing at d/100 on the third
  // (measured: 2 retries). Now both close on the first try (measured: the
  // bumper 2445 triangles, 97.9% in the band).
  const std::pair<const char*, double> cases[] = {
    { "forming/blow_molding_bumper_step9.vtp", 0.02 }, { "aero/wing_5degrees_openfoam.obj", 0.01 }
  };
  for (const auto& [name, relative] : cases)
  {
    SCOPED_TRACE(name);
    vtkSmartPointer<vtkPolyData> input;
    ReadSharedSurface(name, input);
    if (!input)
    {
      return; // skipped or failed
    }
    const RemeshTestChecks::Run result = RemeshAt(input, relative);
    ASSERT_EQ(result.Errors, 0) << result.Message;
    EXPECT_EQ(result.Count("FrontPatchRetries"), 0.0);
    EXPECT_GT(result.Count("EdgesInBand"), 0.95);
    EXPECT_GT(result.Count("MeanQuality"), 0.965);
    EXPECT_EQ(result.Count("LocalRemeshedPatches"), 0);
    EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  }
}

TEST(SharedData, ALargeScanGivesUpAStuckInnerRidgeBeforeItIsMeshedAgain)
{
  // A scan is one patch; at a fine size, where an inner ridge runs beside
  // another line about h/2 away, the front gets stuck. Before, the whole
  // scan was meshed again three times at other sizes, and then the ridges
  // were given up anyway (measured on igea at d/200: 3 retries, 4 ridges
  // given up, 4.5 s). On a patch of more than 50 k triangles they are given
  // up after the first try now (measured: no retry, 3 ridges, 2.3 s).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("scan/igea.ply", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.005);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Count("FrontPatchRetries"), 0.0);
  EXPECT_GE(result.Count("DroppedInnerLines"), 1);
  EXPECT_LE(result.Count("DroppedInnerLines"), 10);
  EXPECT_GT(result.Mesh->GetNumberOfCells(), 70000);
  EXPECT_GT(result.Count("EdgesInBand"), 0.99);
  EXPECT_GT(result.Count("MeanQuality"), 0.99);
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(SharedData, AClosedFrontWithATurnedTriangleIsRepairedRoundIt)
{
  // A front that closes with a few triangles turned over (facing against
  // the surface) has the triangles round them removed and advances again
  // there. Before, such a patch was meshed again at other sizes and then
  // from its host faces: the bathymetry at d/100 had one patch meshed from
  // its host faces (measured: mean q 0.966, 97.0% of edges in the band), and
  // a scan of one patch at d/800 (igea, 1.4 M triangles) took 240 s instead
  // of 24 s. Now no patch is (measured: 2 repairs, mean q 0.976, 98.3%).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("geo/gebco_bathymetry_55cl_vtk.stl", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.01);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GE(result.Count("FrontTurnRepairs"), 1.0);
  EXPECT_EQ(result.Count("LocalRemeshedPatches"), 0);
  EXPECT_GT(result.Count("MeanQuality"), 0.97);
  EXPECT_GT(result.Count("EdgesInBand"), 0.975);
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(SharedData, ALastHoleWithoutCleanEarsIsClosedAsAFan)
{
  // The foot bones at d/50: the fronts of two patches left small holes round
  // pinched and folded spots whose ears needed chords already meshed; both
  // patches were meshed again at other sizes, then from their host faces
  // (measured: 29 whole-patch retries, 2 such patches). Now such a hole is
  // split at its pinches and closed as fans round new points (measured:
  // 19 retries, none from the host faces).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("medical/footbones_vtk.ply", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.02);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GE(result.Count("FrontFannedHoles"), 1.0);
  EXPECT_EQ(result.Count("LocalRemeshedPatches"), 0);
  EXPECT_LE(result.Count("FrontPatchRetries"), 24.0);
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(SharedData, AFanThatChangesAPatchsTopologyMarksItsSpotAsStuck)
{
  // Suzanne at d/50: a small patch's front closes only with fans across a
  // pinch, which leaves its mesh with Euler characteristic -2 instead of 0.
  // Such a refused mesh now names the fans' line points as where the front
  // got stuck, so the inner line there is given up as for an open front;
  // before, the patch went through every size retry to its host faces
  // (measured: 9 whole-patch retries, 1 patch from its host faces; now 6
  // and none, one inner line given up).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("defects/suzanne.obj", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.02);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Count("LocalRemeshedPatches"), 0);
  EXPECT_GE(result.Count("DroppedInnerLines"), 1.0);
  EXPECT_LE(result.Count("FrontPatchRetries"), 7.0);
}

TEST(SharedData, NoTriangleRunsAlongALineFromTheOtherSide)
{
  // A triangle may run along a line edge only the way the patch's own side
  // of it does (a triangle across a line that bounds the patch once had
  // left a live side running the wrong way along it). Without that rule
  // the owl scan at d/100 was meshed again at another size (measured: 1
  // whole-patch retry); with it, its first try closes.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("scan/owl_photogrammetry_vtk.vtp", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.01);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Count("FrontPatchRetries"), 0.0);
  EXPECT_EQ(result.Count("LocalRemeshedPatches"), 0);
  EXPECT_GT(result.Count("MeanQuality"), 0.98);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(SharedData, InnerRidgesOfAScanAreGivenUpRatherThanTheFront)
{
  // The camel head scan is one patch with noisy ridges inside it. The front
  // gets stuck at a few of them; before, the whole scan was then meshed from
  // its host faces (measured at d/50: mean quality 0.956, 95% of edges in
  // the band). Now those inner lines are given up and the front closes
  // (measured: 3 lines, mean quality 0.979, 98.7% in the band).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("scan/camelhead_libigl.ply", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.02);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Count("LocalRemeshedPatches"), 0);
  EXPECT_GE(result.Count("DroppedInnerLines"), 1);
  EXPECT_LE(result.Count("DroppedInnerLines"), 10);
  EXPECT_NE(result.Message.find("inner line"), std::string::npos) << result.Message;
  EXPECT_GT(result.Count("MeanQuality"), 0.97);
  EXPECT_GT(result.Count("EdgesInBand"), 0.97);
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(SharedData, NoPatchTakesAnEdgeOfAnotherPatchsLine)
{
  // The foot bones scan at d/50 with DanglingLineLength 1: a patch that
  // closed its front without 8 of its inner lines took a triangle across a
  // line between two other patches, whose two ends were corners on its own
  // boundary. That line edge had four triangles (the same triangle in two
  // patches, turned), and the output's Euler characteristic was one more
  // than the input's, with a warning that blamed a pinch (measured). A
  // patch's triangles may now use no edge of a line that does not bound it.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("medical/footbones_vtk.ply", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result =
    RemeshWith(input, 0.02, [](vtkDiscreteSurfaceRemesher* r) { r->SetDanglingLineLength(1.0); });
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
  EXPECT_EQ(result.Messages.find("The remeshed surface has Euler characteristic"), std::string::npos)
    << result.Messages;
}

TEST(SharedData, TheTwoSheetsOfAFlattenedPartDoNotOverlap)
{
  // x43's fins end in flattened tips where two patches (the fin's two
  // sheets, or a sheet and the strip along its edge) meet along all of a
  // small boundary. Measured before, at d/50: with feature angle 45 a sheet's
  // front closed across the strip by clipping ears of three line points
  // that lie along the strip, not the sheet (32 edges on four triangles, 22
  // triangles twice); with feature angle 20 a sheet meshed from its host
  // faces took the chord the other sheet had taken (2 such edges, at d/100
  // 2 as well). A triangle of three line points must now lie along its own
  // patch, and a mesh from the host faces may not take a taken chord.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("aero/x43_hypervehicle.stl", input);
  if (!input)
  {
    return; // skipped or failed
  }
  for (const double angle : { 20.0, 45.0 })
  {
    const RemeshTestChecks::Run result =
      RemeshWith(input, 0.02, [&](vtkDiscreteSurfaceRemesher* r) { r->SetFeatureAngle(angle); });
    ASSERT_EQ(result.Errors, 0) << angle << ": " << result.Message;
    EXPECT_EQ(RemeshTestChecks::CountNonManifoldEdges(result.Mesh), 0) << angle;
    EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh)) << angle;
    EXPECT_EQ(result.Messages.find("overlap"), std::string::npos) << angle << ": " << result.Messages;
  }
}

TEST(SharedData, APatchMeshWhoseTrianglesCrossIsRefusedOrNamed)
{
  // The DTC hull with every dangling ridge kept (DanglingLineLength 0): the
  // front of its hull patch closes only by clipping ears off holes at the
  // ridges' free ends, and those triangles crossed others (measured: 6
  // pairs, no message). A patch mesh made that way (or from the host faces)
  // is now checked; one whose triangles cross, on host faces that do not,
  // is meshed another way, and only when no other way closes is it kept,
  // with a warning that names the patch. The hull's input does not
  // intersect itself, so no patch of the output may either, but those named.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("marine/DTC_hull_openfoam.stl", input);
  if (!input)
  {
    return; // skipped or failed
  }
  // At h = d/83: at d/100 the front has closed without crossing since the
  // angle of visibility follows the curvature (vtkRemeshVisibility).
  const RemeshTestChecks::Run result =
    RemeshWith(input, 0.012, [](vtkDiscreteSurfaceRemesher* r) { r->SetDanglingLineLength(0.0); });
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GE(result.Count("IntersectingPatchMeshes"), 1.0); // measured 1
  std::set<vtkIdType> named;
  const std::string kept = "intersecting triangles is kept";
  for (std::size_t at = result.Messages.find(kept); at != std::string::npos;
       at = result.Messages.find(kept, at + 1))
  {
    const std::size_t patch = result.Messages.rfind("Patch ", at);
    ASSERT_NE(patch, std::string::npos) << result.Messages;
    named.insert(std::stoll(result.Messages.substr(patch + 6)));
  }
  vtkPolyData* mesh = result.Mesh;
  vtkDataArray* patchIds = mesh->GetCellData()->GetArray("PatchId");
  ASSERT_NE(patchIds, nullptr);
  std::map<vtkIdType, std::vector<vtkIdType>> patchTriangles;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    mesh->GetCellPoints(cell, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    auto& list = patchTriangles[static_cast<vtkIdType>(patchIds->GetTuple1(cell))];
    list.insert(list.end(), { ids->GetId(0), ids->GetId(1), ids->GetId(2) });
  }
  const std::vector<double> points = RemeshTestChecks::Coordinates(mesh);
  for (const auto& patch : patchTriangles)
  {
    if (!named.count(patch.first))
    {
      EXPECT_EQ(vtkRemeshSelfIntersection().Execute(points, patch.second).Pairs, 0)
        << "patch " << patch.first << ", not named in: " << result.Messages;
    }
  }
}

TEST(SharedData, EveryPatchOfTheDefectiveTrumpetIsMeshed)
{
  // defects/trumpet_vtk.obj at h = diagonal/50 (overlapping, self-
  // intersecting parts) gave an error and an empty output: a small patch
  // whose front fails had a host vertex on one of its lines whose two line
  // points an inner edge joined already, so no collapse of it into a line
  // point kept the link condition and the orientation. The local remesher
  // now swaps what blocks the collapse away first. Then one patch came out
  // without a single triangle and no message: its front's sides all met
  // their reverses. Such a front is now refused like one that cannot close.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("defects/trumpet_vtk.obj", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.02);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  ASSERT_GT(result.Mesh->GetNumberOfCells(), 0);
  EXPECT_EQ(result.Mesh->GetNumberOfPolys(), result.Mesh->GetNumberOfCells());
  // Every patch of the input is in the output.
  vtkDataArray* patchIds = result.Mesh->GetCellData()->GetArray("PatchId");
  ASSERT_NE(patchIds, nullptr);
  std::set<vtkIdType> patches;
  for (vtkIdType cell = 0; cell < result.Mesh->GetNumberOfCells(); ++cell)
  {
    patches.insert(static_cast<vtkIdType>(patchIds->GetTuple1(cell)));
  }
  EXPECT_EQ(static_cast<double>(patches.size()), result.Count("NumberOfPatches"));
}

TEST(SharedData, TheNonOrientablePartsOfTheTruckAreMeshed)
{
  // defects/truck_libigl.obj: 63 manifold edges whose two faces disagree in
  // orientation whatever the repair does. They are lines now, so that each
  // patch is orientable; before, the front of a 966-face patch across them
  // could not close and the whole surface failed (measured at d/50).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("defects/truck_libigl.obj", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshAt(input, 0.02);
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GT(result.Count("NonOrientableEdges"), 0.0);
  EXPECT_GT(result.Mesh->GetNumberOfCells(), 0);
  EXPECT_EQ(result.Mesh->GetNumberOfPolys(), result.Mesh->GetNumberOfCells());
}

TEST(SharedData, ALineSlidePastAThinPartIsUndone)
{
  // The Netgen plane at d/50 with a chord error of 0.2: where the front
  // meshes a thin part from its host faces, line points slid along their
  // lines made 9 pairs of triangles intersect (measured before the guard;
  // since slides no longer count the fixed angle at a line neighbour, the
  // points there move elsewhere and none needs undoing). The X-43 at d/50,
  // thin everywhere, still has slides that the guard puts back (186).
  vtkSmartPointer<vtkPolyData> plane, x43;
  ReadSharedSurface("aero/plane_netgen.stl", plane);
  ReadSharedSurface("aero/x43_hypervehicle.stl", x43);
  if (!plane || !x43)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result =
    RemeshWith(plane, 0.02, [](vtkDiscreteSurfaceRemesher* r) { r->SetChordError(0.2); });
  ASSERT_EQ(result.Errors, 0) << result.Message;
  vtkPolyData* mesh = result.Mesh;
  const std::vector<double> points = RemeshTestChecks::Coordinates(mesh);
  std::vector<vtkIdType> triangles;
  vtkNew<vtkIdList> ids;
  for (vtkIdType cell = 0; cell < mesh->GetNumberOfCells(); ++cell)
  {
    mesh->GetCellPoints(cell, ids);
    ASSERT_EQ(ids->GetNumberOfIds(), 3);
    triangles.insert(triangles.end(), { ids->GetId(0), ids->GetId(1), ids->GetId(2) });
  }
  EXPECT_EQ(vtkRemeshSelfIntersection().Execute(points, triangles).Pairs, 0);
  const RemeshTestChecks::Run thin = RemeshWith(x43, 0.02, [](vtkDiscreteSurfaceRemesher*) {});
  ASSERT_EQ(thin.Errors, 0) << thin.Message;
  EXPECT_GT(thin.Count("ImprovementUndoneMoves"), 0.0);
}

TEST(SharedData, AFineScanIsNotCutOffByTheLocalRemeshersTriangleLimit)
{
  // igea at d/50 with small-patch area 0: its one patch goes to the local
  // remesher, which starts from 268 558 host faces, more than ten times
  // what the patch's area asks for at d/50 (223 797). The limit on the
  // triangles it may make is at least twice the host faces, so the
  // collapses thin the scan out instead of the patch failing (measured with
  // the area alone: "grew past 223797 triangles", no output).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("scan/igea.ply", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result =
    RemeshWith(input, 0.02, [](vtkDiscreteSurfaceRemesher* r) { r->SetSmallPatchArea(0.0); });
  EXPECT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Messages.find("grew past"), std::string::npos) << result.Messages;
  EXPECT_GT(result.Mesh->GetNumberOfCells(), 0);
}

TEST(SharedData, ANarrowStripIsNotDroppedWhereALineWouldBeLeftInsideOnePatch)
{
  // The CAD fixture at d/100 with a narrow-strip width of 0.1 h: ridges of
  // strips whose two patches share another line as well would join the
  // patches and leave that line inside one; the front could not close round
  // three such inner lines, gave them up and bridged the hole with a fan of
  // triangles 7 h long (measured without the check: output 2.49 h from the
  // input, and the warning "could not close round 3 inner line(s)").
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("cad/fixture_vtk.stl", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result =
    RemeshWith(input, 0.01, [](vtkDiscreteSurfaceRemesher* r) { r->SetNarrowStripWidth(0.1); });
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_EQ(result.Messages.find("could not close round"), std::string::npos) << result.Messages;
  EXPECT_LT(result.Count("DistanceMaxOutToInRelative"), 0.5);
}

TEST(SharedData, SwapsAfterTheLineSlidesOpenTheCapsTheyLeave)
{
  // The fran scan at d/100: line points slid between two lines that leave
  // a corner close together, and the round of moves after the slides left
  // a cap of 135.9 degrees (measured before) whose longest edge a swap
  // opens (its neighbour lies in the same plane). A swap pass after the
  // slides brings the largest angle to 114 degrees.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("scan/fran_cut_vtk.vtp", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshWith(input, 0.01, [](vtkDiscreteSurfaceRemesher*) {});
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_LT(result.Count("MaximumAngle"), 130.0);
  EXPECT_GT(result.Count("ImprovementLineMoves"), 0.0);
}

TEST(SharedData, CornersOfShortLinesMergeOnAScan)
{
  // The owl scan at d/50 has dozens of lines shorter than a fifth of h
  // between two corners (ridges of the scan that almost meet): each made
  // needles on both of its patches (measured without: mean quality 0.973,
  // 1.0% of triangles below q 0.5, 94.5% of edges in the band). With their
  // corners merged: 0.980, 0.4% and 96.6%.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("scan/owl_photogrammetry_vtk.vtp", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshWith(input, 0.02, [](vtkDiscreteSurfaceRemesher*) {});
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GT(result.Count("CollapsedShortLines"), 10.0);
  EXPECT_GT(result.Count("MeanQuality"), 0.978);
  EXPECT_LT(result.Count("LowQualityFraction"), 0.006);
  EXPECT_GT(result.Count("EdgesInBand"), 0.955);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(SharedData, APatchThatAMergedCornerLeavesUnmeshableIsMeshedWithItsLines)
{
  // The truck at d/50 with ShortLineLength 0.5 (its largest): a patch whose
  // corners merged could then be meshed neither by the front nor from its
  // host faces ("Cannot remesh patch ...", measured without the retry).
  // Everything is meshed again with the lines round that patch kept.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("defects/truck_libigl.obj", input);
  if (!input)
  {
    return; // skipped or failed
  }
  // The progress never goes back, also across the second meshing.
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback(
    [](vtkObject* caller, unsigned long, void* data, void*)
    {
      static_cast<std::vector<double>*>(data)->push_back(
        static_cast<vtkAlgorithm*>(caller)->GetProgress());
    });
  const RemeshTestChecks::Run result = RemeshWith(input,
    0.02,
    [&](vtkDiscreteSurfaceRemesher* r)
    {
      r->SetShortLineLength(0.5);
      r->AddObserver(vtkCommand::ProgressEvent, onProgress);
    });
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GE(result.Count("ShortLineRetries"), 1.0);
  EXPECT_GT(result.Count("CollapsedShortLines"), 0.0);
  ASSERT_FALSE(progress.empty());
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
}

TEST(SharedData, ASliverIsSwappedAgainstTheHostNormals)
{
  // The bunny at d/50 kept a cap of 133.1 degrees (measured before) next to
  // a sliver whose swap the dihedral test refused: a sliver's own normal is
  // noise at its scale. Judged against the host normals under its four
  // points, the pair is swapped, and the largest angle is 122.5 degrees.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("scan/stanford_bunny_vtk.ply", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshWith(input, 0.02, [](vtkDiscreteSurfaceRemesher*) {});
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_LT(result.Count("MaximumAngle"), 130.0);
}

TEST(SharedData, APatchThatAMergedCornerLeavesMeshedOnlyWithAWarningIsMeshedWithItsLines)
{
  // The owl at d/50 with every small patch kept (SmallPatchArea 0): a patch
  // of one host face whose corners merged was meshed only from its host
  // faces, over an edge that a patch before it had taken, with a warning;
  // four edges had three triangles and the Euler characteristic was 0 where
  // the input's is -2 (measured). A warned patch with a merged corner is
  // meshed again like a failed one, with its lines kept.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("scan/owl_photogrammetry_vtk.vtp", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result =
    RemeshWith(input, 0.02, [](vtkDiscreteSurfaceRemesher* r) { r->SetSmallPatchArea(0.0); });
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GE(result.Count("ShortLineRetries"), 1.0);
  EXPECT_EQ(result.Messages.find("Euler characteristic"), std::string::npos) << result.Messages;
  EXPECT_EQ(result.Messages.find("overlaps"), std::string::npos) << result.Messages;
}

TEST(SharedData, ShortInnerLinesMergeBesideAPatchMeshedFromItsHostFaces)
{
  // The plane at d/100: two inner lines of 0.027 h between corners, inside
  // the fuselage's patch, made needles (measured before: largest angle
  // 166.2 degrees, 0.203% of triangles below q 0.5). That patch is meshed
  // from its host faces with or without merges, with a warning that its
  // front could not close: a valid mesh, so it is not meshed again and the
  // merges stay (measured before this distinction: one retry, no merge).
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("aero/plane_netgen.stl", input);
  if (!input)
  {
    return; // skipped or failed
  }
  const RemeshTestChecks::Run result = RemeshWith(input, 0.01, [](vtkDiscreteSurfaceRemesher*) {});
  ASSERT_EQ(result.Errors, 0) << result.Message;
  EXPECT_GE(result.Count("CollapsedShortLines"), 2.0);
  EXPECT_EQ(result.Count("ShortLineRetries"), 0.0);
  EXPECT_GE(result.Count("LocalRemeshedPatches"), 1.0);
  // The warning says why the front failed: sides it could not close (not
  // the check of a closed front, which an open one must not reach).
  EXPECT_NE(result.Messages.find("front side(s) could not be closed"), std::string::npos)
    << result.Messages;
  EXPECT_LT(result.Count("MaximumAngle"), 160.0);
  EXPECT_LE(result.Count("LowQualityFraction"), 0.002);
  EXPECT_TRUE(RemeshTestChecks::IsConsistentlyOriented(result.Mesh));
}

TEST(SharedData, AStretchedRecoveryJudgesFlipsInTheInputsSpace)
{
  // Footbones at d/50 stretched 3 times along x: a quadratic recovery move
  // turned one triangle's normal by less than 90 degrees in the squeezed
  // space and by more in the input's (measured: 1 flipped triangle against
  // the mesh without recovery). The recovery's checks compare normals in
  // the input's space now: none flips.
  vtkSmartPointer<vtkPolyData> input;
  ReadSharedSurface("medical/footbones_vtk.ply", input);
  if (!input)
  {
    return; // skipped or failed
  }
  auto remesh = [&](int mode)
  {
    return RemeshWith(input,
      0.02,
      [mode](vtkDiscreteSurfaceRemesher* r)
      {
        r->SetStretchFactor(3.0);
        r->SetRecoveryMode(mode);
      });
  };
  const RemeshTestChecks::Run flat = remesh(vtkDiscreteSurfaceRemesher::RECOVERY_NONE);
  const RemeshTestChecks::Run curved = remesh(vtkDiscreteSurfaceRemesher::RECOVERY_QUADRATIC);
  ASSERT_EQ(flat.Errors, 0) << flat.Message;
  ASSERT_EQ(curved.Errors, 0) << curved.Message;
  ASSERT_EQ(flat.Mesh->GetNumberOfCells(), curved.Mesh->GetNumberOfCells());
  EXPECT_GT(curved.Count("RecoveryMovedPoints"), 300.0);
  vtkIdType flips = 0;
  vtkNew<vtkIdList> a, b;
  for (vtkIdType c = 0; c < flat.Mesh->GetNumberOfCells(); ++c)
  {
    flat.Mesh->GetCellPoints(c, a);
    curved.Mesh->GetCellPoints(c, b);
    double n[2][3];
    for (int m = 0; m < 2; ++m)
    {
      vtkPolyData* mesh = m == 0 ? flat.Mesh : curved.Mesh;
      vtkIdList* ids = m == 0 ? a.Get() : b.Get();
      double p[3], q[3], r[3], u[3], v[3];
      mesh->GetPoint(ids->GetId(0), p);
      mesh->GetPoint(ids->GetId(1), q);
      mesh->GetPoint(ids->GetId(2), r);
      vtkMath::Subtract(q, p, u);
      vtkMath::Subtract(r, p, v);
      vtkMath::Cross(u, v, n[m]);
    }
    flips += vtkMath::Dot(n[0], n[1]) <= 0.0 ? 1 : 0;
  }
  EXPECT_EQ(flips, 0);
}
