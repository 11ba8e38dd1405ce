// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRemeshVector.h
 * @brief a 3-vector of doubles with the few operations the mesh stages use.
 *
 * Plain value type, no allocation; shared by the advancing front and the
 * local remesher so that their geometry reads as formulas.
 */
#ifndef vtkRemeshVector_h
#define vtkRemeshVector_h

#include <cmath> // for std::sqrt

struct vtkRemeshVector
{
  double x, y, z;
  vtkRemeshVector() = default;
  vtkRemeshVector(double a, double b, double c)
    : x(a)
    , y(b)
    , z(c)
  {
  }
  explicit vtkRemeshVector(const double* p)
    : x(p[0])
    , y(p[1])
    , z(p[2])
  {
  }
  vtkRemeshVector operator+(const vtkRemeshVector& o) const { return { x + o.x, y + o.y, z + o.z }; }
  vtkRemeshVector operator-(const vtkRemeshVector& o) const { return { x - o.x, y - o.y, z - o.z }; }
  vtkRemeshVector operator*(double s) const { return { x * s, y * s, z * s }; }
  double Dot(const vtkRemeshVector& o) const { return x * o.x + y * o.y + z * o.z; }
  vtkRemeshVector Cross(const vtkRemeshVector& o) const
  {
    return { y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x };
  }
  double Norm() const { return std::sqrt(this->Dot(*this)); }
  vtkRemeshVector Unit() const
  {
    const double n = this->Norm();
    return n > 0.0 ? *this * (1.0 / n) : vtkRemeshVector(0, 0, 0);
  }
};

#endif
// VTK-HeaderTest-Exclude: vtkRemeshVector.h
