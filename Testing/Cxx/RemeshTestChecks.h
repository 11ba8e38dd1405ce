// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RemeshTestChecks.h
 * @brief invariants checked on outputs, independent of the implementation.
 */
#ifndef RemeshTestChecks_h
#define RemeshTestChecks_h

#include "vtkAlgorithm.h"
#include "vtkCommand.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <string>
#include <vector>

namespace RemeshTestChecks
{
/// Counts ErrorEvent / WarningEvent of the objects it observes (watch a
/// filter's executive too: it reports a failed RequestData once more).
class MessageCounter : public vtkCommand
{
public:
  static MessageCounter* New() { return new MessageCounter; }
  void Execute(vtkObject*, unsigned long event, void* data) override;
  void Watch(vtkObject* object);
  int Errors = 0;
  int Warnings = 0;
  std::string First; ///< the first message seen
  std::string Last;
  std::string All; ///< every message, one per line
};

/// A single value of the output's field data (NumberOfPatches, ...); -1 if absent.
double Count(vtkPolyData* data, const char* name);

/// The triangle quality, 4 sqrt(3) A / (l1^2 + l2^2 + l3^2).
double TriangleQuality(const double a[3], const double b[3], const double c[3]);

/// One run of a filter: a deep copy of its first output and its messages.
struct Run
{
  vtkSmartPointer<vtkPolyData> Mesh;
  int Errors = 0;
  std::string Message;  ///< the first message seen
  std::string Messages; ///< all of them, one per line
  double Count(const char* name) const { return RemeshTestChecks::Count(this->Mesh, name); }
};

/// Updates `filter`, watching it and its executive for messages.
Run Update(vtkAlgorithm* filter);

/// "" if `surface` (with PatchId) and `lines` (on the same points) form a
/// valid decomposition: triangles only, every face in one patch (>= 0), no
/// two faces of different patches share an edge that is not on a line, and
/// every line starts and ends at a corner (point array Corner). Else the reason.
std::string CheckDecomposition(vtkPolyData* surface, vtkPolyData* lines);

/// True if every manifold edge of `surface` is used in opposite directions.
bool IsConsistentlyOriented(vtkPolyData* surface);

/// Number of edges of `surface` with exactly one face.
vtkIdType CountBoundaryEdges(vtkPolyData* surface);

/// Number of edges of `surface` with more than two faces.
vtkIdType CountNonManifoldEdges(vtkPolyData* surface);

/// The points of `surface`, 3 coordinates each (as vtkRemeshSelfIntersection
/// takes them).
std::vector<double> Coordinates(vtkPolyData* surface);
}

#endif
