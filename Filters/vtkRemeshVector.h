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

#include <algorithm> // for std::sort
#include <cmath>     // for std::sqrt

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

/// Sine of the smallest angle of the triangle (a, b, c): twice its area over
/// its two longest edges (the smallest angle is at most 60 degrees, where the
/// sine is monotone); 0 for a degenerate triangle.
inline double vtkRemeshSmallestSine(
  const vtkRemeshVector& a, const vtkRemeshVector& b, const vtkRemeshVector& c)
{
  const vtkRemeshVector u = b - a, v = c - a, w = c - b;
  double l[3] = { u.Dot(u), v.Dot(v), w.Dot(w) };
  std::sort(l, l + 3);
  const double product = std::sqrt(l[1] * l[2]);
  return product > 0.0 ? u.Cross(v).Norm() / product : 0.0;
}
inline double vtkRemeshSmallestSine(const double* a, const double* b, const double* c)
{
  return vtkRemeshSmallestSine(vtkRemeshVector(a), vtkRemeshVector(b), vtkRemeshVector(c));
}

#endif
// VTK-HeaderTest-Exclude: vtkRemeshVector.h
