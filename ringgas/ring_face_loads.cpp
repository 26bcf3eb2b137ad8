#include "ringgas/ring_face_loads.hpp"

#include <cmath>
#include <functional>

namespace ringtwist::ringgas {

namespace {
using mesh::Point2;

struct Accumulator {
  const RingSectionGeometry& g;
  FaceLoads out;
  // Integrates pressure p(s) (linear: p0 at the edge start, p1 at its end) over edge a -> b.
  void edge(const Point2& a, const Point2& b, double p0, double p1, double* projected_area) {
    const Point2 d = b - a;
    const double len = d.norm();
    if (len == 0.0) return;
    const Point2 n(d.y() / len, -d.x() / len);  // outward normal of a CCW polygon
    const double gauss[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
    for (double t : gauss) {
      const Point2 x = a + t * d;
      const double p = p0 + (p1 - p0) * t;
      const double w = 0.5 * len * x.x() * g.arc_rad;  // quadrature weight x radius x arc
      const double fr = -p * n.x(), fz = -p * n.y();
      out.radial_force_N += w * fr;
      out.axial_force_N += w * fz;
      out.twisting_moment_Nm += w * ((x.x() - g.centroid.x()) * fz - (x.y() - g.centroid.y()) * fr);
      if (projected_area) *projected_area += w * std::abs(n.y());
    }
  }
};

// Vertex indices from `from` to `to` along the counter-clockwise polygon.
std::vector<int> walk(int from, int to, int n) {
  std::vector<int> v{from};
  for (int i = from; i != to;) {
    i = (i + 1) % n;
    v.push_back(i);
  }
  return v;
}

double path_length(const std::vector<Point2>& poly, const std::vector<int>& path) {
  double L = 0;
  for (std::size_t k = 1; k < path.size(); ++k) L += (poly[path[k]] - poly[path[k - 1]]).norm();
  return L;
}

// A face with pressure linear in arc length from p_start to p_end.
void linear_face(Accumulator& acc, const std::vector<Point2>& poly, const std::vector<int>& path,
                 double p_start, double p_end, double* area) {
  const double L = path_length(poly, path);
  double s = 0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const Point2& a = poly[path[k - 1]];
    const Point2& b = poly[path[k]];
    const double l = (b - a).norm();
    const double pa = L > 0 ? p_start + (p_end - p_start) * s / L : p_start;
    const double pb = L > 0 ? p_start + (p_end - p_start) * (s + l) / L : p_start;
    acc.edge(a, b, pa, pb, area);
    s += l;
  }
}
}  // namespace

FaceLoads face_pressure_loads(const RingSectionGeometry& g, const FacePressures& p) {
  Accumulator acc{g, {}};
  const std::vector<Point2>& poly = g.polygon;
  const int n = static_cast<int>(poly.size());
  linear_face(acc, poly, walk(g.inner_bottom, g.outer_bottom, n), p.behind_Pa, p.below_Pa,
              &acc.out.bottom_area_m2);
  linear_face(acc, poly, walk(g.outer_top, g.inner_top, n), p.above_Pa, p.behind_Pa,
              &acc.out.top_area_m2);
  linear_face(acc, poly, walk(g.inner_top, g.inner_bottom, n), p.behind_Pa, p.behind_Pa, nullptr);
  // Outer face, split where it crosses the contact height.
  const std::vector<int> outer = walk(g.outer_bottom, g.outer_top, n);
  const double zc = g.liner_contact.y();
  for (std::size_t k = 1; k < outer.size(); ++k) {
    const Point2& a = poly[outer[k - 1]];
    const Point2& b = poly[outer[k]];
    const bool a_above = a.y() >= zc, b_above = b.y() >= zc;
    if (a_above == b_above || a.y() == b.y()) {
      const double pr = (a_above && b_above) ? p.above_Pa : p.below_Pa;
      acc.edge(a, b, pr, pr, nullptr);
      continue;
    }
    const double t = (zc - a.y()) / (b.y() - a.y());
    const Point2 m = a + t * (b - a);
    acc.edge(a, m, a_above ? p.above_Pa : p.below_Pa, a_above ? p.above_Pa : p.below_Pa, nullptr);
    acc.edge(m, b, b_above ? p.above_Pa : p.below_Pa, b_above ? p.above_Pa : p.below_Pa, nullptr);
  }
  return acc.out;
}

}  // namespace ringtwist::ringgas
