// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshBackgroundSize.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProbeFilter.h"
#include "vtkRemeshHostSurface.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
// `values`, the array of desired edge lengths called `what` 'name', is one
// with one component; `missing` says why not where there is none.
vtkRemeshStatus CheckSizeArray(vtkDataArray* values,
  const std::string& what,
  const std::string& name,
  const std::string& missing)
{
  if (!values)
  {
    return { false, missing };
  }
  if (values->GetNumberOfComponents() != 1)
  {
    return { false,
      "the " + what + " '" + name + "' has " + std::to_string(values->GetNumberOfComponents()) +
        " components; one desired edge length per point is expected" };
  }
  return {};
}

bool Usable(double size)
{
  return std::isfinite(size) && size > 0.0;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshBackgroundSize::Samples vtkRemeshBackgroundSize::SamplePoints(
  const vtkRemeshHostSurface& host,
  double spacing)
{
  // The host's vertices, then inner points of a barycentric grid on each
  // face longer than the spacing.
  Samples samples;
  for (vtkIdType v = 0; v < host.GetNumberOfPoints(); ++v)
  {
    if (host.VertexFaces.GetRowSize(v) > 0)
    {
      const double* x = host.GetPoint(v);
      samples.push_back({ { x[0], x[1], x[2] } });
    }
  }
  spacing = spacing > 0.0 ? spacing : 1.0;
  for (vtkIdType f = 0; f < host.GetNumberOfFaces(); ++f)
  {
    const double* x[3];
    double longest = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      x[k] = host.GetPoint(host.Triangles[3 * f + k]);
    }
    for (int k = 0; k < 3; ++k)
    {
      const double* a = x[k];
      const double* b = x[(k + 1) % 3];
      longest = std::max(longest,
        std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                  (a[2] - b[2]) * (a[2] - b[2])));
    }
    const int n = std::min(64, static_cast<int>(std::ceil(longest / spacing)));
    for (int i = 0; i <= n && n > 1; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        if ((i == 0 && j == 0) || i == n || j == n)
        {
          continue; // the face's corners
        }
        const double u = static_cast<double>(i) / n, w = static_cast<double>(j) / n;
        samples.push_back({ { x[0][0] + u * (x[1][0] - x[0][0]) + w * (x[2][0] - x[0][0]),
          x[0][1] + u * (x[1][1] - x[0][1]) + w * (x[2][1] - x[0][1]),
          x[0][2] + u * (x[1][2] - x[0][2]) + w * (x[2][2] - x[0][2]) } });
      }
    }
  }
  return samples;
}

//------------------------------------------------------------------------------
std::vector<std::size_t> vtkRemeshBackgroundSize::Sources(const Samples& samples,
  const std::vector<double>& sources,
  double minimumReach,
  Sizes& sizes)
{
  std::vector<std::size_t> untouched;
  for (std::size_t s = 0; s + 4 < sources.size(); s += 5)
  {
    const double* source = sources.data() + s;
    const double reach = std::max(source[3], minimumReach);
    bool touched = false;
    for (const auto& x : samples)
    {
      const double d2 = (x[0] - source[0]) * (x[0] - source[0]) +
                        (x[1] - source[1]) * (x[1] - source[1]) +
                        (x[2] - source[2]) * (x[2] - source[2]);
      if (d2 <= reach * reach)
      {
        sizes.push_back({ { x[0], x[1], x[2], source[4] } });
        touched = true;
      }
    }
    if (!touched)
    {
      untouched.push_back(s / 5);
    }
  }
  return untouched;
}

//------------------------------------------------------------------------------
vtkRemeshBackgroundSize::Result vtkRemeshBackgroundSize::Execute(const Samples& samples,
  vtkDataSet* background,
  const char* arrayName)
{
  Result result;
  const std::string name = arrayName ? arrayName : "";
  if (!background || background->GetNumberOfPoints() == 0)
  {
    result.Status = { false, "the background mesh is empty" };
    return result;
  }
  vtkDataArray* values =
    name.empty() ? nullptr : background->GetPointData()->GetArray(name.c_str());
  result.Status = CheckSizeArray(values,
    "background array",
    name,
    name.empty() ? std::string("a background mesh needs BackgroundArrayName, the point array of "
                               "its desired edge lengths")
                 : "the background mesh has no point array named '" + name + "'");
  if (!result.Status.Ok)
  {
    return result;
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const auto& x : samples)
  {
    points->InsertNextPoint(x.data());
  }
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(points);
  vtkNew<vtkProbeFilter> probe;
  probe->SetInputData(cloud);
  probe->SetSourceData(background);
  probe->Update();
  vtkDataSet* probed = probe->GetOutput();
  vtkDataArray* sizes = probed->GetPointData()->GetArray(name.c_str());
  vtkDataArray* valid = probed->GetPointData()->GetArray(probe->GetValidPointMaskArrayName());
  if (!sizes)
  {
    result.Status = { false, "the background array '" + name + "' could not be probed" };
    return result;
  }
  result.Points.reserve(samples.size());
  for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p)
  {
    if (valid && valid->GetComponent(p, 0) == 0.0)
    {
      ++result.Outside;
      continue;
    }
    const double s = sizes->GetComponent(p, 0);
    if (!Usable(s))
    {
      ++result.Unusable;
      continue;
    }
    const auto& x = samples[static_cast<std::size_t>(p)];
    result.Points.push_back({ { x[0], x[1], x[2], s } });
  }
  return result;
}

//------------------------------------------------------------------------------
vtkRemeshBackgroundSize::Result vtkRemeshBackgroundSize::FromPointArray(
  const vtkRemeshHostSurface& host,
  const std::vector<vtkIdType>& toInput,
  vtkDataArray* values,
  const char* name)
{
  Result result;
  const std::string arrayName = name ? name : "";
  result.Status = CheckSizeArray(values,
    "size array",
    arrayName,
    "the input has no point array named '" + arrayName + "' for the sizes (SizeArrayName)");
  if (!result.Status.Ok)
  {
    return result;
  }
  for (std::size_t v = 0; v < toInput.size(); ++v)
  {
    const double s = values->GetComponent(toInput[v], 0);
    const bool usable = Usable(s);
    result.Unusable += usable ? 0 : 1;
    const double* x = host.GetPoint(static_cast<vtkIdType>(v));
    if (usable && host.VertexFaces.GetRowSize(static_cast<vtkIdType>(v)) > 0)
    {
      result.Points.push_back({ { x[0], x[1], x[2], s } });
    }
  }
  return result;
}
