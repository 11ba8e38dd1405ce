// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkDiscreteSurfaceRemesher
 * @brief regrids a triangulated surface with an advancing front on the host.
 *
 * vtkDiscreteSurfaceRemesher makes a new triangulation of a surface that is
 * only known as triangles, after R. Löhner, Regridding surface
 * triangulations, J. Comput. Phys. 126 (1996). The stages, in order:
 *
 * 1. feature recovery (as vtkSurfaceFeatureRecovery): the input prepared as a
 *    host triangulation, ridges, boundary, non-manifold, region and user
 *    lines, corners, and patches by flood fill;
 * 2. line discretisation: points along every line at the desired size, corners
 *    kept exactly, shared by every patch that a line bounds;
 * 3. an advancing front per patch, started from its discretised boundary (a
 *    closed patch is seeded with one triangle): best point from the desired
 *    size and the host normal, an existing nearby point preferred, crossing
 *    checks in the tangent plane, every new point projected onto its own
 *    patch of the host;
 * then, with RecoveryMode, surface recovery (§6): the new points move off
 *    the input's facets onto a recovered quadratic or cubic surface (or the
 *    closest input vertex), corners fixed, moves that would flip a triangle
 *    undone;
 * 4. assembly: the output points carry their host face and barycentric
 *    coordinates, so the input's point data is interpolated onto them and its
 *    cell data copied from the host face under each new triangle.
 *
 * Ridges, corners, boundaries and region borders are kept; without recovery
 * the new points lie on the input triangles. Output arrays:
 * cell `PatchId` (GeneratePatchIds), cell `HostFaceId` and point `HostFaceId`
 * and `HostBarycentric` (GenerateHostFaceIds), the input's point and cell
 * data. Field data carries the counts and the quality of the result
 * (`MeanQuality`, `MinimumAngle`, `MaximumAngle`, `LowQualityFraction`, ...).
 *
 * Output port 1 holds the feature lines of the new mesh: one polyline per
 * kept line, through the points of output 0 (its segments are edges of the
 * new mesh), with cell arrays `LineId`, `LineKind`, `Closed`, `Internal`,
 * `PatchA` and `PatchB` as vtkSurfaceFeatureRecovery's lines (the patches
 * are those of `PatchId`). Lines given up as smaller than the mesh can show
 * are not in it. These are the features the mesh keeps by construction,
 * also where the new triangles beside a ridge meet at less than the
 * feature angle (a ridge of a little more than the feature angle between
 * curved faces).
 *
 * @warning A patch that the front cannot close is an error naming the patch,
 * and the output is left empty. Cost grows with the number of new triangles;
 * the host locator walks from face to face and falls back to an octree.
 *
 * @sa vtkSurfaceFeatureRecovery vtkFeatureEdges vtkCellLocator
 */
#ifndef vtkDiscreteSurfaceRemesher_h
#define vtkDiscreteSurfaceRemesher_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for std::vector

class vtkDataSet;

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkDiscreteSurfaceRemesher
  : public vtkPolyDataAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkDiscreteSurfaceRemesher* New();
  vtkTypeMacro(vtkDiscreteSurfaceRemesher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /**
   * Target edge length of the new mesh, in the input's units. A value <= 0
   * uses RelativeEdgeLength times the bounding-box diagonal. Default 0.
   */
  vtkSetMacro(TargetEdgeLength, double);
  vtkGetMacro(TargetEdgeLength, double);
  ///@}

  ///@{
  /**
   * Target edge length as a fraction of the bounding-box diagonal, used when
   * TargetEdgeLength <= 0. Range (0, 1]. Default 0.02 (diagonal / 50).
   */
  vtkSetClampMacro(RelativeEdgeLength, double, 1e-6, 1.0);
  vtkGetMacro(RelativeEdgeLength, double);
  ///@}

  ///@{
  /**
   * Bounds of the edge length (absolute; 0 = no bound). Defaults 0.
   */
  vtkSetClampMacro(MinimumEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumEdgeLength, double);
  vtkSetClampMacro(MaximumEdgeLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumEdgeLength, double);
  ///@}

  ///@{
  /**
   * Feature recovery: ridge angle and corner angle (degrees, [0, 180],
   * defaults 30 and 45) and the name of an integer cell array whose borders
   * are lines (default none). See vtkSurfaceFeatureRecovery.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  vtkSetClampMacro(CornerAngle, double, 0.0, 180.0);
  vtkGetMacro(CornerAngle, double);
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  ///@}

  ///@{
  /**
   * The preparation, as in vtkSurfaceFeatureRecovery: DetectRidges (off
   * keeps only boundary, non-manifold, region and user lines; default on);
   * MergePoints and RelativeMergeTolerance (points closer than this times
   * the bounding-box diagonal are merged, range [0, 0.01], default on and
   * 1e-6); RepairOrientation (consistent faces across manifold edges,
   * default on).
   */
  vtkSetMacro(DetectRidges, bool);
  vtkGetMacro(DetectRidges, bool);
  vtkBooleanMacro(DetectRidges, bool);
  vtkSetMacro(MergePoints, bool);
  vtkGetMacro(MergePoints, bool);
  vtkBooleanMacro(MergePoints, bool);
  vtkSetClampMacro(RelativeMergeTolerance, double, 0.0, 0.01);
  vtkGetMacro(RelativeMergeTolerance, double);
  vtkSetMacro(RepairOrientation, bool);
  vtkGetMacro(RepairOrientation, bool);
  vtkBooleanMacro(RepairOrientation, bool);
  ///@}

  /**
   * Optional line cells marking extra feature edges (input port 1), as in
   * vtkSurfaceFeatureRecovery: each segment whose two ends lie on host
   * points joined by a host edge makes that edge a feature edge (a line of
   * the new mesh).
   */
  void SetFeatureEdgesConnection(vtkAlgorithmOutput* output);
  void SetFeatureEdgesData(vtkPolyData* lines);

  ///@{
  /**
   * Smallest angle (degrees) the front asks of a new triangle before it
   * relaxes. Range [1, 60]. Default 30.
   */
  vtkSetClampMacro(MinimumAngle, double, 1.0, 60.0);
  vtkGetMacro(MinimumAngle, double);
  ///@}

  ///@{
  /**
   * Rounds of mesh improvement after the front closes: each swaps edges
   * that bring valences closer to the ideal, moves interior points towards
   * the centre of their neighbours on the host surface and then swaps edges
   * (max-min angle); 0 keeps only the max-min swaps. Line and corner points
   * never move. Range [0, 20]. Default 3.
   */
  vtkSetClampMacro(SmoothingIterations, int, 0, 20);
  vtkGetMacro(SmoothingIterations, int);
  ///@}

  ///@{
  /**
   * Dangling ridges (ridge lines inside a patch with a free end, as noise
   * makes on scans and terrains) shorter than this many target edge lengths
   * are not kept as features: the new mesh could not show them. Lines that
   * separate patches, boundaries and user or region lines are always kept.
   * 0 keeps every line. Range [0, 100]. Default 2.
   */
  vtkSetClampMacro(DanglingLineLength, double, 0.0, 100.0);
  vtkGetMacro(DanglingLineLength, double);
  ///@}

  ///@{
  /**
   * Lines between two corners shorter than this fraction of the target edge
   * length (where a CAD sliver face meets two others, where two ridges almost
   * meet at one point) give up their one segment: their two corners become one
   * point of the new mesh, so that no needle sits on the segment. Every input
   * point of such a line stays within this distance of the merged corner,
   * also where two short lines in a row merge into one point. A
   * collapse that would change a patch's boundary loops is refused. 0 keeps
   * every line. Range [0, 0.5]. Default 0.2.
   */
  vtkSetClampMacro(ShortLineLength, double, 0.0, 0.5);
  vtkGetMacro(ShortLineLength, double);
  ///@}

  ///@{
  /**
   * The length, as a fraction of the target edge length, over which a line
   * must turn by more than CornerAngle at a point for that point to be a
   * corner (besides turning so at the point itself): the points of a
   * jagged boundary, as a scan's holes have, turn at every vertex and
   * hardly at all over a quarter of h, and as corners their lines keep
   * segments far shorter than h. 0 measures the turn at the point only.
   * Range [0, 1]. Default 0 (0.25 is a good value for scans).
   */
  vtkSetClampMacro(CornerTurnLength, double, 0.0, 1.0);
  vtkGetMacro(CornerTurnLength, double);
  ///@}

  ///@{
  /**
   * Patches (regions bounded by ridges) whose area is below this many
   * squared target edge lengths, and whose bounding box diagonal is below
   * twice the square root of that area (so a long narrow strip such as a
   * chamfer stays), are merged into their neighbours: the ridges
   * around them are not kept (noise on scans and terrains makes islands of a
   * few faces). Boundary, non-manifold, region and user lines are always
   * kept. 0 keeps every patch. Range [0, 100]. Default 0.25.
   */
  vtkSetClampMacro(SmallPatchArea, double, 0.0, 100.0);
  vtkGetMacro(SmallPatchArea, double);
  ///@}

  ///@{
  /**
   * Strips narrower than the mesh can show: a ridge line that runs within
   * this fraction of the target edge length of another line along its whole
   * length (a chamfer or a rounded rim far narrower than a triangle, a thin
   * plate's edge) is not kept, so the strip becomes one sharp edge of the
   * new mesh instead of a row of slivers; every point of the dropped ridge
   * stays within this distance of the line that is kept. Of the two
   * ridges, the less sharp goes; boundary, non-manifold, region and user
   * lines always stay. 0 keeps every line. Range [0, 0.5]. Default 0 (off:
   * measured on the shared data at 0.1, it helps thin rims of scans but
   * costs feature precision where the strip stays a crease inside the
   * merged patch, and the owl scan's front then fails to close).
   */
  vtkSetClampMacro(NarrowStripWidth, double, 0.0, 0.5);
  vtkGetMacro(NarrowStripWidth, double);
  ///@}

  ///@{
  /**
   * Adaptive size: where the input's own geometry needs it, the size drops
   * below the target (never below a tenth of it, nor below
   * MinimumEdgeLength) and grows back by at most SizeGradation per unit
   * distance: where the surface curves, an edge may turn it by at most
   * CurvatureAngle; where a line bends, its chords stay within h/20 of it.
   * Off (the default), the size is uniform. On, the mesh follows the
   * surface more closely (distance, sharp-edge recall and precision) at the
   * cost of more triangles and of edges shorter than the target.
   */
  vtkSetMacro(AdaptiveSize, bool);
  vtkGetMacro(AdaptiveSize, bool);
  vtkBooleanMacro(AdaptiveSize, bool);
  ///@}

  ///@{
  /**
   * Chord error: the largest distance, as a fraction of the target edge
   * length, by which the new mesh may leave the input where the input
   * curves (a triangle across a bump or a thin rounded part, a chord across
   * a bent line). Where triangles or line chords of the uniform size would
   * leave the input by more, the size drops there (never below a tenth of
   * the target, nor below MinimumEdgeLength) and grows back by at most
   * SizeGradation per unit distance; elsewhere it stays uniform. With
   * AdaptiveSize, the tighter of the two asks. 0 (the default) keeps the
   * size uniform everywhere; 0.1 keeps the mesh within about 0.1 h of a
   * curved input at a few per cent more triangles on most inputs (more on
   * scans whose detail is smaller than h). Range [0, 1].
   */
  vtkSetClampMacro(ChordError, double, 0.0, 1.0);
  vtkGetMacro(ChordError, double);
  ///@}

  ///@{
  /**
   * Size from the input's own data: the name of a one-component point
   * array of desired edge lengths (absolute, in the input's units: a size
   * from an error estimate, a distance field, a previous mesh's sizes).
   * Where it asks for less than the target edge length, the size drops to
   * it (never below a tenth of the target, nor below MinimumEdgeLength) and
   * grows back by at most SizeGradation per unit distance; the target is the
   * largest size. Points whose value is not a positive number ask for
   * nothing (a warning counts them). With AdaptiveSize or a ChordError, the
   * smallest of the sizes asked for wins. Empty or null (the default): none.
   * An array that the input does not have, or with more than one
   * component, is an error.
   */
  vtkSetStringMacro(SizeArrayName);
  vtkGetStringMacro(SizeArrayName);
  ///@}

  ///@{
  /**
   * Size from a background mesh (optional input port 2: any vtkDataSet, such
   * as a volume mesh of a previous solution or an image of a distance
   * field) and the name of its one-component point array of desired edge
   * lengths (absolute). The array is interpolated at the input's vertices
   * and at points about h/2 apart on its larger faces; where it asks for
   * less than the target, the size follows as with SizeArrayName. Parts of
   * the surface outside the background mesh keep the target. A background
   * mesh without BackgroundArrayName, or without that array, is an error.
   */
  void SetBackgroundMeshConnection(vtkAlgorithmOutput* output);
  void SetBackgroundMeshData(vtkDataSet* mesh);
  vtkSetStringMacro(BackgroundArrayName);
  vtkGetStringMacro(BackgroundArrayName);
  ///@}

  ///@{
  /**
   * Point sources of size: within `radius` of (x, y, z) the edge length is
   * at most `size` (absolute), and beyond it grows back by at most
   * SizeGradation per unit distance (never below a tenth of the target nor
   * MinimumEdgeLength); a radius below a quarter of the target counts as
   * that. A negative radius or a size that is not positive
   * is rejected with an error; a source that reaches no part of the
   * surface is a warning.
   */
  void AddSizeSource(double x, double y, double z, double radius, double size);
  void RemoveAllSizeSources();
  int GetNumberOfSizeSources() const { return static_cast<int>(this->SizeSources.size() / 5); }
  ///@}

  ///@{
  /**
   * Stretching: elements StretchFactor times longer along StretchDirection
   * (projected on the surface) than across it, as a CFD mesh along a flow or
   * a hull. The mesh is made isotropic on the surface squeezed by
   * 1 / StretchFactor along the direction and stretched back (see
   * vtkRemeshStretch): every size (target, bounds, sources, arrays,
   * background) is the length across; along the direction an edge is
   * StretchFactor times that. Points stay on the input's facets, data carry
   * over as without; ridges and corners are judged by their angles in the
   * input's space. The report's quality, band and distances are measured in
   * the squeezed space, where the elements should be equilateral. Factor
   * range [0.01, 100], 1 (the default) for none; a factor below 1 shortens
   * the edges along the direction. The direction must not be zero (an
   * error). Default direction (1, 0, 0).
   */
  vtkSetClampMacro(StretchFactor, double, 0.01, 100.0);
  vtkGetMacro(StretchFactor, double);
  vtkSetVector3Macro(StretchDirection, double);
  vtkGetVector3Macro(StretchDirection, double);
  ///@}

  ///@{
  /**
   * With AdaptiveSize: the largest angle, in degrees, by which the surface
   * may turn along one edge. Range [1, 90]. Default 20.
   */
  vtkSetClampMacro(CurvatureAngle, double, 1.0, 90.0);
  vtkGetMacro(CurvatureAngle, double);
  ///@}

  ///@{
  /**
   * With AdaptiveSize or a ChordError: how fast the size may grow with
   * distance (0.3: by 0.3 h over a distance h). Range [0.05, 2]. Default 0.3.
   */
  vtkSetClampMacro(SizeGradation, double, 0.05, 2.0);
  vtkGetMacro(SizeGradation, double);
  ///@}

  ///@{
  /**
   * Precision of the output points (vtkAlgorithm::DesiredOutputPrecision).
   * Default DEFAULT_PRECISION (that of the input).
   */
  vtkSetClampMacro(OutputPointsPrecision, int, SINGLE_PRECISION, DEFAULT_PRECISION);
  vtkGetMacro(OutputPointsPrecision, int);
  ///@}

  /// Values of RecoveryMode.
  enum RecoveryModes
  {
    RECOVERY_NONE = 0,
    RECOVERY_CLOSEST_POINT = 1,
    RECOVERY_QUADRATIC = 2,
    RECOVERY_CUBIC = 3
  };

  ///@{
  /**
   * Surface recovery after the front (paper §6): RECOVERY_NONE keeps the new
   * points on the input's triangles; RECOVERY_CLOSEST_POINT moves them onto
   * the closest input vertex of their kind (for an input much finer than the
   * new mesh); RECOVERY_QUADRATIC and RECOVERY_CUBIC onto a quadratic
   * (Hermite mid-side points) or cubic (PN) triangle recovered per input face
   * from ridge-aware vertex normals and line tangents. Corners never move;
   * a move that would flip or degenerate a triangle is undone. Default
   * RECOVERY_NONE. An invalid value is an error and leaves the mode as it was.
   */
  virtual void SetRecoveryMode(int mode);
  vtkGetMacro(RecoveryMode, int);
  void SetRecoveryModeToNone() { this->SetRecoveryMode(RECOVERY_NONE); }
  void SetRecoveryModeToClosestPoint() { this->SetRecoveryMode(RECOVERY_CLOSEST_POINT); }
  void SetRecoveryModeToQuadratic() { this->SetRecoveryMode(RECOVERY_QUADRATIC); }
  void SetRecoveryModeToCubic() { this->SetRecoveryMode(RECOVERY_CUBIC); }
  ///@}

  ///@{
  /**
   * Measure the sampled two-sided distance between the output and the input
   * (field data DistanceMaxOutToIn, DistanceMeanOutToIn, DistanceMaxInToOut,
   * DistanceMeanInToOut, the same divided by h with the suffix Relative,
   * and DistanceSamples). Costs about as much as the assembly. Default on.
   */
  vtkSetMacro(MeasureFidelity, bool);
  vtkGetMacro(MeasureFidelity, bool);
  vtkBooleanMacro(MeasureFidelity, bool);
  ///@}

  ///@{
  /**
   * Optional output arrays: cell `PatchId` (default on), and the host face
   * and barycentric coordinates of every point plus the host face of every
   * cell (`HostFaceId`, `HostBarycentric`; default off).
   */
  vtkSetMacro(GeneratePatchIds, bool);
  vtkGetMacro(GeneratePatchIds, bool);
  vtkBooleanMacro(GeneratePatchIds, bool);
  vtkSetMacro(GenerateHostFaceIds, bool);
  vtkGetMacro(GenerateHostFaceIds, bool);
  vtkBooleanMacro(GenerateHostFaceIds, bool);
  ///@}

protected:
  vtkDiscreteSurfaceRemesher();
  ~vtkDiscreteSurfaceRemesher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkDiscreteSurfaceRemesher(const vtkDiscreteSurfaceRemesher&) = delete;
  void operator=(const vtkDiscreteSurfaceRemesher&) = delete;

  bool ReportProgress(double fraction);

  double TargetEdgeLength = 0.0;
  double RelativeEdgeLength = 0.02;
  double MinimumEdgeLength = 0.0;
  double MaximumEdgeLength = 0.0;
  double FeatureAngle = 30.0;
  double CornerAngle = 45.0;
  char* RegionArrayName = nullptr;
  bool DetectRidges = true;
  bool MergePoints = true;
  double RelativeMergeTolerance = 1e-6;
  bool RepairOrientation = true;
  double MinimumAngle = 30.0;
  int SmoothingIterations = 3;
  double DanglingLineLength = 2.0;
  double ShortLineLength = 0.2;
  double CornerTurnLength = 0.0;
  double StretchFactor = 1.0;
  double StretchDirection[3] = { 1.0, 0.0, 0.0 };
  double SmallPatchArea = 0.25;
  double NarrowStripWidth = 0.0;
  bool AdaptiveSize = false;
  double ChordError = 0.0;
  char* SizeArrayName = nullptr;
  char* BackgroundArrayName = nullptr;
  std::vector<double> SizeSources; // x, y, z, radius, size per source
  double CurvatureAngle = 20.0;
  double SizeGradation = 0.3;
  int OutputPointsPrecision = DEFAULT_PRECISION;
  int RecoveryMode = RECOVERY_NONE;
  bool MeasureFidelity = true;
  bool GeneratePatchIds = true;
  bool GenerateHostFaceIds = false;
};

#endif
