// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshStretch.h"

#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>

//------------------------------------------------------------------------------
vtkRemeshStretch::vtkRemeshStretch(double factor, const double direction[3])
{
  if (factor == 1.0 || !(factor > 0.0) || !std::isfinite(factor))
  {
    return;
  }
  double d[3] = { direction[0], direction[1], direction[2] };
  if (!(vtkMath::Normalize(d) > 0.0) || !std::isfinite(d[0] + d[1] + d[2]))
  {
    this->Valid = false;
    return;
  }
  this->Squeeze.resize(9);
  this->Unsqueeze.resize(9);
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const double identity = i == j ? 1.0 : 0.0;
      this->Squeeze[3 * i + j] = identity + (1.0 / factor - 1.0) * d[i] * d[j];
      this->Unsqueeze[3 * i + j] = identity + (factor - 1.0) * d[i] * d[j];
    }
  }
}

//------------------------------------------------------------------------------
void vtkRemeshStretch::Apply(const std::vector<double>& map, double x[3])
{
  if (map.size() != 9)
  {
    return;
  }
  const double y[3] = { map[0] * x[0] + map[1] * x[1] + map[2] * x[2],
    map[3] * x[0] + map[4] * x[1] + map[5] * x[2],
    map[6] * x[0] + map[7] * x[1] + map[8] * x[2] };
  x[0] = y[0];
  x[1] = y[1];
  x[2] = y[2];
}

//------------------------------------------------------------------------------
void vtkRemeshStretch::MapInPlace(vtkPoints* points, const std::vector<double>& map) const
{
  if (!points || map.size() != 9)
  {
    return;
  }
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    Apply(map, x);
    points->SetPoint(i, x);
  }
  points->Modified();
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPolyData> vtkRemeshStretch::Mapped(vtkPolyData* surface,
  const std::vector<double>& map) const
{
  if (!surface || !surface->GetPoints() || map.size() != 9)
  {
    return surface;
  }
  // In double precision whatever the input's (mapped back, the points
  // then lie on the input's facets to rounding).
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->GetData()->DeepCopy(surface->GetPoints()->GetData()); // converts to double
  this->MapInPlace(points, map);
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(surface);
  copy->SetPoints(points);
  return copy;
}
