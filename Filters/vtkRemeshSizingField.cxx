// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkRemeshSizingField.h"

#include <algorithm>
#include <cmath>

//------------------------------------------------------------------------------
double vtkRemeshSizeGrid::Ratio(const double* x) const
{
  double f[3];
  long ijk[3];
  for (int c = 0; c < 3; ++c)
  {
    const double u = (x[c] - this->Origin[c]) / this->Cell;
    ijk[c] = static_cast<long>(std::floor(u));
    f[c] = u - static_cast<double>(ijk[c]);
  }
  double sum = 0.0;
  for (int k = 0; k < 8; ++k)
  {
    const int di = k & 1, dj = (k >> 1) & 1, dk = (k >> 2) & 1;
    const auto it = this->Nodes.find(Key(ijk[0] + di, ijk[1] + dj, ijk[2] + dk));
    const double w =
      (di ? f[0] : 1.0 - f[0]) * (dj ? f[1] : 1.0 - f[1]) * (dk ? f[2] : 1.0 - f[2]);
    // Nodes not stored ask for the target size.
    sum += w * (it != this->Nodes.end() ? it->second : 1.0);
  }
  return std::min(1.0, sum);
}
