// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkRemeshUnionFind.h
 * @brief disjoint sets over ids 0..n-1 stored as a parent array (each id its
 * own parent to begin with), with path halving.
 *
 * Shared by the stages that group items: merged points, clusters of lines,
 * components of patches, groups of faces.
 */
#ifndef vtkRemeshUnionFind_h
#define vtkRemeshUnionFind_h

#include "vtkType.h" // for vtkIdType

#include <vector> // for std::vector

/// The representative of i's set (halving the path on the way).
inline vtkIdType vtkRemeshFindRoot(std::vector<vtkIdType>& parent, vtkIdType i)
{
  while (parent[i] != i)
  {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

/// Joins the sets of a and b; the smaller representative stays.
inline void vtkRemeshUnite(std::vector<vtkIdType>& parent, vtkIdType a, vtkIdType b)
{
  a = vtkRemeshFindRoot(parent, a);
  b = vtkRemeshFindRoot(parent, b);
  if (a < b)
  {
    parent[b] = a;
  }
  else if (b < a)
  {
    parent[a] = b;
  }
}

#endif
// VTK-HeaderTest-Exclude: vtkRemeshUnionFind.h
