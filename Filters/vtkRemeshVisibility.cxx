// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshVisibility.h"

#include "vtkMath.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshSurfaceTurns.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
void vtkRemeshVisibility::Build(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const std::vector<char>& pruned,
  double h)
{
  this->Rate.assign(static_cast<std::size_t>(host.GetNumberOfFaces()), 0.0f);
  if (!(h > 0.0) || host.GetNumberOfFaces() == 0)
  {
    return;
  }
  const double cell = vtkRemeshSurfaceTurns::CellWidth(host, h);
  const double origin[3] = { host.Bounds[0], host.Bounds[2], host.Bounds[4] };
  const vtkRemeshSurfaceTurns::Result turns =
    vtkRemeshSurfaceTurns::Execute(host, features, patches, pruned, origin, cell);
  // Per group, the largest rate of the turns to its neighbours; each face
  // takes its group's.
  std::vector<float> group(this->Rate.size(), 0.0f);
  for (const auto& turn : turns.Turns)
  {
    const auto rate = static_cast<float>(turn.Angle / turn.Distance);
    group[turn.First] = std::max(group[turn.First], rate);
    group[turn.Second] = std::max(group[turn.Second], rate);
  }
  for (std::size_t f = 0; f < this->Rate.size(); ++f)
  {
    this->Rate[f] = group[turns.FaceGroup[f]];
  }
}

//------------------------------------------------------------------------------
double vtkRemeshVisibility::Angle(vtkIdType face, double reach, bool relaxed) const
{
  if (relaxed)
  {
    return this->Relaxed;
  }
  const double turn = vtkMath::DegreesFromRadians(this->TurnRate(face) * reach);
  return std::max(this->Floor, std::min(this->Ceiling, this->Margin + turn));
}
