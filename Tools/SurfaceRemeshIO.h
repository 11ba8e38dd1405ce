// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SurfaceRemeshIO.h
 * @brief reading and writing surfaces by file extension, with errors as text.
 *
 * VTK readers report problems through vtkOutputWindow and often still return
 * an (empty or partial) output. These helpers capture every message VTK
 * prints while they run and turn a failed read into one sentence naming the
 * file and the problem, so that the tool never writes silent garbage.
 */
#ifndef SurfaceRemeshIO_h
#define SurfaceRemeshIO_h

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string>
#include <vector>

class vtkDataSet;
class vtkPolyData;

namespace surface_remesh
{
/// Lower-case file format key from a path: "stl", "obj", "obj.gz", "ply",
/// "vtp", "vtk", or "" when the extension is not supported.
std::string FormatOf(const std::string& path);

/// True if `format` can be read / written.
bool CanRead(const std::string& format);
bool CanWrite(const std::string& format);

/// Messages VTK printed while a read or write ran (errors and warnings).
struct Messages
{
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

/// Installs a capturing vtkOutputWindow (once); Take() returns and clears
/// what was captured since the last call.
void CaptureVTKMessages();
Messages TakeVTKMessages();

/// Reads a surface. On failure returns nullptr and sets `error`.
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path, std::string& error);

/// Reads any dataset (a background mesh): VTK XML files (.vtu .vti .vts .vtr
/// .vtp), legacy .vtk, or a surface format. On failure returns nullptr and
/// sets `error`.
vtkSmartPointer<vtkDataSet> ReadDataSet(const std::string& path, std::string& error);

/// Writes a surface (binary where the format has it). False and `error` on failure.
bool WriteSurface(const std::string& path, vtkPolyData* data, std::string& error);
}

#endif
