// SPDX-FileCopyrightText: Copyright (c) the DiscreteSurfaceRemesher authors
// SPDX-License-Identifier: BSD-3-Clause
/*
 * Post-generation surface recovery (Löhner 1996, §6).
 *
 * Idea: the host triangles are a linear interpolation of a smooth surface
 * whose normals can be estimated at the host vertices. From positions and
 * normals a curved triangle is built per host face; a new point at
 * barycentric coordinates b of its host face moves to the curved triangle's
 * point at b. Faces that share an edge build the same curve along it (the
 * curve depends only on the edge's ends), so the recovered surface has no
 * gaps.
 *
 * Passes:
 *   1. normals: per host vertex and per side around it (the faces around
 *      the vertex joined across edges that are not on a line: the patches,
 *      and the two sides of an internal ridge), the normals of that side's
 *      faces weighted as in N. Max, "Weights for computing vertex
 *      normals from facet normals", J. Graphics Tools 4 (1999): a face's
 *      normal times sin(angle) / (|e1| |e2|), exact for a triangulation whose
 *      vertices lie on a sphere. A vertex on a ridge gets one normal per side;
 *   2. tangents: per line of two or more edges and line vertex, where the
 *      line's edge there has two faces whose sides' normals differ by more
 *      than 15 degrees, the direction n1 x n2 in which their tangent planes
 *      meet (a line of one edge keeps its chord: nothing says it curves, and
 *      at corners the sides' normals lean askew); else the tangent
 *      d1/|d1|^2 + d2/|d2|^2 of its two line edges (exact for vertices on a
 *      circle), at an open line's end the tangent of the next vertex
 *      reflected about their chord (the circle through the first three);
 *   3. edge tangents: per face corner i and other corner j, T_ij = the edge
 *      d = x_j - x_i projected onto the line tangent at i (a line edge) or
 *      onto the tangent plane of the side's normal at i (any other edge). The
 *      projection is scaled to the length c / cos^2(a / 2) (c the chord, a
 *      its angle with the tangent), the Hermite derivative that reproduces a
 *      circular arc; the cubic Hermite curve from x_i to x_j with end
 *      derivatives T_ij and -T_ji is the edge's curve. An end whose angle a
 *      exceeds twice the other end's is held to twice it (on a circular arc
 *      both are equal; a long flat edge next to a fine fillet gets a normal
 *      leaning towards the fillet at one end only, and would bulge). No
 *      angle may exceed asin(16 e / c), e the chord error along the edge
 *      (below), so that the curve stays within about 4 e of its chord.
 *      The mid-point x_ij = (x_i + x_j) / 2 + (T_ij + T_ji) / 8 is the
 *      paper's mid-side point from the end positions and normals
 *      (eqs. 9-10). Chord error: across an inner edge of a patch whose
 *      faces meet at angle d, with l the narrower face's width across it,
 *      the sagitta l d / 8; at a line's inner vertex, the same from the
 *      line's turn and its shorter edge there. An edge's chord error is the
 *      largest sagitta around its two ends (on a line edge, the line's own
 *      where it turns; none on a line edge more than StraightRatio times
 *      longer than the line's edges next to it: a straight side between
 *      finely divided arcs stays straight). A tessellation made to a chord
 *      tolerance has about the same error everywhere, so a flat face framed
 *      by fine fillets, whose normals all lean towards the fillets, stays
 *      flat; on an evenly refined smooth surface an edge's curve leaves its
 *      chord by about 2 e, inside the limit;
 *   4. evaluation: Quadratic = the 6-node triangle on the corners and the
 *      three mid-side points (eq. 11); Cubic = the PN triangle (A. Vlachos et
 *      al., "Curved PN triangles", I3D 2001): edge control points x_i + T_ij / 3,
 *      centre E + (E - V) / 2. On an edge both reduce to the edge's curve, so
 *      a line point follows the line's 1D Hermite curve;
 *   5. checks: a triangle whose normal turned against its normal before the
 *      move, or against the host face normal at one of its interior points,
 *      or whose quality fell below QualityDropLimit times its quality before,
 *      has the moves of its points undone; repeated until no triangle is bad
 *      (it ends: each pass undoes at least one point, and a triangle with no
 *      moved point is never bad);
 *   6. intersections: two triangles that intersect after the moves and did
 *      not before have the moves of their points undone, until no such pair
 *      is left (vtkRemeshMoveGuard, as after the remesher's line slides).
 *
 * ClosestPoint (paper 6b) replaces 1-4 by a move onto the closest host vertex
 * of the point's own kind, for an input much finer than the new mesh.
 */
#include "vtkRemeshSurfaceRecovery.h"

#include "vtkMath.h"
#include "vtkRemeshEdgeSet.h"
#include "vtkRemeshHostSurface.h"
#include "vtkRemeshMoveGuard.h"
#include "vtkRemeshStretch.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <tuple>

namespace
{
// Largest ratio between the chord-tangent angles at the two ends of an edge.
constexpr double AsymmetryLimit = 2.0;
// Largest distance of an edge's curve from its chord, in chord errors of its
// ends (the largest sagitta around each end, or a line's own).
constexpr double DeviationLimit = 4.0;
// A line edge this many times longer than the line's edges next to it is
// taken as straight (see LineEdgeErrors).
constexpr double StraightRatio = 4.0;

//------------------------------------------------------------------------------
double Dot(const double a[3], const double b[3])
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

//------------------------------------------------------------------------------
void Cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

//------------------------------------------------------------------------------
bool Normalize(double v[3])
{
  const double length = std::sqrt(Dot(v, v));
  if (!(length > 0.0))
  {
    return false;
  }
  for (int c = 0; c < 3; ++c)
  {
    v[c] /= length;
  }
  return true;
}

//------------------------------------------------------------------------------
double Distance2(const double* a, const double* b)
{
  const double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
  return Dot(d, d);
}

//------------------------------------------------------------------------------
// Unit tangent of each line at each of its vertices (3 per vertex).
std::vector<std::vector<double>> LineTangents(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features)
{
  std::vector<std::vector<double>> tangents(features.Lines.size());
  for (std::size_t l = 0; l < features.Lines.size(); ++l)
  {
    const auto& vertices = features.Lines[l].Vertices;
    const std::size_t n = vertices.size();
    auto& t = tangents[l];
    t.assign(3 * n, 0.0);
    if (n < 2)
    {
      continue;
    }
    // Tangent at vertex i from its neighbours a (before) and b (after).
    auto inner = [&](vtkIdType a, vtkIdType i, vtkIdType b, double* out)
    {
      const double* xa = host.GetPoint(a);
      const double* xi = host.GetPoint(i);
      const double* xb = host.GetPoint(b);
      const double l1 = Distance2(xi, xa), l2 = Distance2(xb, xi);
      for (int c = 0; c < 3; ++c)
      {
        out[c] = (l1 > 0.0 ? (xi[c] - xa[c]) / l1 : 0.0) + (l2 > 0.0 ? (xb[c] - xi[c]) / l2 : 0.0);
      }
      Normalize(out);
    };
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
      inner(vertices[i - 1], vertices[i], vertices[i + 1], t.data() + 3 * i);
    }
    const bool closed = features.Lines[l].Closed && n > 3;
    if (closed)
    {
      inner(vertices[n - 2], vertices[0], vertices[1], t.data());
      std::copy(t.data(), t.data() + 3, t.data() + 3 * (n - 1));
      continue;
    }
    // An open end: the neighbour's tangent reflected about their chord (the
    // circle through the first three vertices), or the chord itself on a
    // line of one edge or where the next chord is more than twice as long or
    // short (no circle fits a long straight edge followed by a fine arc).
    auto end = [&](std::size_t at, std::size_t next)
    {
      double u[3];
      const double* xa = host.GetPoint(vertices[at]);
      const double* xb = host.GetPoint(vertices[next]);
      for (int c = 0; c < 3; ++c)
      {
        u[c] = xb[c] - xa[c];
      }
      Normalize(u);
      double* out = t.data() + 3 * at;
      const std::size_t beyond = next > at ? next + 1 : next - 1;
      const double ratio = n < 3 ? 0.0
                                 : Distance2(xb, host.GetPoint(vertices[beyond])) /
                                     std::max(Distance2(xa, xb), 1e-300);
      if (n < 3 || ratio > 4.0 || ratio < 0.25)
      {
        std::copy(u, u + 3, out);
        return;
      }
      const double* neighbour = t.data() + 3 * next;
      const double along = Dot(neighbour, u);
      for (int c = 0; c < 3; ++c)
      {
        out[c] = 2.0 * along * u[c] - neighbour[c];
      }
      if (!Normalize(out))
      {
        std::copy(u, u + 3, out);
      }
    };
    end(0, 1);
    end(n - 1, n - 2);
  }
  return tangents;
}

//------------------------------------------------------------------------------
// 4 sqrt(3) A / (l1^2 + l2^2 + l3^2) and the (unnormalised) normal of a triangle.
double Shape(const double* a, const double* b, const double* c, double normal[3])
{
  const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double v[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  Cross(u, v, normal);
  const double sum = Dot(u, u) + Dot(v, v) + Distance2(b, c);
  return sum > 0.0 ? 2.0 * std::sqrt(3.0) * std::sqrt(Dot(normal, normal)) / sum : 0.0;
}
} // namespace

//------------------------------------------------------------------------------
vtkRemeshSurfaceRecovery::Surface::Surface(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  bool circleTangents)
  : Host(host)
  , Features(features)
  , CircleTangents(circleTangents)
{
  const vtkIdType numberOfFaces = host.GetNumberOfFaces();
  const vtkIdType numberOfVertices = host.GetNumberOfPoints();

  // 1. Normals per vertex and side: the faces around a vertex fall into
  // sides separated by the line edges there (the patches, and within one
  // patch the two sides of an internal line); each face corner names its
  // side's normal.
  this->CornerNormalIds.assign(3 * static_cast<std::size_t>(numberOfFaces), -1);
  this->Normals.reserve(3 * static_cast<std::size_t>(numberOfVertices));
  std::vector<std::pair<vtkIdType, vtkIdType>> slots; // side, normal id
  std::vector<vtkIdType> side;                        // per face around v: its side
  for (vtkIdType v = 0; v < numberOfVertices; ++v)
  {
    slots.clear();
    const vtkIdType* faces = host.VertexFaces.GetRow(v);
    const vtkIdType count = host.VertexFaces.GetRowSize(v);
    host.VertexSides(v, features.EdgeLine, side);
    for (vtkIdType i = 0; i < count; ++i)
    {
      const vtkIdType f = faces[i];
      const vtkIdType* corners = host.Triangles.data() + 3 * f;
      const int k = corners[0] == v ? 0 : (corners[1] == v ? 1 : 2);
      const double* x = host.GetPoint(v);
      const double* a = host.GetPoint(corners[(k + 1) % 3]);
      const double* b = host.GetPoint(corners[(k + 2) % 3]);
      const double e1[3] = { a[0] - x[0], a[1] - x[1], a[2] - x[2] };
      const double e2[3] = { b[0] - x[0], b[1] - x[1], b[2] - x[2] };
      double c[3];
      Cross(e1, e2, c);
      const double weight = Dot(e1, e1) * Dot(e2, e2);
      const vtkIdType mine = side[i];
      auto it = std::find_if(
        slots.begin(), slots.end(), [mine](const auto& slot) { return slot.first == mine; });
      if (it == slots.end())
      {
        slots.emplace_back(mine, static_cast<vtkIdType>(this->Normals.size() / 3));
        this->Normals.insert(this->Normals.end(), 3, 0.0);
        it = slots.end() - 1;
      }
      double* sum = this->Normals.data() + 3 * it->second;
      for (int j = 0; j < 3 && weight > 0.0; ++j)
      {
        sum[j] += c[j] / weight;
      }
      this->CornerNormalIds[3 * f + k] = it->second;
    }
    for (const auto& slot : slots)
    {
      Normalize(this->Normals.data() + 3 * slot.second);
    }
    for (vtkIdType i = 0; i < count; ++i)
    {
      // A vertex normal against its own face (a fold, a degenerate fan) is
      // not trusted there: the face stays flat at that corner.
      const vtkIdType f = faces[i];
      const vtkIdType* corners = host.Triangles.data() + 3 * f;
      const int k = corners[0] == v ? 0 : (corners[1] == v ? 1 : 2);
      const double* own = host.GetFaceNormal(f);
      if (Dot(this->CornerNormal(f, k), own) <= 0.0)
      {
        this->CornerNormalIds[3 * f + k] = static_cast<vtkIdType>(this->Normals.size() / 3);
        this->Normals.insert(this->Normals.end(), own, own + 3);
      }
    }
  }

  // 2. Line tangents, and where each line edge sits in its line. On a line
  // edge of two faces (between two patches, or an internal ridge) whose
  // sides' normals differ enough, the tangent at each end is where the two
  // tangent planes meet (n1 x n2): from the surfaces, not from the chords,
  // so a straight segment that meets an arc stays straight.
  this->LineTangents = ::LineTangents(host, features);
  const double minimumSine = std::sin(15.0 * 3.14159265358979323846 / 180.0);
  for (std::size_t l = 0; l < features.Lines.size(); ++l)
  {
    const auto& line = features.Lines[l];
    if (line.Edges.size() < 2)
    {
      // A line of one edge: no inner vertex says that it curves, and where
      // the sides' normals at its corners average faces that turn away (a
      // thin wing's edge) their planes meet askew; it keeps its chord.
      continue;
    }
    for (std::size_t i = 0; i < line.Vertices.size(); ++i)
    {
      // The line's edge from this vertex (the last vertex: the one before).
      const vtkIdType e = line.Edges[std::min(i, line.Edges.size() - 1)];
      if (host.EdgeFaces.GetRowSize(e) != 2)
      {
        continue; // a boundary or non-manifold edge: the chords' tangent
      }
      const vtkIdType v = line.Vertices[i];
      const vtkIdType* two = host.EdgeFaces.GetRow(e);
      const double* sides[2];
      for (int j = 0; j < 2; ++j)
      {
        const vtkIdType* corners = host.Triangles.data() + 3 * two[j];
        sides[j] = this->CornerNormal(two[j], corners[0] == v ? 0 : (corners[1] == v ? 1 : 2));
      }
      double meet[3];
      Cross(sides[0], sides[1], meet);
      if (std::sqrt(Dot(meet, meet)) < minimumSine || !Normalize(meet))
      {
        continue; // (nearly) tangent sides: keep the tangent of the chords
      }
      double* t = this->LineTangents[l].data() + 3 * i;
      const double sign = Dot(meet, t) < 0.0 ? -1.0 : 1.0;
      for (int c = 0; c < 3; ++c)
      {
        t[c] = sign * meet[c];
      }
    }
  }
  this->EdgeIndex.assign(host.GetNumberOfEdges(), -1);
  for (const auto& line : features.Lines)
  {
    for (std::size_t i = 0; i < line.Edges.size(); ++i)
    {
      this->EdgeIndex[line.Edges[i]] = static_cast<vtkIdType>(i);
    }
  }

  // 3. The tessellation's own chord error along each edge. Across an inner
  // edge of a patch whose two faces meet at angle d, with l the smaller of
  // their widths across it, the surface turns like an arc of sagitta l d / 8
  // over the narrower face. The chord error of an edge is the largest such
  // value around its two ends. A tessellation made to a chord tolerance
  // (CAD) has about the same error everywhere, so a long flat or straight
  // edge next to a fine fillet stays (nearly) straight, although the
  // fillet's faces tilt the vertex normals at its ends; on an evenly
  // refined smooth surface an edge's curve leaves its chord by about twice
  // this error, which DeviationLimit allows with a margin of two.
  const vtkIdType numberOfEdges = host.GetNumberOfEdges();
  std::vector<double> sagitta(static_cast<std::size_t>(numberOfEdges), -1.0);
  for (vtkIdType e = 0; e < numberOfEdges; ++e)
  {
    if (host.EdgeFaces.GetRowSize(e) != 2 ||
        (!features.EdgeLine.empty() && features.EdgeLine[e] >= 0))
    {
      continue;
    }
    const vtkIdType* two = host.EdgeFaces.GetRow(e);
    const double length =
      std::sqrt(Distance2(host.GetPoint(host.Edges[e][0]), host.GetPoint(host.Edges[e][1])));
    const double cosine = Dot(host.GetFaceNormal(two[0]), host.GetFaceNormal(two[1]));
    if (!(length > 0.0))
    {
      continue;
    }
    const double width = 2.0 * std::min(host.FaceAreas[two[0]], host.FaceAreas[two[1]]) / length;
    sagitta[e] = width * std::acos(std::min(1.0, std::max(-1.0, cosine))) / 8.0;
  }
  std::vector<double> vertexDeviation(static_cast<std::size_t>(numberOfVertices), -1.0);
  for (vtkIdType e = 0; e < numberOfEdges; ++e)
  {
    for (const vtkIdType v : host.Edges[e])
    {
      vertexDeviation[v] = std::max(vertexDeviation[v], sagitta[e]);
    }
  }
  this->EdgeDeviation.resize(static_cast<std::size_t>(numberOfEdges));
  for (vtkIdType e = 0; e < numberOfEdges; ++e)
  {
    const double largest =
      std::max(vertexDeviation[host.Edges[e][0]], vertexDeviation[host.Edges[e][1]]);
    // Nothing known (no inner edge at either end): no limit.
    this->EdgeDeviation[e] = largest >= 0.0 ? largest : std::numeric_limits<double>::infinity();
  }
  // On a line, the same from the line's own turn at each inner vertex:
  // l d / 8 with d the angle between its two edges there and l the shorter.
  this->LineEdgeErrors.resize(features.Lines.size());
  std::vector<double> deviation;
  for (std::size_t l = 0; l < features.Lines.size(); ++l)
  {
    const auto& vertices = features.Lines[l].Vertices;
    const std::size_t n = vertices.size();
    deviation.assign(n, -1.0); // per vertex; -1: not known (an open line's ends)
    const bool closed = features.Lines[l].Closed && n > 3;
    for (std::size_t i = 0; i < n; ++i)
    {
      const bool inner = i > 0 && i + 1 < n;
      if (!inner && !closed)
      {
        continue;
      }
      const vtkIdType before = vertices[inner ? i - 1 : n - 2];
      const vtkIdType after = vertices[inner ? i + 1 : 1];
      const double* xa = host.GetPoint(before);
      const double* xi = host.GetPoint(vertices[i]);
      const double* xb = host.GetPoint(after);
      double u[3] = { xi[0] - xa[0], xi[1] - xa[1], xi[2] - xa[2] };
      double w[3] = { xb[0] - xi[0], xb[1] - xi[1], xb[2] - xi[2] };
      const double shorter = std::sqrt(std::min(Dot(u, u), Dot(w, w)));
      if (Normalize(u) && Normalize(w))
      {
        deviation[i] = shorter * std::acos(std::min(1.0, std::max(-1.0, Dot(u, w)))) / 8.0;
      }
    }
    // Per edge: the larger of its ends' (-1 if neither is known), or 0 for
    // an edge more than StraightRatio times longer than the line's edges
    // next to it: a straight stretch that the tessellation needed no vertex
    // along, between finely divided arcs (a CAD face's outline: a straight
    // side between rounded corners). The line's turn at its ends belongs to
    // the arcs, and the sides' normals there, averaged over the curved faces
    // round the arc, would bend it (on t13 a 48-long straight ridge bulged
    // by 0.24, 0.18 h at d/100). A line of one edge keeps the chord error
    // of the surface round it, but its tangents are its chord (pass 2), so
    // its own curve is straight.
    auto& errors = this->LineEdgeErrors[l];
    errors.assign(n > 0 ? n - 1 : 0, -1.0);
    auto length = [&](std::size_t i, std::size_t j)
    {
      const double* a = host.GetPoint(vertices[i]);
      const double* b = host.GetPoint(vertices[j]);
      const double d[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
      return std::sqrt(Dot(d, d));
    };
    const bool loop = features.Lines[l].Closed && n > 2 && vertices.front() == vertices.back();
    for (std::size_t e = 0; e + 1 < n; ++e)
    {
      errors[e] = std::max(deviation[e], deviation[e + 1]);
      const double mine = length(e, e + 1);
      bool straight = mine > 0.0 && (n > 2 || loop);
      if (e > 0 || loop)
      {
        const std::size_t before = e > 0 ? e - 1 : n - 2;
        straight = straight && StraightRatio * length(before, before + 1) < mine;
      }
      if (e + 2 < n || loop)
      {
        const std::size_t after = e + 2 < n ? e + 1 : 0;
        straight = straight && StraightRatio * length(after, after + 1) < mine;
      }
      if (straight)
      {
        errors[e] = 0.0;
      }
    }
  }
}

//------------------------------------------------------------------------------
vtkIdType vtkRemeshSurfaceRecovery::Surface::EdgeOf(vtkIdType face, int from, int to) const
{
  return this->Host.FaceEdges[3 * face + ((to - from + 3) % 3 == 1 ? from : to)];
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceRecovery::Surface::Projection(vtkIdType face,
  int from,
  int to,
  double projection[3]) const
{
  const vtkIdType edge = this->EdgeOf(face, from, to);
  const vtkIdType* corners = this->Host.Triangles.data() + 3 * face;
  const double* xi = this->Host.GetPoint(corners[from]);
  const double* xj = this->Host.GetPoint(corners[to]);
  const double d[3] = { xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2] };
  const vtkIdType line = this->Features.EdgeLine.empty() ? -1 : this->Features.EdgeLine[edge];
  const double* direction = nullptr;
  if (line >= 0 && this->EdgeIndex[edge] >= 0)
  {
    const auto& vertices = this->Features.Lines[line].Vertices;
    const vtkIdType index = this->EdgeIndex[edge];
    const vtkIdType at = vertices[index] == corners[from] ? index : index + 1;
    direction = this->LineTangents[line].data() + 3 * at;
  }
  if (direction && Dot(direction, direction) > 0.0)
  {
    const double along = Dot(d, direction);
    for (int c = 0; c < 3; ++c)
    {
      projection[c] = along * direction[c];
    }
  }
  else
  {
    const double* n = this->CornerNormal(face, from);
    const double across = Dot(d, n);
    for (int c = 0; c < 3; ++c)
    {
      projection[c] = d[c] - across * n[c];
    }
  }
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceRecovery::Surface::Tangent(vtkIdType face,
  int from,
  int to,
  double tangent[3]) const
{
  const vtkIdType* corners = this->Host.Triangles.data() + 3 * face;
  const double* xi = this->Host.GetPoint(corners[from]);
  const double* xj = this->Host.GetPoint(corners[to]);
  double chord[3] = { xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2] };
  const double length = std::sqrt(Dot(chord, chord));
  double mine[3], theirs[3];
  this->Projection(face, from, to, mine);
  this->Projection(face, to, from, theirs);
  if (!(length > 0.0) || !Normalize(chord))
  {
    std::copy(mine, mine + 3, tangent);
    return;
  }
  // Angles between the chord and the tangents at both ends (equal on a
  // circular arc). An end that turns away from the chord by more than twice
  // the other is held to twice the other: where a long straight edge meets a
  // finely tessellated fillet, the fillet's vertex normal would bend the
  // straight edge into a bump.
  const double mineLength = std::sqrt(Dot(mine, mine));
  const double theirLength = std::sqrt(Dot(theirs, theirs));
  if (!(mineLength > 0.0) || !(theirLength > 0.0))
  {
    std::copy(mine, mine + 3, tangent);
    return;
  }
  const double along = Dot(mine, chord) / mineLength;
  const double angle = std::acos(std::min(1.0, std::max(-1.0, along)));
  const double other = std::acos(std::min(1.0, std::max(-1.0, -Dot(theirs, chord) / theirLength)));
  // The edge's curve may leave its chord by at most DeviationLimit times the
  // chord error at either end: c sin(a) / 4 <= that.
  const vtkIdType edge = this->EdgeOf(face, from, to);
  // On a line, the line's own chord error where it turns at an end of the
  // edge; else (an edge between two corners) that of the surface around.
  double chordError = this->EdgeDeviation[edge];
  const vtkIdType line = this->Features.EdgeLine.empty() ? -1 : this->Features.EdgeLine[edge];
  if (line >= 0 && this->EdgeIndex[edge] >= 0)
  {
    const double known =
      this->LineEdgeErrors[line][static_cast<std::size_t>(this->EdgeIndex[edge])];
    if (known >= 0.0)
    {
      chordError = known;
    }
  }
  const double allowed = DeviationLimit * 4.0 * chordError / length;
  const double kept =
    std::min({ angle, AsymmetryLimit * other, allowed < 1.0 ? std::asin(allowed) : angle });
  // Length: the projection (c cos a) or, with circle tangents,
  // c / cos^2(a / 2) = 2 c / (1 + cos a), the Hermite derivative that makes
  // the curve of a circular arc with symmetric ends that arc to O(a^6).
  if (!(along > 0.0) || kept >= angle)
  {
    const double scale =
      this->CircleTangents ? 2.0 * length * length / ((length + mineLength) * mineLength) : 1.0;
    for (int c = 0; c < 3; ++c)
    {
      tangent[c] = scale * mine[c];
    }
    return;
  }
  // Held to the smaller angle, in the same plane.
  double across[3] = { mine[0] / mineLength - along * chord[0],
    mine[1] / mineLength - along * chord[1],
    mine[2] / mineLength - along * chord[2] };
  const double sine = Normalize(across) ? std::sin(kept) : 0.0;
  const double size =
    this->CircleTangents ? 2.0 * length / (1.0 + std::cos(kept)) : length * std::cos(kept);
  for (int c = 0; c < 3; ++c)
  {
    tangent[c] = size * (std::cos(kept) * chord[c] + sine * across[c]);
  }
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceRecovery::Surface::EvaluateQuadratic(vtkIdType face,
  const double bary[3],
  double x[3]) const
{
  double p[3][3], origin[3];
  this->Corners(face, bary, p, origin);
  double sum[3] = { 0, 0, 0 };
  for (int i = 0; i < 3; ++i)
  {
    const int j = (i + 1) % 3;
    const double corner = bary[i] * (2.0 * bary[i] - 1.0);
    const double side = 4.0 * bary[i] * bary[j];
    double tij[3], tji[3];
    this->Tangent(face, i, j, tij);
    this->Tangent(face, j, i, tji);
    for (int c = 0; c < 3; ++c)
    {
      const double middle = 0.5 * (p[i][c] + p[j][c]) + 0.125 * (tij[c] + tji[c]);
      sum[c] += corner * p[i][c] + side * middle;
    }
  }
  for (int c = 0; c < 3; ++c)
  {
    x[c] = origin[c] + sum[c];
  }
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceRecovery::Surface::EvaluateCubic(vtkIdType face,
  const double bary[3],
  double x[3]) const
{
  double p[3][3], origin[3];
  this->Corners(face, bary, p, origin);
  double sum[3] = { 0, 0, 0 }, edgeSum[3] = { 0, 0, 0 }, vertexSum[3] = { 0, 0, 0 };
  for (int i = 0; i < 3; ++i)
  {
    const double bi = bary[i];
    for (int c = 0; c < 3; ++c)
    {
      sum[c] += bi * bi * bi * p[i][c];
      vertexSum[c] += p[i][c];
    }
    for (int step = 1; step <= 2; ++step)
    {
      const int j = (i + step) % 3;
      double t[3];
      this->Tangent(face, i, j, t);
      const double weight = 3.0 * bi * bi * bary[j];
      for (int c = 0; c < 3; ++c)
      {
        const double control = p[i][c] + t[c] / 3.0;
        sum[c] += weight * control;
        edgeSum[c] += control;
      }
    }
  }
  const double centre = 6.0 * bary[0] * bary[1] * bary[2];
  for (int c = 0; c < 3; ++c)
  {
    const double e = edgeSum[c] / 6.0;
    const double v = vertexSum[c] / 3.0;
    x[c] = origin[c] + sum[c] + centre * (e + 0.5 * (e - v));
  }
}

//------------------------------------------------------------------------------
void vtkRemeshSurfaceRecovery::Surface::Corners(vtkIdType face,
  const double bary[3],
  double corners[3][3],
  double origin[3]) const
{
  // Relative to the corner of largest weight: where the corners with
  // non-zero weight share a coordinate exactly (a plane, a planar rim), the
  // result keeps it exactly.
  const vtkIdType* ids = this->Host.Triangles.data() + 3 * face;
  const int heaviest =
    bary[0] >= bary[1] ? (bary[0] >= bary[2] ? 0 : 2) : (bary[1] >= bary[2] ? 1 : 2);
  const double* first = this->Host.GetPoint(ids[heaviest]);
  std::copy(first, first + 3, origin);
  for (int k = 0; k < 3; ++k)
  {
    const double* x = this->Host.GetPoint(ids[k]);
    for (int c = 0; c < 3; ++c)
    {
      corners[k][c] = x[c] - origin[c];
    }
  }
}

//------------------------------------------------------------------------------
vtkRemeshSurfaceRecovery::Counts vtkRemeshSurfaceRecovery::Execute(const vtkRemeshHostSurface& host,
  const vtkRemeshFeatures& features,
  const vtkRemeshPatches& patches,
  const std::vector<vtkIdType>& triangles,
  vtkRemeshMeshPoints& points) const
{
  Counts counts;
  const vtkIdType n = points.GetNumberOfPoints();
  if (this->RecoveryMode == Mode::None || n == 0)
  {
    return counts;
  }
  const std::vector<double> before = points.X;

  if (this->RecoveryMode == Mode::Quadratic || this->RecoveryMode == Mode::Cubic)
  {
    const Surface surface(host, features, this->CircleTangents);
    for (vtkIdType p = 0; p < n; ++p)
    {
      if (points.Kind[p] == vtkRemeshPointKind::Corner)
      {
        continue; // corners stay put
      }
      const vtkIdType face = points.HostFace[p];
      double bary[3] = { points.Bary[3 * p], points.Bary[3 * p + 1], points.Bary[3 * p + 2] };
      if (points.Kind[p] == vtkRemeshPointKind::Line)
      {
        // Exactly on the host edge of its line: the smallest weight is zero.
        const int smallest =
          bary[0] <= bary[1] ? (bary[0] <= bary[2] ? 0 : 2) : (bary[1] <= bary[2] ? 1 : 2);
        const vtkIdType edge = host.FaceEdges[3 * face + (smallest + 1) % 3];
        if (!features.EdgeLine.empty() && features.EdgeLine[edge] == points.Owner[p])
        {
          const double rest = 1.0 - bary[smallest];
          bary[smallest] = 0.0;
          for (int k = 0; k < 3 && rest > 0.0; ++k)
          {
            bary[k] /= rest;
          }
        }
      }
      double* x = points.X.data() + 3 * p;
      if (this->RecoveryMode == Mode::Quadratic)
      {
        surface.EvaluateQuadratic(face, bary, x);
      }
      else
      {
        surface.EvaluateCubic(face, bary, x);
      }
    }
  }
  else // ClosestPoint
  {
    std::vector<char> onFeature(host.GetNumberOfPoints(), 0);
    for (vtkIdType e = 0; e < host.GetNumberOfEdges(); ++e)
    {
      if (features.EdgeKinds[e] != vtkRemeshEdgeKind::Smooth)
      {
        onFeature[host.Edges[e][0]] = onFeature[host.Edges[e][1]] = 1;
      }
    }
    std::vector<vtkIdType> edgeIndex(host.GetNumberOfEdges(), -1);
    for (const auto& line : features.Lines)
    {
      for (std::size_t i = 0; i < line.Edges.size(); ++i)
      {
        edgeIndex[line.Edges[i]] = static_cast<vtkIdType>(i);
      }
    }
    // Mean length of each point's new edges.
    std::vector<double> length(n, 0.0);
    std::vector<int> uses(n, 0);
    for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
    {
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = triangles[t + k], b = triangles[t + (k + 1) % 3];
        const double l = std::sqrt(Distance2(points.GetPoint(a), points.GetPoint(b)));
        length[a] += l;
        length[b] += l;
        uses[a] += 1;
        uses[b] += 1;
      }
    }
    std::vector<std::tuple<double, vtkIdType, vtkIdType>> proposals; // distance^2, point, vertex
    std::vector<vtkIdType> candidates;
    for (vtkIdType p = 0; p < n; ++p)
    {
      if (points.Kind[p] == vtkRemeshPointKind::Corner || uses[p] == 0)
      {
        continue;
      }
      candidates.clear();
      const vtkIdType face = points.HostFace[p];
      const vtkIdType* corners = host.Triangles.data() + 3 * face;
      if (points.Kind[p] == vtkRemeshPointKind::Interior)
      {
        const vtkIdType patch = patches.FacePatch[face];
        for (int k = 0; k < 3; ++k)
        {
          const vtkIdType* ring = host.VertexFaces.GetRow(corners[k]);
          for (vtkIdType i = 0; i < host.VertexFaces.GetRowSize(corners[k]); ++i)
          {
            if (patches.FacePatch[ring[i]] != patch)
            {
              continue;
            }
            for (int j = 0; j < 3; ++j)
            {
              const vtkIdType v = host.Triangles[3 * ring[i] + j];
              if (!onFeature[v])
              {
                candidates.push_back(v);
              }
            }
          }
        }
      }
      else
      {
        const double* w = points.Bary.data() + 3 * p;
        const int smallest = w[0] <= w[1] ? (w[0] <= w[2] ? 0 : 2) : (w[1] <= w[2] ? 1 : 2);
        const vtkIdType edge = host.FaceEdges[3 * face + (smallest + 1) % 3];
        const vtkIdType line = points.Owner[p];
        if (features.EdgeLine[edge] != line || edgeIndex[edge] < 0)
        {
          continue;
        }
        const auto& vertices = features.Lines[line].Vertices;
        const vtkIdType last = static_cast<vtkIdType>(vertices.size()) - 1;
        for (vtkIdType i = std::max<vtkIdType>(1, edgeIndex[edge] - 1);
             i <= std::min<vtkIdType>(last - 1, edgeIndex[edge] + 2);
             ++i)
        {
          if (!features.IsCorner(vertices[i]))
          {
            candidates.push_back(vertices[i]);
          }
        }
      }
      const double reach = this->ClosestPointFraction * length[p] / uses[p];
      double best = reach * reach;
      vtkIdType chosen = -1;
      for (vtkIdType v : candidates)
      {
        const double d2 = Distance2(points.GetPoint(p), host.GetPoint(v));
        if (d2 <= best)
        {
          best = d2;
          chosen = v;
        }
      }
      if (chosen >= 0)
      {
        proposals.emplace_back(best, p, chosen);
      }
    }
    // Closest first; a host vertex takes one point only.
    std::sort(proposals.begin(), proposals.end());
    std::vector<char> taken(host.GetNumberOfPoints(), 0);
    for (const auto& proposal : proposals)
    {
      const vtkIdType v = std::get<2>(proposal);
      if (taken[v])
      {
        continue;
      }
      taken[v] = 1;
      std::copy(
        host.GetPoint(v), host.GetPoint(v) + 3, points.X.data() + 3 * std::get<1>(proposal));
    }
  }

  // A move within rounding of the host's size is no move: a flat patch stays
  // exactly flat, a straight line exactly straight.
  const auto& b = host.Bounds;
  const double roundoff =
    1e-13 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                      (b[5] - b[4]) * (b[5] - b[4]));
  std::vector<char> moved(n, 0), undone(n, 0);
  for (vtkIdType p = 0; p < n; ++p)
  {
    if (Distance2(points.GetPoint(p), before.data() + 3 * p) <= roundoff * roundoff)
    {
      std::copy(before.begin() + 3 * p, before.begin() + 3 * p + 3, points.X.begin() + 3 * p);
    }
    else
    {
      moved[p] = 1;
    }
  }

  // 5. Checks: undo the moves of the points of flipped or degenerate triangles.
  // Normals compared in the input's space (S n; `in` may be `out`).
  auto toInput = [this](const double* in, double out[3])
  {
    if (in != out)
    {
      std::copy_n(in, 3, out); // a copy onto itself is outside std::copy_n's contract
    }
    vtkRemeshStretch::Apply(this->Stretch, out); // no-op when empty
  };
  const std::size_t numberOfTriangles = triangles.size() / 3;
  std::vector<double> qualityBefore(numberOfTriangles);
  std::vector<double> normalBefore(3 * numberOfTriangles);
  for (std::size_t t = 0; t < numberOfTriangles; ++t)
  {
    const vtkIdType* ids = triangles.data() + 3 * t;
    qualityBefore[t] = Shape(before.data() + 3 * ids[0],
      before.data() + 3 * ids[1],
      before.data() + 3 * ids[2],
      normalBefore.data() + 3 * t);
  }
  std::vector<char> bad(numberOfTriangles, 0);
  // Edges between two line points whose triangles meet at more than
  // FeatureAngle before the moves (the new mesh's ridges), each with its
  // two triangles: they must still meet at more after.
  struct Ridge
  {
    std::size_t T[2];
  };
  std::vector<Ridge> ridges;
  const double ridgeCosine = std::cos(vtkMath::RadiansFromDegrees(this->FeatureAngle));
  if (this->FeatureAngle > 0.0)
  {
    std::vector<std::pair<std::uint64_t, std::size_t>> halfEdges;
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      const vtkIdType* ids = triangles.data() + 3 * t;
      for (int k = 0; k < 3; ++k)
      {
        const vtkIdType a = ids[k], c = ids[(k + 1) % 3];
        if (points.Kind[a] != vtkRemeshPointKind::Interior &&
            points.Kind[c] != vtkRemeshPointKind::Interior)
        {
          halfEdges.emplace_back(vtkRemeshEdgeSet::UndirectedKey(a, c), t);
        }
      }
    }
    std::sort(halfEdges.begin(), halfEdges.end());
    for (std::size_t i = 0; i + 1 < halfEdges.size(); ++i)
    {
      if (halfEdges[i].first != halfEdges[i + 1].first ||
          (i + 2 < halfEdges.size() && halfEdges[i + 2].first == halfEdges[i].first) ||
          (i > 0 && halfEdges[i - 1].first == halfEdges[i].first))
      {
        continue; // a boundary or an edge of three or more triangles
      }
      const std::size_t t0 = halfEdges[i].second, t1 = halfEdges[i + 1].second;
      double n0[3], n1[3];
      toInput(normalBefore.data() + 3 * t0, n0);
      toInput(normalBefore.data() + 3 * t1, n1);
      const double length = std::sqrt(Dot(n0, n0) * Dot(n1, n1));
      if (length > 0.0 && Dot(n0, n1) < ridgeCosine * length)
      {
        ridges.push_back({ { t0, t1 } });
      }
    }
  }
  bool changed = true;
  // The moves of a triangle's points put back.
  auto undoTriangle = [&](const vtkIdType* ids)
  {
    for (int k = 0; k < 3; ++k)
    {
      const vtkIdType p = ids[k];
      if (moved[p])
      {
        std::copy(before.begin() + 3 * p, before.begin() + 3 * p + 3, points.X.begin() + 3 * p);
        moved[p] = 0;
        undone[p] = 1;
        changed = true;
      }
    }
  };
  while (changed)
  {
    changed = false;
    ++counts.Passes;
    // A ridge that the moves flattened to the feature angle or less gets
    // the moves of its two triangles' points undone.
    for (const Ridge& ridge : ridges)
    {
      const vtkIdType* a = triangles.data() + 3 * ridge.T[0];
      const vtkIdType* c = triangles.data() + 3 * ridge.T[1];
      if (!moved[a[0]] && !moved[a[1]] && !moved[a[2]] && !moved[c[0]] && !moved[c[1]] &&
          !moved[c[2]])
      {
        continue;
      }
      double n0[3], n1[3];
      Shape(points.GetPoint(a[0]), points.GetPoint(a[1]), points.GetPoint(a[2]), n0);
      Shape(points.GetPoint(c[0]), points.GetPoint(c[1]), points.GetPoint(c[2]), n1);
      toInput(n0, n0);
      toInput(n1, n1);
      const double length = std::sqrt(Dot(n0, n0) * Dot(n1, n1));
      if (!(length > 0.0) || Dot(n0, n1) < ridgeCosine * length)
      {
        continue; // still sharp (a degenerate one is the checks' below)
      }
      ++counts.FlattenedRidges;
      undoTriangle(a);
      undoTriangle(c);
    }
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      const vtkIdType* ids = triangles.data() + 3 * t;
      if (!moved[ids[0]] && !moved[ids[1]] && !moved[ids[2]])
      {
        continue;
      }
      double normal[3], old[3];
      const double quality =
        Shape(points.GetPoint(ids[0]), points.GetPoint(ids[1]), points.GetPoint(ids[2]), normal);
      toInput(normal, normal);
      toInput(normalBefore.data() + 3 * t, old);
      bool flipped = Dot(normal, old) <= 0.0 || quality < this->QualityDropLimit * qualityBefore[t];
      for (int k = 0; k < 3 && !flipped; ++k)
      {
        if (points.Kind[ids[k]] == vtkRemeshPointKind::Interior)
        {
          double hostNormal[3];
          toInput(host.GetFaceNormal(points.HostFace[ids[k]]), hostNormal);
          flipped = Dot(old, hostNormal) > 0.0 && Dot(normal, hostNormal) <= 0.0;
        }
      }
      if (!flipped)
      {
        continue;
      }
      counts.BadTriangles += bad[t] ? 0 : 1;
      bad[t] = 1;
      undoTriangle(ids);
    }
  }
  // 6. No new self-intersection: two triangles that intersect after the moves
  // but did not before have the moves of their points undone, until no such
  // pair is left (vtkRemeshMoveGuard).
  if (std::find(moved.begin(), moved.end(), 1) != moved.end())
  {
    const vtkRemeshMoveGuard::Counts guarded = vtkRemeshMoveGuard().Execute(
      before, triangles, moved, points.X, [&](vtkIdType p) { undone[p] = 1; });
    counts.IntersectingPairs += guarded.Pairs;
    counts.Passes += guarded.Rounds;
  }
  for (vtkIdType p = 0; p < n; ++p)
  {
    counts.Moved += moved[p];
    counts.Undone += undone[p];
  }
  return counts;
}
