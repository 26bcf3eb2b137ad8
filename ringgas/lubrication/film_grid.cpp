#include "ringgas/lubrication/film_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ringtwist::ringgas::lube {

std::vector<double> uniform_cell_faces(const FaceProfile& face, int cells) {
  validate(face);
  if (cells < 4) throw std::invalid_argument("film grid: need at least 4 cells");
  std::vector<double> z(static_cast<std::size_t>(cells) + 1);
  const double z0 = face.bottom_z_m(), w = face.width_m();
  for (int i = 0; i <= cells; ++i) z[i] = z0 + w * i / cells;
  z.back() = face.top_z_m();
  return z;
}

std::vector<double> film_cell_faces(const FaceProfile& face, const FilmGridOptions& o) {
  validate(face);
  if (o.cells < 4) throw std::invalid_argument("film grid: need at least 4 cells");
  if (!std::isfinite(o.reference_film_m))
    throw std::invalid_argument("film grid: the reference film must be finite");
  if (!(o.uniform_share > 0.0 && o.uniform_share <= 1.0))
    throw std::invalid_argument("film grid: the uniform share must be in (0, 1]");
  if (o.reference_film_m <= 0.0 || o.uniform_share == 1.0)
    return uniform_cell_faces(face, o.cells);
  const std::vector<double>& z = face.z_m;
  const std::vector<double>& r = face.recess_m;
  const std::size_t m = z.size();
  const double h = o.reference_film_m, W = face.width_m();
  // Per table segment (the recess is linear on each): the integral of |r'| / (r + h), exact,
  // and of sqrt(|r''| / (r + h)), with r'' the slope change at a knot spread over the knot's
  // half segments (a segment takes the mean of its ends' curvatures, at its middle's gap).
  std::vector<double> lg(m - 1), cv(m - 1), slope(m - 1), kappa(m, 0.0);
  for (std::size_t j = 0; j + 1 < m; ++j) slope[j] = (r[j + 1] - r[j]) / (z[j + 1] - z[j]);
  for (std::size_t j = 1; j + 1 < m; ++j)
    kappa[j] = std::abs(slope[j] - slope[j - 1]) / (0.5 * (z[j + 1] - z[j - 1]));
  double F = 0.0;
  for (std::size_t j = 0; j + 1 < m; ++j) {
    lg[j] = std::abs(std::log((r[j + 1] + h) / (r[j] + h)));
    cv[j] = std::sqrt(0.5 * (kappa[j] + kappa[j + 1]) / (0.5 * (r[j] + r[j + 1]) + h)) *
            (z[j + 1] - z[j]);
    F += lg[j] + cv[j];
  }
  if (!(F > 1e-12)) return uniform_cell_faces(face, o.cells);
  const double beta = o.uniform_share, a = beta / W, b = (1.0 - beta) / F;
  // Cumulative integral of rho at the knots (total 1).
  std::vector<double> C(m, 0.0);
  for (std::size_t j = 0; j + 1 < m; ++j)
    C[j + 1] = C[j] + a * (z[j + 1] - z[j]) + b * (lg[j] + cv[j]);
  const double total = C.back();
  std::vector<double> faces(static_cast<std::size_t>(o.cells) + 1);
  faces.front() = z.front();
  faces.back() = z.back();
  for (int i = 1; i < o.cells; ++i) {
    const double target = total * i / o.cells;
    const std::size_t j = std::clamp<std::size_t>(
        static_cast<std::size_t>(std::upper_bound(C.begin(), C.end(), target) - C.begin()) - 1, 0,
        m - 2);
    // Within segment j the partial integral is monotone in z: bisection.
    double lo = z[j], hi = z[j + 1];
    const double dr = (r[j + 1] - r[j]) / (z[j + 1] - z[j]);
    for (int k = 0; k < 60; ++k) {
      const double mid = 0.5 * (lo + hi);
      const double t = (mid - z[j]) / (z[j + 1] - z[j]);
      const double part = C[j] + a * (mid - z[j]) +
                          b * (std::abs(std::log((r[j] + dr * (mid - z[j]) + h) / (r[j] + h))) +
                               t * cv[j]);
      (part < target ? lo : hi) = mid;
    }
    faces[i] = 0.5 * (lo + hi);
  }
  for (int i = 1; i <= o.cells; ++i)
    if (!(faces[i] > faces[i - 1]))
      throw std::logic_error("film grid: cell faces not increasing (internal)");
  return faces;
}

}  // namespace ringtwist::ringgas::lube
