#include "ringgas/lubrication/reynolds_film.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "ringgas/lubrication/film_grid.hpp"

namespace ringtwist::ringgas::lube {

namespace {
// Active-set steps allowed per cell of the film (plus a few): each step moves every front.
constexpr int kActiveSetStepsPerCell = 2;
constexpr double kInf = std::numeric_limits<double>::infinity();
// The spread of the face resistances 1/K over a run of free cells up to which its pressures are
// solved in flux form (beyond it by the Thomas algorithm, see active_set_impl).
constexpr double kFluxFormResistanceRange = 1e10;

// h_T / sigma = g(lambda) = lambda Phi + phi and g' = Phi, Phi' = phi on [-8, 8], step 1/32,
// by cubic Hermite with the exact slopes (error < 1e-9 sigma): no erfc or exp per node. Each
// interval keeps its two cubics in powers of the local coordinate s in [0, 1) (Horner: three
// multiply-adds each; one cache line per interval).
constexpr double kGapStep = 1.0 / 32.0, kGapMin = -8.0;
constexpr int kGapNodes = 513;
struct GapInterval {
  double g[4], Phi[4];  // f(s) = f[0] + s (f[1] + s (f[2] + s f[3]))
};
struct GapTable {
  std::vector<GapInterval> interval;
  GapTable() : interval(kGapNodes - 1) {
    const auto node = [](int i, double& g, double& Phi, double& phi) {
      const double lam = kGapMin + kGapStep * i;
      Phi = 0.5 * std::erfc(-lam * std::numbers::sqrt2 * 0.5);
      phi = std::exp(-0.5 * lam * lam) * 0.5 * std::numbers::sqrt2 / std::sqrt(std::numbers::pi);
      g = lam * Phi + phi;
    };
    // The Hermite cubic of values a, b and slopes (per unit s) da, db in powers of s.
    const auto cubic = [](double a, double da, double b, double db, double* c) {
      c[0] = a;
      c[1] = da;
      c[2] = 3.0 * (b - a) - 2.0 * da - db;
      c[3] = 2.0 * (a - b) + da + db;
    };
    for (int i = 0; i + 1 < kGapNodes; ++i) {
      double g0, P0, p0, g1, P1, p1;
      node(i, g0, P0, p0);
      node(i + 1, g1, P1, p1);
      GapInterval& t = interval[static_cast<std::size_t>(i)];
      cubic(g0, P0 * kGapStep, g1, P1 * kGapStep, t.g);
      cubic(P0, p0 * kGapStep, P1, p1 * kGapStep, t.Phi);
    }
  }
};
const GapInterval* gap_table() {
  static const GapTable t;
  return t.interval.data();
}
// g(lambda) and Phi(lambda) for lambda in [-8, 8).
inline void average_gap_ratio(const GapInterval* t, double lam, double& g, double& Phi) {
  const double x = (lam - kGapMin) * (1.0 / kGapStep);
  const int i = std::clamp(static_cast<int>(x), 0, kGapNodes - 2);
  const double s = x - i;
  const GapInterval& c = t[i];
  g = c.g[0] + s * (c.g[1] + s * (c.g[2] + s * c.g[3]));
  Phi = c.Phi[0] + s * (c.Phi[1] + s * (c.Phi[2] + s * c.Phi[3]));
}
}  // namespace

double average_gap_m(double h, double sigma) {
  if (!(sigma > 0.0)) return h;
  // Floored at 1e-6 sigma: deep in contact the film vanishes but its conductance stays > 0.
  const double lam = h / sigma;
  const double Phi = 0.5 * std::erfc(-lam * std::numbers::sqrt2 * 0.5);
  const double phi =
      std::exp(-0.5 * lam * lam) * 0.5 * std::numbers::sqrt2 / std::sqrt(std::numbers::pi);
  return std::max(sigma * (lam * Phi + phi), 1e-6 * sigma);
}

double ReynoldsFilm::average_gap_of(double h_m) const {
  const double sig = sigma_;
  if (!(sig > 0.0) || h_m >= 8.0 * sig) return h_m;  // beyond 8 sigma h_T - h < 1e-17 sigma
  if (h_m < -8.0 * sig) return average_gap_m(h_m, sig);
  double g, Phi;
  average_gap_ratio(gap_table(), h_m / sig, g, Phi);
  return std::max(sig * g, 1e-6 * sig);
}

ReynoldsFilm::ReynoldsFilm(const FaceProfile& profile, int cells, double sigma)
    : ReynoldsFilm(profile,
                   cells >= 4 ? uniform_cell_faces(profile, cells)
                              : throw std::invalid_argument("ReynoldsFilm: need at least 4 cells"),
                   sigma) {}

ReynoldsFilm::ReynoldsFilm(const FaceProfile& profile, std::vector<double> faces, double sigma)
    : n_(static_cast<int>(faces.size()) - 1), sigma_(sigma), zf_(std::move(faces)) {
  validate(profile);
  if (n_ < 4) throw std::invalid_argument("ReynoldsFilm: need at least 4 cells");
  if (!(sigma >= 0.0) || !std::isfinite(sigma))
    throw std::invalid_argument("ReynoldsFilm: roughness sigma must be >= 0");
  if (std::abs(zf_.front() - profile.bottom_z_m()) > 1e-12 * profile.width_m() ||
      std::abs(zf_.back() - profile.top_z_m()) > 1e-12 * profile.width_m())
    throw std::invalid_argument("ReynoldsFilm: the cell faces must span the face");
  for (int i = 0; i < n_; ++i)
    if (!(zf_[i + 1] > zf_[i]) || !std::isfinite(zf_[i + 1]))
      throw std::invalid_argument("ReynoldsFilm: cell faces must increase strictly");
  z0_ = zf_.front();
  width_ = zf_.back() - z0_;
  dz_ = 0.0;
  for (int i = 0; i < n_; ++i) dz_ = std::max(dz_, zf_[i + 1] - zf_[i]);
  const int m = 2 * n_ + 1;
  z_node_.resize(m);
  recess_node_.resize(m);
  h_node_.assign(m, 0.0);
  h_nom_.assign(m, 0.0);
  dhT_node_.assign(m, 1.0);
  for (int i = 0; i < n_; ++i) {
    z_node_[2 * i] = zf_[i];
    z_node_[2 * i + 1] = 0.5 * (zf_[i] + zf_[i + 1]);
  }
  z_node_[m - 1] = zf_.back();
  for (int k = 0; k < m; ++k) recess_node_[k] = profile.recess_at(z_node_[k]);
  const std::size_t N = static_cast<std::size_t>(n_);
  zc_.resize(N);
  for (int i = 0; i < n_; ++i) zc_[i] = z_node_[2 * i + 1];
  for (auto* v :
       {&lo_, &hi_, &w_, &c_, &hlo_, &hhi_, &hc_, &src_, &bound_, &sq_, &cp_, &pa_, &pb_, &p_})
    v->assign(N, 0.0);
  for (int i = 0; i < n_; ++i) {
    lo_[i] = zf_[i];
    hi_[i] = zf_[i + 1];
    w_[i] = hi_[i] - lo_[i];
    c_[i] = zc_[i];
  }
  // Buckets for cell_at(): 4 per cell, each the cell holding its start.
  const int nb = 4 * n_;
  bucket_scale_ = nb / width_;
  bucket_.resize(static_cast<std::size_t>(nb) + 1);
  for (int j = 0, i = 0; j <= nb; ++j) {
    const double zb = z0_ + j / bucket_scale_;
    while (i + 1 < n_ && zf_[static_cast<std::size_t>(i + 1)] <= zb) ++i;
    bucket_[static_cast<std::size_t>(j)] = i;
  }
  K_.assign(N + 1, 0.0);
  R_.assign(N + 1, 0.0);
  G_.assign(N, 0.0);
  G_inv_.assign(N, 0.0);
  crh_.assign(N, 0.0);
  crs_.assign(N, 0.0);
  pe_.assign(N, 0.0);
  hs_cav_.assign(N, 0);
  inv_12d_.assign(N + 1, 0.0);
  for (int i = 1; i < n_; ++i) inv_12d_[i] = 1.0 / (12.0 * (zc_[i] - zc_[i - 1]));
  cav_.assign(N, 0);
  cav_next_.assign(N, 0);
}

void ReynoldsFilm::set_gap(double h_min, double twist) {
  if (!((h_min > 0.0 || sigma_ > 0.0) && std::isfinite(h_min)) || !std::isfinite(twist))
    throw std::invalid_argument(
        "ReynoldsFilm::set_gap: need a finite twist and h_min, > 0 for smooth surfaces");
  const int m = 2 * n_ + 1;
  // recess + twist (z - z0) - its smallest value over the face, refined by the parabola
  // through the smallest node and its neighbours (exact for a parabolic face); kept for the
  // next call of the same twist (the cycle's rings keep theirs).
  if (!(twist == twist_) || shape_.empty()) {
    twist_ = twist;
    shape_.resize(m);
    int k_min = 0;
    for (int k = 0; k < m; ++k) {
      shape_[k] = recess_node_[k] + twist * (z_node_[k] - z0_);
      if (shape_[k] < shape_[k_min]) k_min = k;
    }
    double y_min = shape_[k_min];
    shape_z_min_ = z_node_[k_min];
    if (k_min > 0 && k_min < m - 1) {
      // The parabola through the node and its neighbours (Newton form about the node).
      const double y0 = shape_[k_min - 1], y1 = shape_[k_min], y2 = shape_[k_min + 1];
      const double d1 = z_node_[k_min] - z_node_[k_min - 1],
                   d2 = z_node_[k_min + 1] - z_node_[k_min];
      const double f01 = (y1 - y0) / d1, f12 = (y2 - y1) / d2, c = (f12 - f01) / (d1 + d2);
      if (c > 0.0) {
        const double slope = f01 + c * d1;
        y_min = y1 - 0.25 * slope * slope / c;
        shape_z_min_ -= 0.5 * slope / c;
      }
    }
    for (double& v : shape_) v -= y_min;
  }
  z_min_ = shape_z_min_;
  h_min_ = h_min;
  gap_set_ = true;
  const GapInterval* table = gap_table();
  const double sig = sigma_, h_far = sig > 0.0 ? 8.0 * sig : -kInf, floor = 1e-6 * sig;
  const double inv_sig = sig > 0.0 ? 1.0 / sig : 0.0;
  double h_least = kInf;
  for (int k = 0; k < m; ++k) {
    const double hn = h_min + shape_[k];
    h_nom_[k] = hn;
    if (hn >= h_far) {  // beyond 8 sigma h_T - h < 1e-17 sigma (and smooth: h_T = h)
      dhT_node_[k] = 1.0;
      h_node_[k] = hn;
    } else if (k > 0 && hn == h_nom_[k - 1]) {  // a flat land: the same gap again
      h_node_[k] = h_node_[k - 1];
      dhT_node_[k] = dhT_node_[k - 1];
    } else if (hn < -8.0 * sig) {
      h_node_[k] = average_gap_m(hn, sig);
      dhT_node_[k] = 0.0;
    } else {
      double g, Phi;
      average_gap_ratio(table, hn * inv_sig, g, Phi);
      h_node_[k] = std::max(sig * g, floor);
      dhT_node_[k] = Phi;
    }
    h_least = std::min(h_least, h_node_[k]);
  }
  h_least_ = h_least;
  restore_cut_cell();
  // Per cell: its gaps, d(film volume)/d(h_min) and the viscosity-free conductance of its
  // lower face h^3 / (12 d) and its inverse (prepare() divides by mu; the cut cell and the
  // film's end faces are its own).
  const double *const hn = h_node_.data(), *const dT = dhT_node_.data(), *const w = w_.data(),
               *const d = inv_12d_.data();
  double *const hlo = hlo_.data(), *const hc = hc_.data(), *const hhi = hhi_.data(),
               *const sq = sq_.data(), *const G = G_.data(), *const Gi = G_inv_.data();
  const bool rough = sig > 0.0;
  for (int i = 0; i < n_; ++i) {
    const double h0 = hn[2 * i];
    hlo[i] = h0;
    hc[i] = hn[2 * i + 1];
    hhi[i] = hn[2 * i + 2];
    sq[i] = rough ? w[i] * dT[2 * i + 1] : w[i];
    G[i] = h0 * h0 * h0 * d[i];
  }
  for (int i = 1; i < n_; ++i) Gi[i] = 1.0 / G[i];
}

int ReynoldsFilm::cell_at(double z) const {
  // The last face at or below z (clamped to the cells), as std::upper_bound would find it:
  // from the bucket's first cell on (buckets of equal width over the face).
  const double x = (z - z0_) * bucket_scale_;
  if (!(x >= 0.0)) return 0;
  const int nb = static_cast<int>(bucket_.size()) - 1;
  int i = bucket_[static_cast<std::size_t>(x < nb ? static_cast<int>(x) : nb)];
  while (i > 0 && zf_[static_cast<std::size_t>(i)] > z) --i;  // a bucket start rounded up
  while (i + 1 < n_ && zf_[static_cast<std::size_t>(i + 1)] <= z) ++i;
  return i;
}

int ReynoldsFilm::node_interval(double z) const {
  const int i = cell_at(z);
  return std::min(2 * i + (z >= zc_[i] ? 1 : 0), 2 * n_ - 1);
}

double ReynoldsFilm::dhT_at(double z) const {
  const int k = node_interval(z);
  const double t = (z - z_node_[k]) / (z_node_[k + 1] - z_node_[k]);
  return dhT_node_[k] + t * (dhT_node_[k + 1] - dhT_node_[k]);
}

double ReynoldsFilm::gap_at(double z) const {
  const int k = node_interval(z);
  const double t = (z - z_node_[k]) / (z_node_[k + 1] - z_node_[k]);
  return h_node_[k] + t * (h_node_[k + 1] - h_node_[k]);
}

void ReynoldsFilm::restore_cut_cell() {
  if (cut_ < 0) return;
  const int i = cut_;
  lo_[i] = zf_[i];
  hi_[i] = zf_[i + 1];
  w_[i] = hi_[i] - lo_[i];
  c_[i] = zc_[i];
  hlo_[i] = h_node_[2 * i];
  hc_[i] = h_node_[2 * i + 1];
  hhi_[i] = h_node_[2 * i + 2];
  sq_[i] = sigma_ > 0.0 ? w_[i] * dhT_node_[2 * i + 1] : w_[i];
  cut_ = -1;
}

void ReynoldsFilm::prepare(const FilmFlow& f, double z_in) {
  const double U = f.sliding_velocity_m_s, mu = f.viscosity_Pa_s, top = top_z_m();
  u_m_ = -0.5 * U;
  p_bc_lo_ = f.p_bottom_Pa;
  p_bc_hi_ = f.p_top_Pa;
  a_ = 0;
  b_ = n_ - 1;
  dry_len_ = dry_mom_ = 0.0;
  p_lead_ = U > 0.0 ? f.p_top_Pa : f.p_bottom_Pa;
  // The cells are the grid's but for the inlet cell, cut at z_in when starved (a cell
  // thinner than 1e-6 of its width is dropped: its pressure is the meniscus's).
  restore_cut_cell();
  if (U < 0.0 && z_in > z0_) {
    a_ = cell_at(z_in);
    if (hi_[a_] - z_in < 1e-6 * w_[a_]) ++a_;
    if (a_ <= b_ && z_in > lo_[a_]) {
      cut_ = a_;
      lo_[a_] = z_in;
    }
    dry_len_ = z_in - z0_;
    dry_mom_ = 0.5 * (z_in * z_in - z0_ * z0_);
  } else if (U > 0.0 && z_in < top) {
    b_ = cell_at(z_in);
    if (z_in - lo_[b_] < 1e-6 * w_[b_]) --b_;
    if (b_ >= a_ && z_in < hi_[b_]) {
      cut_ = b_;
      hi_[b_] = z_in;
    }
    dry_len_ = top - z_in;
    dry_mom_ = 0.5 * (top * top - z_in * z_in);
  }
  dry_mom_ *= p_lead_;
  const double p_lo = std::min(f.p_top_Pa, f.p_bottom_Pa);
  const double p_trail = U > 0.0 ? f.p_bottom_Pa : f.p_top_Pa;
  const bool rough = sigma_ > 0.0;
  {
    const double* const zc = zc_.data();
    double* const bound = bound_.data();
    // Downstream of the smallest gap (centres beyond z_min in the liner's direction) the
    // cavity is vented to the trailing edge.
    // m: the first centre above z_min (centres increase).
    const double zm = z_min_;
    int m = std::min(std::max(cell_at(zm), 0), n_ - 1);
    while (m > 0 && zc[m - 1] > zm) --m;
    while (m < n_ && !(zc[m] > zm)) ++m;
    if (U > 0.0) {  // below: zc < zm (the centres at or below z_min but for one equal to it)
      int e = m;
      while (e > 0 && !(zc[e - 1] < zm)) --e;
      std::fill(bound, bound + e, p_trail);
      std::fill(bound + e, bound + n_, p_lo);
    } else if (U < 0.0) {
      std::fill(bound, bound + m, p_lo);
      std::fill(bound + m, bound + n_, p_trail);
    } else {
      std::fill(bound, bound + n_, p_lo);
    }
  }
  if (cut_ >= 0) {
    const int i = cut_;
    w_[i] = hi_[i] - lo_[i];
    c_[i] = 0.5 * (lo_[i] + hi_[i]);
    hlo_[i] = gap_at(lo_[i]);
    hhi_[i] = gap_at(hi_[i]);
    hc_[i] = gap_at(c_[i]);
    sq_[i] = w_[i] * (rough ? dhT_at(c_[i]) : 1.0);
    const bool downstream = (U > 0.0 && c_[i] < z_min_) || (U < 0.0 && c_[i] > z_min_);
    bound_[i] = downstream ? p_trail : p_lo;
  }
  if (a_ > b_) return;
  // Conductances h^3 / (12 mu d) at the faces, d the distance of the centres (set_gap()'s
  // h^3 / (12 d) over mu), and their inverses R; the Couette terms. The film's end faces
  // (half a cell to the edge pressure) and the faces next to a cut cell's moved centre are
  // their own.
  const double inv_mu = 1.0 / mu;
  {
    const double *const G = G_.data(), *const Gi = G_inv_.data(), *const hlo = hlo_.data(),
                 *const hhi = hhi_.data();
    double *const K = K_.data(), *const R = R_.data(), *const src = src_.data();
    const double um = u_m_;
    for (int i = a_ + 1; i <= b_; ++i) {
      K[i] = G[i] * inv_mu;
      R[i] = Gi[i] * mu;
    }
    for (int i = a_; i <= b_; ++i) src[i] = um * (hhi[i] - hlo[i]);
  }
  const auto cube = [](double h) { return h * h * h; };
  const auto own = [&](int i, double h, double dist) {
    K_[i] = cube(h) * inv_mu / (12.0 * dist);
    R_[i] = 1.0 / K_[i];
  };
  own(a_, hlo_[a_], c_[a_] - lo_[a_]);
  own(b_ + 1, hhi_[b_], hi_[b_] - c_[b_]);
  if (cut_ >= 0) {
    for (int i : {cut_, cut_ + 1})
      if (i > a_ && i <= b_) own(i, hlo_[i], c_[i] - c_[i - 1]);
  }
}

int ReynoldsFilm::active_set(const FilmFlow& f, Mode mode, double value, double damping, double& V,
                             bool& unbounded) {
  const bool reynolds = f.condition == CavitationCondition::Reynolds;
  if (mode == Mode::Load)
    return reynolds ? active_set_impl<true, true>(f, value, damping, V, unbounded)
                    : active_set_impl<false, true>(f, value, damping, V, unbounded);
  return reynolds ? active_set_impl<true, false>(f, value, damping, V, unbounded)
                  : active_set_impl<false, false>(f, value, damping, V, unbounded);
}

// kReynolds: the Reynolds condition (else Half-Sommerfeld); kLoad: V solved for the load
// `value` (else V = value given).
template <bool kReynolds, bool kLoad>
int ReynoldsFilm::active_set_impl(const FilmFlow& f, double value, double damping, double& V,
                                  bool& unbounded) {
  const double top = top_z_m();
  const double s = std::clamp(f.reference_split_z_m, z0_, top);
  const double p_ref_int = f.p_bottom_Pa * (s - z0_) + f.p_top_Pa * (top - s);
  unbounded = false;
  if (a_ > b_) {  // no film at all
    V = kLoad ? kInf : value;
    unbounded = kLoad;
    return 0;
  }
  const double p_scale =
      std::max({std::abs(f.p_top_Pa - f.p_bottom_Pa), std::abs(f.p_top_Pa), 1.0});
  const int max_steps = kActiveSetStepsPerCell * (b_ - a_ + 1) + 8;
  int release = 1;  // cells released at a receding cavity front per step (doubles, see below)
  bool doubling = true;  // off after the first overshoot (see below)
  // Local pointers: the loops below store chars (the cavity flags), which may alias anything,
  // and would otherwise reload every vector's data pointer after each store.
  const double* const K = K_.data();
  const double* const src = src_.data();
  const double* const sq = sq_.data();
  const double* const bound = bound_.data();
  double* const pav = pa_.data();
  double* const pbv = pb_.data();
  double* const pv = p_.data();
  char* const cav = cav_.data();
  char* const cav_next = cav_next_.data();
  const double* const wv = w_.data();
  const int a = a_, b = b_;
  const double* const R = R_.data();
  const double* const hlo = hlo_.data();
  double* const cr = cp_.data();  // per free cell: sums over the faces up to its lower one
  double* const crh = crh_.data();
  double* const crs = crs_.data();
  const double um = u_m_;
  for (int it = 1; it <= max_steps; ++it) {
    // The pressures on the current set, for dh_min/dt = 0 (pa_) and per unit dh_min/dt (pb_).
    // Cavitated rows (Reynolds) hold p = p_c. A run of free rows [i0, i1] between two known
    // pressures (an edge's, half a cell out, or a cavitated neighbour's) is solved in flux
    // form: its rows say q_{i+1} = q_i - V sq_i for the face fluxes
    //   q_j = K_j (p_{j-1} - p_j) + u_m h_j,
    // so q_j = q0 - V S_j (S_j: the cells' sq below face j) and, with R_j = 1 / K_j,
    //   p_i = p_L - sum_{j <= i} R_j (q_j - u_m h_j),
    // q0 from the pressure beyond the run's last face: the same linear system as the rows'
    // (Thomas would eliminate it with a division chain), by sums.
    double l0 = 0.0, l1 = 0.0;
    for (int i = a; i <= b;) {
      if (kReynolds && cav[i]) {
        pav[i] = bound[i];
        pbv[i] = 0.0;
        if (kLoad) l0 += wv[i] * bound[i];
        ++i;
        continue;
      }
      const int i0 = i;
      const double pL = i0 == a ? p_bc_lo_ : bound[i0 - 1];
      // The Couette fluxes relative to that of the film's least gap, u_m (h_j - h_ref): the
      // sums then hold differences of gaps (as the rows' u_m dh), exactly 0 on a flat land,
      // small where the resistances are large; with u_m h_j itself they cancel to the
      // pressures from terms ~ 6 mu U L / h^2, which deep in asperity contact (h_T << sigma)
      // swamp them in round-off (tests/ringgas/lubrication_reynolds_test.cpp, FlatFace).
      const double h_ref = h_least_;
      double CR = 0.0, CRh = 0.0, CRS = 0.0, S = 0.0, r_min = kInf, r_max = 0.0;
      for (; i <= b && !(kReynolds && cav[i]); ++i) {
        const double r = R[i];
        r_min = std::min(r_min, r);
        r_max = std::max(r_max, r);
        CR += r;
        CRh += r * (hlo[i] - h_ref);
        CRS += r * S;
        cr[i] = CR;
        crh[i] = CRh;
        crs[i] = CRS;
        S += sq[i];
      }
      const int i1 = i - 1;
      const double pR = i1 == b ? p_bc_hi_ : bound[i1 + 1];
      const double h_end = i1 == b ? hhi_[b] : hlo[i1 + 1];
      const double r = R[i1 + 1];
      r_min = std::min(r_min, r);
      r_max = std::max(r_max, r);
      if (r_max <= kFluxFormResistanceRange * r_min) {
        CR += r;
        CRh += r * (h_end - h_ref);
        CRS += r * S;
        const double q0a = (pL - pR + um * CRh) / CR, q0b = CRS / CR;
        for (int k = i0; k <= i1; ++k) {
          pav[k] = pL - q0a * cr[k] + um * crh[k];
          pbv[k] = crs[k] - q0b * cr[k];
        }
      } else {
        // Resistances over more than kFluxFormResistanceRange (faces deep in asperity
        // contact, h_T << sigma, beside open ones): the run's pressures hang on one flux whose
        // rounding the largest resistances amplify; the Thomas algorithm on its rows keeps
        // each pressure to its own neighbours' precision.
        double cp = 0.0, pa = 0.0, pb = 0.0;
        for (int k = i0; k <= i1; ++k) {
          const double sub = -K[k];  // the first row's meets cp = pa = pb = 0
          double r0 = -src[k];
          if (k == i0) r0 += K[i0] * pL;
          if (k == i1) r0 += K[i1 + 1] * pR;
          const double inv = 1.0 / (K[k] + K[k + 1] - sub * cp);
          cp = -K[k + 1] * inv;
          pa = (r0 - sub * pa) * inv;
          pb = (-sq[k] - sub * pb) * inv;
          cr[k] = cp;
          pav[k] = pa;
          pbv[k] = pb;
        }
        for (int k = i1 - 1; k >= i0; --k) {
          pav[k] -= cr[k] * pav[k + 1];
          pbv[k] -= cr[k] * pbv[k + 1];
        }
      }
      for (int k = i0; k <= i1; ++k) {
        const double pa = pav[k], pb = pbv[k];
        if (kLoad) {
          if (!kReynolds && cav[k]) {  // Half-Sommerfeld: the load at the cavity's pressure
            l0 += wv[k] * bound[k];
          } else {
            l0 += wv[k] * pa;
            l1 += wv[k] * pb;
          }
        }
      }
    }
    // The load's parts (L0 + V L1: the load at V on the current set; cavitated cells at their
    // cavity pressure).
    double L0 = dry_len_ * p_lead_ - p_ref_int + l0, L1 = l1;
    // V: given, or from the load, linear in V on the current set.
    if (!kLoad) {
      V = value;
    } else {
      // W_film(V) - c max(V, 0) = value: the damping resists separation only.
      const bool approach = L1 < 0.0 && (value - L0) / L1 <= 0.0;
      if (!approach) L1 -= damping;
      if (!(L1 < 0.0)) {
        // Every cell cavitated: the load is that of the cavity pressures whatever dh/dt > 0.
        // If the target lies above it, some cell must carry film: free the one that fills
        // first as dh/dt falls from +inf (the largest threshold V_i at which its mass balance
        // g_i = g0_i + V_i w_i, or for Half-Sommerfeld its pressure, reaches the cavity's).
        if (value <= L0 + 1e-12 * std::max({std::abs(L0), std::abs(value), 1.0})) {
          unbounded = true;
          V = kInf;
          for (int i = a; i <= b; ++i) pv[i] = pav[i];
          return it;  // every cell cavitated, consistent for dh/dt -> +inf
        }
        int first = a;
        double v_first = -kInf;
        for (int i = a; i <= b; ++i) {
          double vi;
          if (kReynolds) {
            const double pl = i > a ? pav[i - 1] : p_bc_lo_;
            const double ph = i < b ? pav[i + 1] : p_bc_hi_;
            const double g0 = K[i] * (pav[i] - pl) - K[i + 1] * (ph - pav[i]) + src[i];
            vi = sq[i] > 1e-300 ? -g0 / sq[i] : -kInf;
          } else {
            vi = pbv[i] < 0.0 ? (bound[i] - pav[i]) / pbv[i] : -kInf;
          }
          if (vi > v_first) {
            v_first = vi;
            first = i;
          }
        }
        cav[first] = 0;
        release = 1;
        continue;
      }
      V = (value - L0) / L1;
    }
    // Pressures and the next set.
    double dp_max = 0.0;
    for (int i = a; i <= b; ++i) {
      pv[i] = pav[i] + V * pbv[i];
      dp_max = std::max(dp_max, std::abs(pv[i] - bound[i]));
    }
    const double tol_p = 1e-12 * std::max(p_scale, dp_max);
    bool changed = false, added = false;
    for (int i = a; i <= b; ++i) {
      char next;
      if (!kReynolds || !cav[i]) {
        next = pv[i] < bound[i] - tol_p ? 1 : 0;
        added = added || next;
      } else {
        // Mass imbalance of the Reynolds operator at the cavity pressure (>= 0 to stay).
        const double pl = i > a ? pv[i - 1] : p_bc_lo_;
        const double ph = i < b ? pv[i + 1] : p_bc_hi_;
        const double pi = pv[i];
        const double Vw = V * sq[i];
        const double g = K[i] * (pi - pl) - K[i + 1] * (ph - pi) + src[i] + Vw;
        const double tol_g =
            1e-10 * (std::abs(src[i]) + std::abs(Vw)) + 1e-13 * (K[i] + K[i + 1]) * p_scale;
        next = g < -tol_g ? 0 : 1;
      }
      cav_next[i] = next;
      changed = changed || next != cav[i];
    }
    // Half-Sommerfeld: the set only cuts the load; with V given one solve is the answer.
    if (!kReynolds && !kLoad) {
      if (changed) std::copy(cav_next + a, cav_next + b + 1, cav + a);
      return it;
    }
    if (!changed) return it;
    // Inside a cavity g = u_m dh + V w >= 0 wherever the film diverges, so the plain active
    // set frees one cell per front and step. A front that keeps receding frees 1, 2, 4, ...
    // cells (its cavity's next cells in the same direction); an overshoot re-cavitates the
    // cells with p < p_c at once and starts the count again: O(log N) steps from a cold start.
    if (kReynolds && release > 1) {
      for (int i = a; i <= b; ++i) {
        if (!(cav[i] && !cav_next[i])) continue;
        const bool from_below = i > a && !cav[i - 1];
        const bool from_above = i < b && !cav[i + 1];
        if (from_below == from_above) continue;
        const int dir = from_below ? 1 : -1;
        for (int j = i + dir, k = 1; k < release && j >= a && j <= b && cav[j]; j += dir, ++k)
          cav_next[j] = 0;
      }
    }
    // An overshoot after a doubled release turns the doubling off for this solve: on a
    // flat land downstream of a wedge the doubling otherwise cycles (free 1, 2, 4 cells, all
    // re-cavitate, again), and the plain active set is finite (one cell per front and step).
    if (added && release > 1) doubling = false;
    release = added || !doubling ? 1 : 2 * release;
    std::copy(cav_next + a, cav_next + b + 1, cav + a);
  }
  return -1;  // not converged
}

// integral of dz / h over a length L where h runs linearly from h0 to h1 (exact; the series
// of ln(h1/h0)/(h1 - h0) in eps = (h1 - h0)/(h1 + h0) where the gap varies little).
// atanh(e) / e = sum e^2j / (2j + 1): to e^14 for |e| < 0.15 (the next term < 4e-15 of it;
// the logarithm beyond).
namespace {
// atanh(e) / e for e^2 = e2 < 0.15^2 (the series above; Estrin's scheme: a short chain of
// dependent multiplications).
inline double atanh_ratio(double e2) {
  const double e4 = e2 * e2;
  // e^2 < 1e-3: four terms (the fifth, e^8 / 9, below 1.2e-13 of the sum)
  if (e2 < 1e-3) return (1.0 + e2 * (1.0 / 3.0)) + e4 * (1.0 / 5.0 + e2 * (1.0 / 7.0));
  const double e8 = e4 * e4;
  const double a = 1.0 + e2 * (1.0 / 3.0), b = 1.0 / 5.0 + e2 * (1.0 / 7.0);
  const double c = 1.0 / 9.0 + e2 * (1.0 / 11.0), d = 1.0 / 13.0 + e2 * (1.0 / 15.0);
  return (a + e4 * b) + e8 * (c + e4 * d);
}
}  // namespace

double ReynoldsFilm::inv_h(double h0, double h1, double L) {
  const double r = 1.0 / (h1 + h0);
  const double e = (h1 - h0) * r;
  if (std::abs(e) < 0.15) return 2.0 * L * r * atanh_ratio(e * e);
  return L * std::log(h1 / h0) / (h1 - h0);
}

// inv_h over a cell's two halves of length L each (gaps h0, hc, h1): one division for both
// where both take the series.
inline double ReynoldsFilm::inv_h_cell(double h0, double hc, double h1, double L) {
  const double s0 = h0 + hc, s1 = hc + h1;
  const double d = 1.0 / (s0 * s1);
  const double r0 = s1 * d, r1 = s0 * d;  // 1 / s0, 1 / s1
  const double e0 = (hc - h0) * r0, e1 = (h1 - hc) * r1;
  if (std::abs(e0) < 0.15 && std::abs(e1) < 0.15)
    return 2.0 * L * (r0 * atanh_ratio(e0 * e0) + r1 * atanh_ratio(e1 * e1));
  return inv_h(h0, hc, L) + inv_h(hc, h1, L);
}

// Streamers of fraction min(1, h_c / h) on a half cell: integral min(1, h_c / h) / h dz.
double ReynoldsFilm::streamer_half(double h0, double h1, double h_c, double L) {
  if (h0 >= h_c && h1 >= h_c) return h_c * L / (h0 * h1);
  return std::min(1.0, 2.0 * h_c / (h0 + h1)) * inv_h(h0, h1, L);
}

// streamer_half over a cell's two halves (length L each): h_c L (1 / (h0 hc) + 1 / (hc h1))
// with one division where the streamers fill neither half.
double ReynoldsFilm::streamer_cell(double h0, double hc, double h1, double h_c, double L) {
  if (h0 >= h_c && hc >= h_c && h1 >= h_c) return h_c * L * (h0 + h1) / (h0 * hc * h1);
  return streamer_half(h0, hc, h_c, L) + streamer_half(hc, h1, h_c, L);
}

// The gap at z in node interval k (no search).
double ReynoldsFilm::gap_in(int k, double z) const {
  const double t = (z - z_node_[k]) / (z_node_[k + 1] - z_node_[k]);
  return h_node_[k] + t * (h_node_[k + 1] - h_node_[k]);
}

// The node intervals' pieces of [za, zb] (za <= zb) with the gap at their ends: f(h0, h1, L)
// summed (the gap is linear between nodes; interior ends are nodes, read, not interpolated),
// from node interval k, the one holding za (node_interval(za), or node_in() where the nodes
// around are known).
template <class Piece>
double ReynoldsFilm::sum_from(int k, double za, double zb, Piece f) const {
  double sum = 0.0;
  double z = za;
  double h0 = gap_in(k, za);
  const int last = 2 * n_;  // the last node
  for (; zb - z > 1e-15 * dz_; ++k) {
    double zn, h1;
    if (k + 1 > last) {
      zn = zb;
      h1 = gap_at(zb);
    } else if (z_node_[k + 1] < zb) {
      zn = z_node_[k + 1];
      h1 = h_node_[k + 1];
    } else {
      zn = zb;
      h1 = gap_in(k, zb);
    }
    if (zn > z) sum += f(h0, h1, zn - z);
    if (zn > z) {
      z = zn;
      h0 = h1;
    }
  }
  return sum;
}

template <class Piece>
double ReynoldsFilm::sum_pieces(double za, double zb, Piece f) const {
  return sum_from(node_interval(za), za, zb, f);
}

// integral of dz / h over [za, zb] (za <= zb) of the gap linear between nodes.
double ReynoldsFilm::full_integral(double za, double zb) const {
  return sum_pieces(za, zb, [](double h0, double h1, double L) { return inv_h(h0, h1, L); });
}

double ReynoldsFilm::streamer_piece(double h0, double h1, double h_c, double L) {
  return h0 >= h_c && h1 >= h_c ? h_c * L / (h0 * h1)
                                : std::min(1.0, 2.0 * h_c / (h0 + h1)) * inv_h(h0, h1, L);
}

double ReynoldsFilm::streamer_integral(double za, double zb, double h_c) const {
  return sum_pieces(za, zb, [h_c](double h0, double h1, double L) {
    return streamer_piece(h0, h1, h_c, L);
  });
}

// node_interval(z) for z in [z_node_[k0], z_node_[k0 + 3]] (no search; the same k).
int ReynoldsFilm::node_in(int k0, double z) const {
  int k = k0;
  while (k < k0 + 3 && k < 2 * n_ - 1 && z_node_[k + 1] <= z) ++k;
  return k;
}

FilmSolution ReynoldsFilm::post(const FilmFlow& f, double V, double z_in, double& inflow) {
  const bool reynolds = f.condition == CavitationCondition::Reynolds;
  const double U = f.sliding_velocity_m_s, mu = f.viscosity_Pa_s, top = top_z_m();
  FilmSolution r;
  r.squeeze_velocity_m_s = V;
  r.inlet_z_m = z_in;
  const double s = std::clamp(f.reference_split_z_m, z0_, top);
  double load = dry_len_ * p_lead_ - (f.p_bottom_Pa * (s - z0_) + f.p_top_Pa * (top - s));
  double mom =
      dry_mom_ - 0.5 * (f.p_bottom_Pa * (s * s - z0_ * z0_) + f.p_top_Pa * (top * top - s * s));
  r.max_pressure_Pa = dry_len_ > 0.0 ? p_lead_ : -kInf;
  inflow = 0.0;
  if (a_ > b_) {
    r.load_N_per_m = load;
    r.load_moment_N = mom;
    return r;
  }
  // Effective pressure (Half-Sommerfeld: cut at the cavity's) and cavity flags.
  const double* pe = p_.data();
  const char* cavf = cav_.data();
  if (!reynolds) {
    for (int i = a_; i <= b_; ++i) {
      pe_[i] = std::max(p_[i], bound_[i]);
      hs_cav_[i] = p_[i] < bound_[i] ? 1 : 0;
    }
    pe = pe_.data();
    cavf = hs_cav_.data();
  }
  // The load and its moment, the axial pressure force -integral (p - p_ref) dh (its p_ref
  // part from the gaps at the wet region's ends and at the split: the cells' dh add up), the
  // Poiseuille shear.
  double poise = 0.0, pdh = 0.0, p_max = r.max_pressure_Pa;
  {
    const double *const w = w_.data(), *const c = c_.data(), *const hlo = hlo_.data(),
                 *const hhi = hhi_.data();
    double below = p_bc_lo_;
    for (int i = a_; i <= b_; ++i) {
      const double p = pe[i];
      load += w[i] * p;
      mom += w[i] * c[i] * p;
      pdh += p * (hhi[i] - hlo[i]);
      p_max = std::max(p_max, p);
      poise += hlo[i] * (p - below);
      below = p;
    }
  }
  const int i_s = static_cast<int>(std::upper_bound(c_.begin() + a_, c_.begin() + b_ + 1, s) -
                                   c_.begin());  // the first wet centre above the split
  const double h_s = i_s <= b_ ? hlo_[i_s] : hhi_[b_];
  const double paxial =
      -pdh + f.p_bottom_Pa * (h_s - hlo_[a_]) + f.p_top_Pa * (hhi_[b_] - h_s);
  r.max_pressure_Pa = p_max;
  poise += hhi_[b_] * (p_bc_hi_ - pe[b_]);
  r.load_N_per_m = load;
  r.load_moment_N = mom;
  r.poiseuille_N_per_m = -0.5 * poise;
  r.pressure_axial_N_per_m = paxial;
  // The full cells' Couette shear (the exact integral of 1/h over their two halves) and width.
  double couette = 0.0;
  {
    const double *const w = w_.data(), *const hlo = hlo_.data(), *const hhi = hhi_.data(),
                 *const hc = hc_.data();
    double wet = 0.0;
    for (int i = a_; i <= b_; ++i) {
      if (cavf[i]) continue;
      couette += i == cut_ ? full_integral(lo_[i], hi_[i])
                           : inv_h_cell(hlo[i], hc[i], hhi[i], 0.5 * w[i]);
      wet += w[i];
    }
    r.wetted_width_m = wet;
  }
  // The rupture points and the cavities' streamers, walking in the direction the liner carries
  // the oil (down for U > 0). Where the film ruptures (Reynolds) dp/dz = 0, so its flux is
  // the Couette flux of the gap there: u_m h(z_c) = q(z_c). The finite-volume fluxes are
  // conservative (q changes by -V w across a cell), so the rupture point solves
  // u_m h(z) = q_f - V (z - z_f) from the flux q_f at the last full cell's downstream face z_f:
  // second order, as the flux is (placing z_c by the pressures alone is first order, and the
  // streamers' shear depends on h_c = h(z_c) to first order).
  const bool down = U > 0.0;
  const int dir = down ? -1 : 1, stop = down ? a_ - 1 : b_ + 1;
  double h_c = down ? hhi_[b_] : hlo_[a_];
  for (int i = down ? b_ : a_; i != stop;) {
    // A run of full cells [i, e) (their shear and width are summed above).
    int e = i;
    while (e != stop && !cavf[e]) e += dir;
    double z_c = kInf;  // rupture inside the next (cavitated) cell, if located
    bool first_done = false;       // the next cell's streamers summed with z_c (fast path)
    double first_streamers = 0.0;
    if (e != i && e != stop) {
      const int i1 = e - dir, i2 = e;
      const double face = down ? lo_[i1] : hi_[i1];
      const double far = down ? lo_[i2] : hi_[i2];
      // The face, the next cell's far face and (uncut) the centre are nodes: read, not
      // interpolated.
      const int nf = down ? 2 * i1 : 2 * i1 + 2, nfar = down ? 2 * i2 : 2 * i2 + 2;
      const bool face_node = z_node_[nf] == face, far_node = z_node_[nfar] == far;
      z_c = face;
      if (!reynolds) {
        // Half-Sommerfeld: the Sommerfeld pressure crosses p_c linearly between the centres.
        const double d1 = p_[i1] - bound_[i1], d2 = bound_[i2] - p_[i2];
        if (d1 + d2 > 0.0) z_c = c_[i1] + (c_[i2] - c_[i1]) * d1 / (d1 + d2);
      } else if (U != 0.0) {
        const double q_f = down ? -K_[i1] * (p_[i1] - p_[i2]) + u_m_ * hlo_[i1]
                                : -K_[i1 + 1] * (p_[i2] - p_[i1]) + u_m_ * hhi_[i1];
        const double Vf = sigma_ > 0.0 ? V * (face_node ? dhT_node_[nf] : dhT_at(face)) : V;
        const auto psi = [&](double z) { return u_m_ * gap_at(z) - q_f + Vf * (z - face); };
        const auto psi_node = [&](int k) {
          return u_m_ * h_node_[k] - q_f + Vf * (z_node_[k] - face);
        };
        // The gap is linear between nodes (spacing dz/2): psi is piecewise linear, its first
        // root beyond the last full centre is found exactly.
        double za = c_[i1], fa = u_m_ * hc_[i1] - q_f + Vf * (za - face);
        // The first node beyond za in the direction of the walk.
        int kn;
        if (i1 != cut_) {
          kn = nf;
        } else {
          kn = node_interval(za);
          if (down) {
            if (z_node_[kn] >= za - 1e-9 * w_[i1]) --kn;
          } else {
            ++kn;
            if (z_node_[kn] <= za + 1e-9 * w_[i1]) ++kn;
          }
          kn = std::clamp(kn, 0, 2 * n_);
        }
        for (int guard = 0; guard < 8; ++guard) {
          const double zn = z_node_[kn];
          const bool last = dir * (zn - far) >= 0.0 || kn == 0 || kn == 2 * n_;
          const double zb = last ? far : zn;
          const double fb = !last ? psi_node(kn) : far_node ? psi_node(nfar) : psi(far);
          if ((fa > 0.0) != (fb > 0.0)) {
            z_c = za + (zb - za) * fa / (fa - fb);
            break;
          }
          if (last) break;
          za = zb;
          fa = fb;
          kn += dir;
        }
      }
      // Between the last full centre and z_c the film is full: correct the midpoint sum for
      // the half cell beyond the centre and the part of the next cell the film still fills.
      const double half = std::abs(face - c_[i1]);
      const double lf = std::abs(z_c - c_[i1]);
      couette -= i1 != cut_ && face_node
                     ? inv_h(h_node_[nf], hc_[i1], half)
                     : full_integral(std::min(face, c_[i1]), std::max(face, c_[i1]));
      if (i1 != cut_ && i2 != cut_ && face_node && far_node) {
        // The end centre, the face, the next centre and its far face are four consecutive
        // nodes, k0 ... k0 + 3 upward: the integrals as full_integral() and gap_at() take
        // them (the same pieces, sums and interpolation), without a search.
        const int k0 = down ? nfar : 2 * i1 + 1;
        const double za = std::min(z_c, c_[i1]);
        couette += sum_from(node_in(k0, za), za, std::max(z_c, c_[i1]),
                            [](double h0, double h1, double L) { return inv_h(h0, h1, L); });
        h_c = gap_in(node_in(k0, z_c), z_c);
        const double zs = std::min(far, z_c);
        first_streamers = sum_from(node_in(k0, zs), zs, std::max(far, z_c),
                                   [h_c](double h0, double h1, double L) {
                                     return streamer_piece(h0, h1, h_c, L);
                                   });
        first_done = true;
      } else {
        couette += full_integral(std::min(z_c, c_[i1]), std::max(z_c, c_[i1]));
        h_c = gap_at(z_c);
      }
      if (U != 0.0 && !std::isfinite(r.rupture_z_m)) r.rupture_z_m = z_c;
      r.wetted_width_m += lf - half;
    }
    // The cavitated run [e, q): streamers of fraction h_c / h; in the first cell only beyond
    // z_c.
    int q = e;
    while (q != stop && cavf[q]) q += dir;
    for (int j = e; j != q; j += dir) {
      if (j == e && first_done) {
        couette += first_streamers;
      } else if (j == e && std::isfinite(z_c)) {
        const double far = down ? lo_[j] : hi_[j];
        couette += streamer_integral(std::min(far, z_c), std::max(far, z_c), h_c);
      } else if (j == cut_) {
        couette += streamer_integral(lo_[j], hi_[j], h_c);
      } else {
        couette += streamer_cell(hlo_[j], hc_[j], hhi_[j], h_c, 0.5 * w_[j]);
      }
    }
    i = q;
  }
  r.couette_N_per_m = -mu * U * couette;
  // Fluxes (up +) through the two edges of the wet region.
  const double q_lo = -K_[a_] * (pe[a_] - p_bc_lo_) + u_m_ * hlo_[a_];
  const double q_hi = -K_[b_ + 1] * (p_bc_hi_ - pe[b_]) + u_m_ * hhi_[b_];
  if (U > 0.0) {
    inflow = -q_hi;
    r.flux_out_m2_s = cavf[a_] ? std::abs(u_m_) * h_c : std::max(-q_lo, 0.0);
  } else if (U < 0.0) {
    inflow = q_lo;
    r.flux_out_m2_s = cavf[b_] ? std::abs(u_m_) * h_c : std::max(q_hi, 0.0);
  }
  return r;
}

FilmSolution ReynoldsFilm::solve_at_inlet(const FilmFlow& f, Mode mode, double value,
                                          double damping, double z_in, double& inflow) {
  prepare(f, z_in);
  double V = 0.0;
  bool unbounded = false;
  int it = active_set(f, mode, value, damping, V, unbounded);
  if (it < 0 && mode == Mode::Load) {
    // Safeguard (not met in the tests): bisection on the squeeze velocity, the load being
    // non-increasing in it (the complementarity solution of an M-matrix is monotone in the
    // right-hand side).
    const double Vs =
        std::max(1e-6, std::abs(f.sliding_velocity_m_s) * h_node_[2 * n_ / 2] / width_);
    const auto load_at = [&](double v) {
      double vv;
      bool ub;
      if (active_set(f, Mode::Squeeze, v, 0.0, vv, ub) < 0)
        throw std::runtime_error("ReynoldsFilm: the active set does not converge");
      double q;
      return post(f, v, z_in, q).load_N_per_m - damping * std::max(v, 0.0);
    };
    double lo = -Vs, hi = Vs;
    for (int k = 0; k < 60 && load_at(lo) < value; ++k) lo *= 2.0;
    for (int k = 0; k < 60 && load_at(hi) > value; ++k) hi *= 2.0;
    for (int k = 0; k < 100 && hi - lo > 1e-12 * Vs; ++k) {
      const double mid = 0.5 * (lo + hi);
      (load_at(mid) > value ? lo : hi) = mid;
    }
    V = 0.5 * (lo + hi);
    it = kActiveSetStepsPerCell * n_;
    if (active_set(f, Mode::Squeeze, V, 0.0, V, unbounded) < 0)
      throw std::runtime_error("ReynoldsFilm: the active set does not converge");
  } else if (it < 0) {
    throw std::runtime_error("ReynoldsFilm: the active set does not converge");
  }
  for (int i = 0; i < a_; ++i) p_[i] = p_lead_;
  for (int i = std::max(b_ + 1, 0); i < n_; ++i) p_[i] = p_lead_;
  FilmSolution r = post(f, V, z_in, inflow);
  r.iterations = it;
  r.unbounded_separation = unbounded;
  return r;
}

FilmSolution ReynoldsFilm::solve(const FilmFlow& f, Mode mode, double value, double damping) {
  if (!(f.viscosity_Pa_s > 0.0) || !std::isfinite(f.viscosity_Pa_s) || !std::isfinite(f.p_top_Pa) ||
      !std::isfinite(f.p_bottom_Pa) || !std::isfinite(f.sliding_velocity_m_s) ||
      !std::isfinite(value) || !(f.supply_film_m >= 0.0))
    throw std::invalid_argument(
        "ReynoldsFilm: need viscosity > 0, finite pressures, velocity and target, supply >= 0, "
        "damping >= 0");
  if (!gap_set_) throw std::logic_error("ReynoldsFilm: set_gap() first");
  const double U = f.sliding_velocity_m_s, top = top_z_m();
  const double z_lead = U > 0.0 ? top : z0_;
  double inflow = 0.0;
  FilmSolution flooded = solve_at_inlet(f, mode, value, damping, z_lead, inflow);
  const double supply = std::abs(U) * f.supply_film_m;
  if (U == 0.0 || !std::isfinite(f.supply_film_m) || inflow <= supply) return flooded;
  // Starved: the inflow falls as the inlet moves toward the smallest gap.
  int its = flooded.iterations;
  double za = z_lead, fa = inflow - supply, zb = z_min_;
  FilmSolution r = solve_at_inlet(f, mode, value, damping, zb, inflow);
  its += r.iterations;
  double fb = inflow - supply;
  if (fb >= 0.0) {
    // Less oil than the Couette flux of the smallest gap: the liner's layer passes under the
    // face without filling the gap anywhere. No film pressure (dry upstream, the cavity's
    // downstream), no shear; the oil left on the liner is the supply.
    r.starved = true;
    r.iterations = its;
    r.couette_N_per_m = r.poiseuille_N_per_m = 0.0;
    r.wetted_width_m = 0.0;
    r.rupture_z_m = std::numeric_limits<double>::quiet_NaN();
    r.flux_out_m2_s = supply;
    return r;
  }
  int side = 0;
  for (int k = 0; k < 60; ++k) {
    const double zc = (za * fb - zb * fa) / (fb - fa);
    r = solve_at_inlet(f, mode, value, damping, zc, inflow);
    its += r.iterations;
    const double fc = inflow - supply;
    if (std::abs(fc) <= 1e-9 * supply || std::abs(zb - za) < 1e-9 * width_ / n_) break;
    if ((fc > 0.0) == (fa > 0.0)) {
      za = zc;
      fa = fc;
      if (side == -1) fb *= 0.5;  // Illinois
      side = -1;
    } else {
      zb = zc;
      fb = fc;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  r.starved = true;
  r.iterations = its;
  return r;
}

FilmSolution ReynoldsFilm::solve_with_squeeze(const FilmFlow& f, double V) {
  return solve(f, Mode::Squeeze, V, 0.0);
}

FilmSolution ReynoldsFilm::solve_with_load(const FilmFlow& f, double W, double damping) {
  return solve(f, Mode::Load, W, damping);
}

}  // namespace ringtwist::ringgas::lube
