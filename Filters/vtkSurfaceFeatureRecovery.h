// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkSurfaceFeatureRecovery
 * @brief recovers the ridges, corners, lines and patches of a triangulated surface.
 *
 * vtkSurfaceFeatureRecovery is the first stage of vtkDiscreteSurfaceRemesher
 * (R. Löhner, Regridding surface triangulations, §2), usable on its own. It
 * prepares the input as a host triangulation (polygons and strips are split
 * into triangles, coincident points merged, zero-area and duplicate faces
 * dropped, face orientation made consistent) and then finds:
 *
 * - feature edges: ridges, whose two face normals differ by more than
 *   FeatureAngle (an inconsistently wound neighbour does not fake one);
 *   boundary edges (one face) and non-manifold edges (three or more faces),
 *   always; borders between faces with different values of the integer cell
 *   array named RegionArrayName; and the edges of an optional second input of
 *   line cells (user feature edges);
 * - corners: points on exactly one feature edge, on more than two, on two that
 *   turn by more than CornerAngle or are of different kinds, and non-manifold
 *   points; a closed loop of feature edges without a corner gets one at its
 *   smallest point id;
 * - discrete lines: chains of feature edges between corners;
 * - patches: faces reached from one another across smooth edges, each with its
 *   ordered boundary loops.
 *
 * Output 0 is the prepared surface (triangles only) with the cell arrays
 * `PatchId` and `InputCellId` and the input's cell data (from the cell each
 * triangle came from), the point array `Corner` (0 for a non-corner, else the
 * vtkRemeshCornerReason bits) and the input's point data. Output 1 holds the
 * lines as polylines on the same points, with cell arrays `LineId`, `LineKind`
 * (1 ridge, 2 boundary, 3 non-manifold, 4 region, 5 user), `Closed`,
 * `Internal` (the line lies inside one patch) and `PatchA`/`PatchB` (the first
 * two patches beside it, -1 for none). Both outputs carry field data with the
 * counts (`NumberOfPatches`, `NumberOfCorners`, ...), and output 0 the seconds
 * each stage took (`Time...`).
 *
 * @warning Vertex and line cells of the input are put aside with a warning.
 * Faces that use a point with a NaN or infinite coordinate are dropped with a
 * warning that says how many. A named region array that is missing, or an
 * input without any usable triangle, is an error and leaves the outputs empty.
 *
 * @sa vtkFeatureEdges vtkDiscreteSurfaceRemesher
 */
#ifndef vtkSurfaceFeatureRecovery_h
#define vtkSurfaceFeatureRecovery_h

#include "vtkDiscreteSurfaceRemesherFiltersModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class VTKDISCRETESURFACEREMESHERFILTERS_EXPORT vtkSurfaceFeatureRecovery
  : public vtkPolyDataAlgorithm
{
public:
  ///@{
  /**
   * Standard methods for instantiation, type information, and printing.
   */
  static vtkSurfaceFeatureRecovery* New();
  vtkTypeMacro(vtkSurfaceFeatureRecovery, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;
  ///@}

  ///@{
  /**
   * Angle (degrees) between the normals of two faces sharing an edge above
   * which the edge is a ridge. Range [0, 180]. Default 30.
   */
  vtkSetClampMacro(FeatureAngle, double, 0.0, 180.0);
  vtkGetMacro(FeatureAngle, double);
  ///@}

  ///@{
  /**
   * Angle (degrees) by which a line may turn at a point before the point is a
   * corner. Range [0, 180]. Default 45.
   */
  vtkSetClampMacro(CornerAngle, double, 0.0, 180.0);
  vtkGetMacro(CornerAngle, double);
  ///@}

  ///@{
  /**
   * Mark ridges from the feature angle. Off keeps only boundary, non-manifold,
   * region and user lines. Default on.
   */
  vtkSetMacro(DetectRidges, bool);
  vtkGetMacro(DetectRidges, bool);
  vtkBooleanMacro(DetectRidges, bool);
  ///@}

  ///@{
  /**
   * Merge points closer than RelativeMergeTolerance times the bounding-box
   * diagonal. Range [0, 0.01]; 0 merges exactly coincident points only.
   * Default 1e-6. MergePoints off keeps the input's points as they are.
   */
  vtkSetClampMacro(RelativeMergeTolerance, double, 0.0, 0.01);
  vtkGetMacro(RelativeMergeTolerance, double);
  vtkSetMacro(MergePoints, bool);
  vtkGetMacro(MergePoints, bool);
  vtkBooleanMacro(MergePoints, bool);
  ///@}

  ///@{
  /**
   * Make the face orientation consistent across manifold edges (per
   * component, the orientation of the larger area wins). Default on.
   */
  vtkSetMacro(RepairOrientation, bool);
  vtkGetMacro(RepairOrientation, bool);
  vtkBooleanMacro(RepairOrientation, bool);
  ///@}

  ///@{
  /**
   * Name of an integer cell array of the input whose borders become lines
   * (STL solid labels, CFD patch ids, segmentation labels). Empty (default):
   * none. A name that the input lacks is an error.
   */
  vtkSetStringMacro(RegionArrayName);
  vtkGetStringMacro(RegionArrayName);
  ///@}

  /**
   * Optional line cells marking extra feature edges (input port 1). Each line
   * segment whose two ends lie on host points (within the merge tolerance)
   * joined by a host edge makes that edge a feature edge.
   */
  void SetFeatureEdgesConnection(vtkAlgorithmOutput* output);
  void SetFeatureEdgesData(vtkPolyData* lines);

protected:
  vtkSurfaceFeatureRecovery();
  ~vtkSurfaceFeatureRecovery() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request,
    vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

private:
  vtkSurfaceFeatureRecovery(const vtkSurfaceFeatureRecovery&) = delete;
  void operator=(const vtkSurfaceFeatureRecovery&) = delete;

  bool ReportProgress(double fraction);

  double FeatureAngle = 30.0;
  double CornerAngle = 45.0;
  bool DetectRidges = true;
  double RelativeMergeTolerance = 1e-6;
  bool MergePoints = true;
  bool RepairOrientation = true;
  char* RegionArrayName = nullptr;
};

#endif
