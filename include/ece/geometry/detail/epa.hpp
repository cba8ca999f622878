// ece/geometry/detail/epa.hpp — penetration depth of two overlapping convex cores (EPA).
//
// The depth is min over unit u of h_D(u), D = A - B, attained at the direction u in which A
// must move back (the contact normal is -u). The expanding polytope P holds the origin and
// lies inside D, so its nearest face gives a lower bound d_f <= depth, and h_D(n_f) along that
// face's normal an upper bound; the face is split at the support point until the two meet
// within tol. The reported depth is the upper bound with its direction, so moving A by it
// along the normal always separates the cores (it is a certificate, not an estimate).
// Fixed-size arrays: no heap. Starting polytope: the GJK simplex, grown to a tetrahedron.
#pragma once

#include <cmath>
#include <limits>

#include "ece/geometry/detail/gjk.hpp"
#include "ece/geometry/detail/primitives.hpp"

namespace ece::geometry::detail {

/// EPA stops when upper - lower <= kEpaTol x (extent of A + extent of B).
inline constexpr double kEpaTol = 1e-11;
inline constexpr int kEpaMaxVerts = 256;
inline constexpr int kEpaMaxFaces = 3 * kEpaMaxVerts;  // 2 V - 4 alive, plus one fan

struct EpaResult {
  Vec3 u = Vec3::UnitZ();                     ///< unit: D's boundary is nearest the origin along u
  double depth = 0.0;                         ///< h_D(u), within tol of the exact depth
  Vec3 pa = Vec3::Zero(), pb = Vec3::Zero();  ///< deepest points, pa - pb ~ depth u
  int iterations = 0;
};

/// Triangulated surface with adjacency: face i's edge k runs v[k] -> v[k+1], and the face
/// across it is adj[k] (whose edge adj_edge[k] is the same edge reversed). Faces never move
/// (indices stay valid); a dead face's slot goes on a free list for the next fan.
struct EpaPolytope {
  struct Face {
    int v[3];
    int adj[3];
    int adj_edge[3];
    Vec3 n;
    double d;  ///< n . vertex: the plane's offset from the origin
    bool alive;
  };
  SupportPoint vert[kEpaMaxVerts];
  Face face[kEpaMaxFaces];
  int horizon[kEpaMaxFaces][2];  ///< scratch of one expansion: (face, edge) kept on the rim
  int free_list[kEpaMaxFaces];
  int nv = 0, nf = 0, nh = 0, nfree = 0;

  int addFace(int a, int b, int c) {
    const int id = nfree > 0 ? free_list[--nfree] : nf++;
    Face& f = face[id];
    f.v[0] = a;
    f.v[1] = b;
    f.v[2] = c;
    f.alive = true;
    const Vec3 m = (vert[b].w - vert[a].w).cross(vert[c].w - vert[a].w);
    const double l = m.norm();
    // A sliver keeps its place in the surface but is never the nearest face nor visible.
    f.n = l > 0.0 ? Vec3(m / l) : Vec3(Vec3::Zero());
    f.d = l > 0.0 ? f.n.dot(vert[a].w) : std::numeric_limits<double>::infinity();
    return id;
  }
  void kill(int f) {
    face[f].alive = false;
    free_list[nfree++] = f;
  }
  void link(int f, int e, int g, int h) {
    face[f].adj[e] = g;
    face[f].adj_edge[e] = h;
    face[g].adj[h] = f;
    face[g].adj_edge[h] = e;
  }
  /// Removes the faces seen from q that connect to face f through seen faces, recording the
  /// rim edges in order (depth first, so a seen region stays one disc even under rounding).
  void carve(int f, int e, const Vec3& q) {
    Face& g = face[f];
    if (!g.alive) return;
    if (!(g.n.dot(q - vert[g.v[0]].w) > 0.0)) {
      horizon[nh][0] = f;
      horizon[nh][1] = e;
      ++nh;
      return;
    }
    kill(f);
    for (int k = 1; k < 3; ++k) carve(g.adj[(e + k) % 3], g.adj_edge[(e + k) % 3], q);
  }
};

/// Grows the GJK simplex into a tetrahedron of D's support points; false if D is flat.
inline bool epaTetrahedron(const ConvexCore& A, const ConvexCore& B, const Simplex& s, double tol,
                           SupportPoint (&t)[4]) {
  int n = s.n;
  for (int i = 0; i < n; ++i) t[i] = s.p[i];
  if (n == 0) t[n++] = supportOfDifference(A, B, Vec3::UnitX());
  while (n < 4) {
    Vec3 dirs[6];
    int nd = 0;
    if (n == 1) {
      for (int k = 0; k < 3; ++k) dirs[nd++] = Vec3::Unit(k), dirs[nd++] = -Vec3::Unit(k);
    } else if (n == 2) {
      const Vec3 e = t[1].w - t[0].w, p = anyPerpendicular(e), q = e.normalized().cross(p);
      dirs[nd++] = p, dirs[nd++] = -p, dirs[nd++] = q, dirs[nd++] = -q;
    } else {
      const Vec3 m = (t[1].w - t[0].w).cross(t[2].w - t[0].w).normalized();
      dirs[nd++] = m, dirs[nd++] = -m;
    }
    double best = tol;
    SupportPoint pick = t[0];
    for (int k = 0; k < nd; ++k) {
      const SupportPoint q = supportOfDifference(A, B, dirs[k]);
      double off;  // distance of q from the hull's affine span
      if (n == 1) {
        off = (q.w - t[0].w).norm();
      } else if (n == 2) {
        const Vec3 e = (t[1].w - t[0].w).normalized();
        const Vec3 r = q.w - t[0].w;
        off = (r - r.dot(e) * e).norm();
      } else {
        off = std::abs(dirs[0].dot(q.w - t[0].w));
      }
      if (off > best) {
        best = off;
        pick = q;
      }
    }
    if (!(best > tol)) return false;
    t[n++] = pick;
  }
  return true;
}

/// The face's point nearest the origin's projection, as weights (clamped barycentric).
inline void epaWitness(const EpaPolytope& P, const EpaPolytope::Face& f, EpaResult& out) {
  const Vec3 &a = P.vert[f.v[0]].w, &b = P.vert[f.v[1]].w, &c = P.vert[f.v[2]].w;
  const Vec3 p = f.d * f.n;
  const Vec3 m = (b - a).cross(c - a);
  const double mm = m.squaredNorm();
  double l[3] = {(b - p).cross(c - p).dot(m) / mm, (c - p).cross(a - p).dot(m) / mm, 0.0};
  l[2] = 1.0 - l[0] - l[1];
  double sum = 0.0;
  for (double& x : l) sum += (x = std::max(x, 0.0));
  out.pa.setZero();
  out.pb.setZero();
  for (int k = 0; k < 3; ++k) {
    out.pa += (l[k] / sum) * P.vert[f.v[k]].a;
    out.pb += (l[k] / sum) * P.vert[f.v[k]].b;
  }
}

/// The initial tetrahedron, every face oriented away from the opposite vertex, linked.
inline void epaStart(EpaPolytope& P, const SupportPoint (&t)[4]) {
  P.nv = 4;
  P.nf = 0;
  P.nfree = 0;
  for (int i = 0; i < 4; ++i) P.vert[i] = t[i];
  const bool flip = (t[1].w - t[0].w).cross(t[2].w - t[0].w).dot(t[3].w - t[0].w) > 0.0;
  // With (0, 1, 2) outward (flip = false), these four are all outward.
  static constexpr int kFace[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for (const auto& f : kFace) flip ? P.addFace(f[0], f[2], f[1]) : P.addFace(f[0], f[1], f[2]);
  for (int i = 0; i < 4; ++i)  // link by matching reversed edges
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 4; ++j)
        for (int h = 0; h < 3; ++h)
          if (P.face[i].v[k] == P.face[j].v[(h + 1) % 3] &&
              P.face[i].v[(k + 1) % 3] == P.face[j].v[h])
            P.link(i, k, j, h);
}

/// Adds vertex q seen from face f0: carves the seen region and fans its rim to q. False when
/// the arrays are full.
inline bool epaExpand(EpaPolytope& P, int f0, const SupportPoint& q) {
  // The fan has at most one face per vertex; the alive faces number 2 V - 4.
  if (P.nv == kEpaMaxVerts || 3 * P.nv > kEpaMaxFaces) return false;
  P.vert[P.nv] = q;
  P.nh = 0;
  P.kill(f0);
  for (int k = 0; k < 3; ++k) P.carve(P.face[f0].adj[k], P.face[f0].adj_edge[k], q.w);
  int fan[kEpaMaxFaces];
  for (int i = 0; i < P.nh; ++i) {
    const int g = P.horizon[i][0], e = P.horizon[i][1];
    fan[i] = P.addFace(P.face[g].v[(e + 1) % 3], P.face[g].v[e], P.nv);
    P.link(fan[i], 0, g, e);
  }
  for (int i = 0; i < P.nh; ++i)    // face i's edge 1 (b -> q) meets edge 2 (q -> a) of the
    for (int j = 0; j < P.nh; ++j)  // fan face whose a is this b
      if (P.face[fan[j]].v[0] == P.face[fan[i]].v[1]) P.link(fan[i], 1, fan[j], 2);
  ++P.nv;
  return true;
}

/// EPA from the GJK simplex (origin held or within tol). False only when D is flat.
inline bool epa(const ConvexCore& A, const ConvexCore& B, const Simplex& s, double tol,
                EpaPolytope& P, EpaResult& out) {
  SupportPoint t[4];
  if (!epaTetrahedron(A, B, s, tol, t)) return false;
  epaStart(P, t);
  out.depth = std::numeric_limits<double>::infinity();
  for (out.iterations = 0;; ++out.iterations) {
    int f0 = -1;
    for (int i = 0; i < P.nf; ++i)
      if (P.face[i].alive && (f0 < 0 || P.face[i].d < P.face[f0].d)) f0 = i;
    if (f0 < 0 || !(P.face[f0].d < std::numeric_limits<double>::infinity())) break;
    const auto& f = P.face[f0];
    const SupportPoint q = supportOfDifference(A, B, f.n);
    const double h = f.n.dot(q.w);
    if (h < out.depth) {
      out.depth = h;
      out.u = f.n;
      epaWitness(P, f, out);
    }
    if (h - f.d <= tol || !epaExpand(P, f0, q)) break;
  }
  return out.depth < std::numeric_limits<double>::infinity();
}

}  // namespace ece::geometry::detail
