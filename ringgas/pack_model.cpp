#include "ringgas/pack_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "mesh/cross_section.hpp"
#include "mesh/polygon.hpp"
#include "mesh/ring_placement.hpp"

namespace ringtwist::ringgas {

namespace {
constexpr double kPi = std::numbers::pi;
// The film's graded grid (film_grid.hpp, docs/lubrication.md "Cells"): h_ref = sigma / 10,
// half of the cells even. The grading's reference film sets how far the cells crowd toward an
// edge radius's tangency with a land, where the oil ring's wedge and rupture sit within a few
// um and the gap changes by a fraction of sigma: at 32 cells the cycle's minimum films are
// within 0.8 % (oil ring) and 0.2 % (top ring) of 192 cells with sigma / 10, 14 % and 0.7 %
// with 2 sigma (the grid used before; tests/ringgas/lubricated_cycle_grid_test.cpp).
constexpr double kGridReferenceRoughness = 0.1;
constexpr double kGridUniformShare = 0.5;
// Samples of the staggered films' inputs kept (at step ends; the prediction looks for one a
// quarter film step before the newest).
constexpr std::size_t kFilmSamples = 16;

int vertex_index(const std::vector<mesh::Point2>& poly, const mesh::Point2& p) {
  for (std::size_t i = 0; i < poly.size(); ++i)
    if ((poly[i] - p).norm() < 1e-12) return static_cast<int>(i);
  throw std::invalid_argument("internal: named corner is not a polygon vertex");
}
}  // namespace

PackModel::PackModel(const EngineCase& e, const PressureTrace& chamber)
    : e_(e), chamber_trace_(chamber), net_(e.gas) {
  omega_ = e.speed_rpm * 2.0 * kPi / 60.0;
  const int n = static_cast<int>(e.rings.size());
  top_land_ = net_.add_volume("top land", e.top_land_volume_m3, e.top_land_temperature_K);
  for (int k = 0; k < n; ++k) {
    const RingInPack& r = e.rings[k];
    behind_.push_back(
        net_.add_volume("behind " + r.name, r.groove_volume_m3, r.groove_temperature_K));
    if (k + 1 < n)
      land_.push_back(net_.add_volume("land below " + r.name, r.land_below_volume_m3,
                                      r.land_below_temperature_K));
  }
  chamber_ = net_.add_boundary("chamber", e.chamber_gas_temperature_K);
  crankcase_ = net_.add_boundary("crankcase", e.crankcase_temperature_K);
  path_chamber_ = net_.add_path("chamber - top land", chamber_, top_land_);
  for (int k = 0; k < n; ++k) {
    PackRing pr;
    pr.spec = &e.rings[k];
    pr.above = k == 0 ? top_land_ : land_[k - 1];
    pr.behind = behind_[k];
    pr.below = k + 1 < n ? land_[k] : crankcase_;
    const std::string& nm = e.rings[k].name;
    pr.path_upper = net_.add_path(nm + " upper flank", pr.above, pr.behind);
    pr.path_lower = net_.add_path(nm + " lower flank", pr.behind, pr.below);
    pr.path_gap = net_.add_path(nm + " end gap", pr.above, pr.below);
    pr.path_collapse = net_.add_path(nm + " face (collapse)", pr.above, pr.below);
    set_geometry(pr, static_cast<std::size_t>(k));
    rings_.push_back(pr);
  }
  layout_.network_size = net_.state_size();
  layout_.first_cumulative = net_.state_size() - 2 * net_.path_count();
  int s = net_.state_size();
  for (const PackRing& pr : rings_) {
    layout_.ring_position.push_back(pr.spec->mode == RingMode::NoTwist ? s : -1);
    if (pr.spec->mode == RingMode::NoTwist) s += 2;
  }
  if (e.lubrication.enabled) {
    for (std::size_t k = 0; k < rings_.size(); ++k) layout_.ring_film.push_back(s++);
    liner_temperature_ = e.lubrication.liner_temperature;
    if (liner_temperature_.distance_below_tdc_m.empty())
      liner_temperature_ =
          lube::linear_liner_temperature(430.0, 370.0, 2.0 * e.crank.crank_radius_m);
  }
  layout_.size = s;
  staggered_ = e.lubrication.enabled && e.lubrication.staggered_film;
  film_step_s_ = e.lubrication.film_step_deg * kPi / 180.0 / omega_;
  // The nodes the integrator may look back to: two of its longest steps (a root search, an
  // output row inside the last step).
  film_kept_s_ =
      2.0 * (e.cycle.max_step_deg > 0.0 ? e.cycle.max_step_deg : 5.0) * kPi / 180.0 / omega_ +
      2.0 * film_step_s_;
  tracks_.assign(rings_.size(), lube::FilmTrack{});
  samples_.assign(rings_.size(), {});
  seat_.assign(rings_.size(), Seat::Floating);
  film_memory_.assign(rings_.size(), FilmMemory{});
  boundary_p_.assign(static_cast<std::size_t>(net_.node_count()), 0.0);
}

std::vector<double> PackModel::initial_state() {
  restart_films();  // its evaluate() solves the films from this state
  std::vector<double> y(static_cast<std::size_t>(layout_.size), 0.0);
  for (int node = 0; node < net_.node_count(); ++node)
    if (!net_.is_boundary(node)) net_.set_volume_pressure(y.data(), node, e_.crankcase_pressure_Pa);
  net_.set_volume_pressure(y.data(), top_land_, chamber_trace_.pressure_Pa(0.0));
  // Each face's oil film where it carries its load at rest (quasi-static, dh/dt = 0).
  if (e_.lubrication.enabled) {
    net_.node_states(y.data(), boundary_p_, p_, T_);
    for (std::size_t k = 0; k < rings_.size(); ++k) {
      const PackRing& pr = rings_[k];
      const FaceLoads L = pr.face_loads({p_[pr.above], p_[pr.below], p_[pr.behind]});
      const lube::RingFilmResult fr = lube::solve_ring_film(
          *pr.film,
          film_inputs(k, piston_distance_m(e_.crank, 0.0), 0.0, 0.0, p_[pr.above], p_[pr.below],
                      pr.tension_line_load_N_m - L.inward_line_load_N_per_m));
      y[layout_.ring_film[k]] = fr.h_min_m / pr.roughness_m;
    }
  }
  // Seat each no-twist ring on the flank its initial force pushes it to.
  std::vector<RingState> rs;
  evaluate(0.0, y.data(), nullptr, nullptr, &rs);
  for (std::size_t k = 0; k < rings_.size(); ++k) {
    if (!layout_.has_motion(k)) continue;
    const bool up = rs[k].axial_force_N > 0.0;
    seat_[k] = up ? Seat::Upper : Seat::Lower;
    y[layout_.position(k)] = up ? rings_[k].clearance_m : 0.0;
  }
  forget_film_results();
  return y;
}

std::vector<double> PackModel::absolute_tolerances(double rel) const {
  std::vector<double> a = net_.state_scale();
  for (double& v : a) v *= rel;
  a.resize(static_cast<std::size_t>(layout_.size), 0.0);
  for (std::size_t k = 0; k < rings_.size(); ++k)
    if (layout_.has_motion(k)) {
      a[layout_.position(k)] = 1e-6 * rings_[k].clearance_m;
      a[layout_.velocity(k)] = 1e-6;
    }
  for (std::size_t k = 0; k < rings_.size(); ++k)
    if (layout_.has_film(k)) a[layout_.ring_film[k]] = 1e-6;  // y = h_min / sigma
  return a;
}

bool PackModel::rhs(double t, const double* y, double* dydt) {
  evaluate(t, y, dydt, nullptr, nullptr);
  for (int k = 0; k < layout_.size; ++k)
    if (!std::isfinite(dydt[k])) return false;
  return true;
}

void PackModel::evaluate(double t, const double* y, double* dydt, std::vector<double>* mdot,
                         std::vector<RingState>* rs, bool motion_only) {
  const double theta = omega_ * t;
  boundary_p_[chamber_] = chamber_trace_.pressure_Pa(theta * 180.0 / kPi);
  boundary_p_[crankcase_] = e_.crankcase_pressure_Pa;
  net_.node_states(y, boundary_p_, p_, T_);
  const double a_down = omega_ * omega_ * piston_distance_d2(e_.crank, theta);  // d2s/dt2
  const double v_down = omega_ * piston_distance_d1(e_.crank, theta);
  const double s_down = layout_.ring_film.empty() ? 0.0 : piston_distance_m(e_.crank, theta);
  area_.assign(static_cast<std::size_t>(net_.path_count()), 0.0);
  area_[path_chamber_] = e_.top_land_flow_area_m2;
  if (rs) rs->assign(rings_.size(), RingState{});
  std::vector<double> ring_force(rings_.size(), 0.0);
  for (std::size_t k = 0; k < rings_.size(); ++k) {
    // roots(): a floating ring's g are its gaps to the flanks, a seated one's its force.
    if (motion_only && (!layout_.has_motion(k) || seat_[k] == Seat::Floating)) continue;
    const PackRing& pr = rings_[k];
    const RingInPack& r = *pr.spec;
    const double pa = p_[pr.above], pg = p_[pr.behind], pb = p_[pr.below];
    const FaceLoads L = pr.face_loads({pa, pb, pg});
    const double inertia = r.mass_kg * a_down;  // +m d2s/dt2 up (SPEC 4.1)
    const bool moving = layout_.has_motion(k);
    double x = 0.0, v = 0.0;
    if (moving) {
      x = y[layout_.position(k)];
      v = y[layout_.velocity(k)];
    }
    RingState st;
    st.sliding_velocity_m_s = -v_down + v;
    // The liner reacts the net outward gas load at the contact point (its moment about the
    // centroid), and friction acts there too.
    double M =
        L.twisting_moment_Nm + liner_reaction_moment_Nm(pr.geometry, -L.inward_line_load_N_per_m,
                                                        pr.tension_line_load_N_m);
    double friction = 0.0;
    if (layout_.has_film(k)) {
      // The face's oil film (docs/lubrication.md): its friction replaces Eq. 12-13, and the
      // liner's reaction moves from the contact point to the film's centre of load.
      const int f = layout_.ring_film[k];
      lube::FilmTrackValues fv;
      double shear = 0.0, W = 0.0;  // the face's friction [N/m], up +; the radial load
      if (film_tracked(k, t)) {
        // The staggered film (film_track.hpp): between its nodes, its boundary friction with
        // the sliding velocity of now. Nodes are made as the integrator first asks for them
        // (from the samples of past step ends alone, so the film it sees does not depend on
        // when they are made). Its CVODE component stays constant.
        if (t > tracks_[k].last_time_s()) extend_film(k, t);
        fv = tracks_[k].at(t);
        fv.dh_min_dt_m_s = 0.0;
        const lube::RingFilmParameters& fp = pr.film->parameters();
        shear = fv.hydrodynamic_friction_N_per_m -
                fp.asperity.boundary_friction * fv.asperity_load_N_per_m *
                    std::tanh(st.sliding_velocity_m_s / fp.friction_velocity_m_s);
        W = pr.tension_line_load_N_m - L.inward_line_load_N_per_m;
      } else {
        const lube::RingFilmInputs in =
            film_inputs(k, s_down, st.sliding_velocity_m_s, pr.roughness_m * y[f], pa, pb,
                        pr.tension_line_load_N_m - L.inward_line_load_N_per_m);
        lube::RingFilmResult fr;
        try {
          // roots() after a step (motion_only) sees the step's final state, one Newton
          // correction away from the last right-hand side at the same time: it takes that
          // evaluation's film instead of solving its own (the friction differs by the
          // correction's effect; event times move by that over dF/dt, and an ensemble of
          // perturbed runs shows blow-by and friction errors against a 1e-9 reference no
          // larger than without: docs/lubrication.md "Cost"). At any other time (the root
          // search inside a step, after an event) the film is solved.
          FilmMemory& mem = film_memory_[k];
          if (motion_only && mem.t == t) {
            fr = mem.result;
          } else {
            fr = lube::film_rates(*pr.film, in);
            if (dydt) {  // a right-hand side (not an output row or a root check)
              mem.t = t;
              mem.result = fr;
            }
          }
        } catch (const std::runtime_error& ex) {
          film_failed(k, t, in.h_min_m, ex);
        }
        fv = lube::film_values(fr);
        shear = fr.friction_N_per_m();
        W = in.radial_load_N_per_m;
      }
      friction = (shear + fv.pressure_axial_N_per_m) * pr.contact_line_m;
      M += shear * pr.contact_line_m * pr.contact_lever_m +
           (fv.load_centre_z_m - pr.geometry.liner_contact.y()) * W * pr.contact_line_m;
      st.film_h_min_m = fv.h_min_m;
      st.film_hydrodynamic_load_N_m = fv.hydrodynamic_load_N_per_m;
      st.film_asperity_load_N_m = fv.asperity_load_N_per_m;
      st.film_wetted_width_m = fv.wetted_width_m;
      if (dydt) dydt[f] = fv.dh_min_dt_m_s / pr.roughness_m;
    } else {
      const double p_net = pr.tension_pressure_Pa + pg - 0.5 * (pa + pb);
      friction = liner_friction_N(e_.bore_m, r.ring.section.height_m, e_.oil_viscosity_Pa_s, p_net,
                                  st.sliding_velocity_m_s);
      M += friction * pr.contact_lever_m;
    }
    double F = L.axial_force_N + inertia + friction;
    st.friction_N = friction;
    st.axial_force_N = F;
    st.twisting_moment_Nm = M;
    if (moving) {
      if (seat_[k] == Seat::Floating)
        F += squeeze_force_N(r.squeeze_factor, e_.oil_viscosity_Pa_s, v, pr.lower_film,
                             pr.upper_film, x, pr.clearance_m - x, r.min_film_m);
      const double xc = std::clamp(x, 0.0, pr.clearance_m);
      st.area_above_m2 = (pr.clearance_m - xc) * pr.throat_top_m;
      st.area_below_m2 = xc * pr.throat_bottom_m;
      st.position_m = x;
      if (r.areas) st.face_gap_area_m2 = std::max(r.areas->lookup(F, M).face_m2, 0.0);
    } else {
      const InterpolatedAreas a = r.areas->lookup(F, M);
      st.area_above_m2 = std::max(a.above_m2, 0.0);
      st.area_below_m2 = std::max(a.below_m2, 0.0);
      st.clamped = a.clamped;
      st.face_gap_area_m2 = std::max(a.face_m2, 0.0);
      const double sum = st.area_above_m2 + st.area_below_m2;
      st.position_m = sum > 0 ? st.area_below_m2 / sum * pr.clearance_m : 0.5 * pr.clearance_m;
    }
    CollapseInput c;
    c.inward_gas_line_load_N_per_m = L.inward_line_load_N_per_m;
    c.tension_line_load_N_per_m = pr.tension_line_load_N_m;
    c.net_axial_force_N = F;
    c.seated_on_lower_flank = moving && seat_[k] == Seat::Lower;
    c.radius_m = pr.centroid_radius_m;
    c.youngs_modulus_Pa = r.ring.material.youngs_modulus_Pa;
    c.I_in_plane_m4 = pr.I_zz_m4;
    c.end_gap_m = r.ring.end_gap_m;
    st.collapse_area_m2 = collapse_area_m2(c);
    area_[pr.path_upper] = st.area_above_m2;
    area_[pr.path_lower] = st.area_below_m2;
    area_[pr.path_gap] = r.end_gap_area_m2;
    // The face path across the ring (land above - land below): opened by collapse (Eq. 21)
    // and by the light gap of a bore the ring does not follow. The two add: a collapsing ring
    // moves inward from where the bore's distortion left it.
    area_[pr.path_collapse] = st.collapse_area_m2 + st.face_gap_area_m2;
    ring_force[k] = F;
    if (rs) (*rs)[k] = st;
    if (dydt && moving) {
      const bool free = seat_[k] == Seat::Floating;
      dydt[layout_.position(k)] = free ? v : 0.0;
      dydt[layout_.velocity(k)] = free ? F / r.mass_kg : 0.0;
    }
  }
  last_force_ = ring_force;
  if (dydt || mdot) {
    scratch_.resize(static_cast<std::size_t>(layout_.size));
    net_.rates(y, boundary_p_, area_, dydt ? dydt : scratch_.data(), flow_);
    if (mdot) *mdot = flow_;
  }
}

void PackModel::roots(double t, const double* y, double* g) {
  // Only the seated no-twist rings' forces enter g: CVODE evaluates g after every step, and
  // the other rings' oil films would cost a film solve each (docs/lubrication.md "Cost").
  evaluate(t, y, nullptr, nullptr, nullptr, true);
  for (std::size_t k = 0; k < rings_.size(); ++k) {
    double g0 = 1.0, g1 = 1.0;
    const PackRing& pr = rings_[k];
    if (layout_.has_motion(k)) {
      const double F = last_force_[k];
      switch (seat_[k]) {
        case Seat::Floating:
          g0 = y[layout_.position(k)];
          g1 = pr.clearance_m - y[layout_.position(k)];
          break;
        case Seat::Lower:
          g0 = F - adhesion_force_N(pr.spec->adhesion_factor, pr.lower_film.wetted_area_m2);
          break;
        case Seat::Upper:
          g0 = -F - adhesion_force_N(pr.spec->adhesion_factor, pr.upper_film.wetted_area_m2);
          break;
      }
    }
    g[2 * k] = g0;
    g[2 * k + 1] = g1;
  }
}

bool PackModel::on_roots(double t, std::vector<double>& y, const std::vector<int>& fired) {
  forget_film_results();
  evaluate(t, y.data(), nullptr, nullptr, nullptr);
  bool changed = false;
  for (std::size_t k = 0; k < rings_.size(); ++k) {
    const PackRing& pr = rings_[k];
    if (!layout_.has_motion(k) || (fired[2 * k] == 0 && fired[2 * k + 1] == 0)) continue;
    double& x = y[layout_.position(k)];
    double& v = y[layout_.velocity(k)];
    const double e = pr.spec->restitution;
    const double Q_low = adhesion_force_N(pr.spec->adhesion_factor, pr.lower_film.wetted_area_m2);
    const double Q_up = adhesion_force_N(pr.spec->adhesion_factor, pr.upper_film.wetted_area_m2);
    const double F = last_force_[k];
    if (seat_[k] == Seat::Floating) {
      const bool lower = fired[2 * k] != 0;
      const double Q = lower ? Q_low : Q_up;
      x = lower ? 0.0 : pr.clearance_m;
      const bool pushed_in = lower ? F <= Q : -F <= Q;
      if (lower ? v > 0.0 : v < 0.0) {
        // The gap opens: the ring comes out of the flank it sank into unseen (its return to
        // the flank right after a small rebound is missed, the gap restarting at zero). It was
        // seated there: it stays so while pushed in, or leaves from rest. Taken for an impact,
        // its rebound sent it back in, and with the force pulling away at ~1e-7 N it chattered
        // at the flank without end (100,000 events at one time: the lubricated case's oil ring
        // at 4 of 19 speeds from 1000 to 6000 rpm).
        if (pushed_in) seat_[k] = lower ? Seat::Lower : Seat::Upper;
        v = 0.0;
        changed = true;
        continue;
      }
      const double rebound = -e * v;  // Eq. 16
      ImpactEvent ev{static_cast<int>(k), omega_ * t * 180.0 / kPi, lower, v, rebound, false};
      if (std::abs(rebound) < kStickVelocity_m_s && pushed_in) {
        seat_[k] = lower ? Seat::Lower : Seat::Upper;
        v = 0.0;
        ev.velocity_after_m_s = 0.0;
        ev.seated = true;
      } else {
        v = rebound;
      }
      impacts_.push_back(ev);
      changed = true;
    } else if ((seat_[k] == Seat::Lower && F > Q_low) || (seat_[k] == Seat::Upper && -F > Q_up) ||
               fired[2 * k] > 0) {
      // Lift-off (Eq. 15). CVODE reports a rising root where g = (force pulling away) -
      // adhesion has turned >= 0; evaluated again here the force can fall a rounding short of
      // the adhesion (the oil film's warm-started active set), and a ring left seated past its
      // root would stay glued to the flank until the force turned back (the lubricated case's
      // oil ring held 36 N on its upper flank for 200 deg): a rising root lifts off.
      seat_[k] = Seat::Floating;
      v = 0.0;
      changed = true;
    }
  }
  return changed;
}

// Section geometry in absolute radius, the flank films and the tension loads of ring k.
void PackModel::set_geometry(PackRing& pr, std::size_t k) {
  const RingInPack& r = e_.rings[k];
  const mesh::CrossSection cs = mesh::make_cross_section(r.ring.section);
  const mesh::RingPlacement place = mesh::ring_placement(r.ring, cs);
  const double D = r.ring.bore_diameter_m;
  const double R_inner = place.inner_radius_m;
  RingSectionGeometry& g = pr.geometry;
  for (const mesh::Point2& q : cs.polygon) g.polygon.emplace_back(R_inner + q.x(), q.y());
  g.outer_top = vertex_index(cs.polygon, cs.outer_top);
  g.outer_bottom = vertex_index(cs.polygon, cs.outer_bottom);
  g.inner_top = vertex_index(cs.polygon, cs.inner_top);
  g.inner_bottom = vertex_index(cs.polygon, cs.inner_bottom);
  g.liner_contact = mesh::Point2(R_inner + cs.liner_contact.x(), cs.liner_contact.y());
  const mesh::PolygonMoments m = mesh::polygon_moments(cs.polygon);
  g.centroid = mesh::Point2(place.centroid_radius_m, m.centroid.y());
  g.arc_rad = place.arc_rad;
  const std::vector<double> lands = land_diameters(e_);
  g.upper_flank_edge_radius_m = 0.5 * lands[k];
  g.lower_flank_edge_radius_m = 0.5 * lands[k + 1];
  g.seal_band_width_m = r.seal_band_width_m;
  pr.clearance_m = mesh::side_clearance_m(r.ring);
  pr.throat_top_m = place.throat_top_m;
  pr.throat_bottom_m = place.throat_bottom_m;
  pr.tension_pressure_Pa = 2.0 * r.ring.tangential_force_N / (D * r.ring.section.height_m);
  pr.tension_line_load_N_m = 2.0 * r.ring.tangential_force_N / D;
  // Eq. 14: the film between the ring's inner radius and the piston land's (the flank's
  // outer edge; the bore where no land diameter is given).
  const double r_in = R_inner + std::min(cs.inner_top.x(), cs.inner_bottom.x());
  auto film = [&](double edge_radius) {
    const double R_p = edge_radius > 0.0 ? edge_radius : 0.5 * D;
    return FlankFilm{0.5 * g.arc_rad * (R_p * R_p - r_in * r_in), R_p - r_in};
  };
  pr.upper_film = film(g.upper_flank_edge_radius_m);
  pr.lower_film = film(g.lower_flank_edge_radius_m);
  pr.contact_lever_m = g.liner_contact.x() - g.centroid.x();
  pr.I_zz_m4 = m.I_zz_m4;
  pr.centroid_radius_m = g.centroid.x();
  pr.face_loads = FaceLoadResponse(g);
  pr.contact_line_m = g.arc_rad * g.liner_contact.x();
  if (e_.lubrication.enabled) {
    const LubricationCase& lc = e_.lubrication;
    lube::RingFilmParameters fp;
    fp.cells = lc.cells;
    fp.grid_reference_roughness = lc.graded_grid ? kGridReferenceRoughness : 0.0;
    fp.grid_uniform_share = kGridUniformShare;
    fp.condition = lc.condition;
    fp.asperity.sigma_m = lube::combined_roughness_m(lc.ring_roughness_m, lc.liner_roughness_m);
    fp.asperity.contact_modulus_Pa =
        lube::contact_modulus_Pa(r.ring.material.youngs_modulus_Pa, r.ring.material.poisson_ratio,
                                 lc.liner_youngs_modulus_Pa, lc.liner_poisson_ratio);
    fp.asperity.boundary_friction = lc.boundary_friction;
    // The ring leaves the liner at most by its back clearance (its innermost radius, touching
    // the bore, over the groove root's): h_min's bound when the radial load vanishes.
    fp.max_separation_m = r_in - 0.5 * r.ring.groove.root_diameter_m;
    const lube::FaceProfile face =
        r.face_land_width_m > 0.0
            ? lube::land_face(lube::face_profile(cs), r.face_land_width_m, r.face_edge_radius_m)
            : lube::face_profile(cs, {.edge_radius_m = r.face_edge_radius_m});
    pr.film = std::make_shared<lube::RingFilm>(face, fp);
    pr.roughness_m = fp.asperity.sigma_m;
  }
}

lube::RingFilmInputs PackModel::film_inputs(std::size_t k, double s_m, double sliding_m_s,
                                            double h_min_m, double p_above_Pa, double p_below_Pa,
                                            double radial_load_N_per_m) {
  const PackRing& pr = rings_[k];
  lube::RingFilmInputs in;
  in.h_min_m = h_min_m;
  in.sliding_velocity_m_s = sliding_m_s;
  in.p_above_Pa = p_above_Pa;
  in.p_below_Pa = p_below_Pa;
  in.radial_load_N_per_m = radial_load_N_per_m;
  // The liner temperature where the ring is; the viscosity kept for the same position (the
  // Newton iterations and Jacobian columns of one time).
  const double x = s_m + pr.spec->depth_below_top_ring_m;
  FilmMemory& memory = film_memory_[k];
  if (!(x == memory.x_m)) {
    memory.x_m = x;
    memory.viscosity_Pa_s = lube::viscosity_Pa_s(e_.lubrication.oil, liner_temperature_.at(x));
  }
  in.viscosity_Pa_s = memory.viscosity_Pa_s;
  in.supply_film_m = e_.lubrication.supply_film_m;
  return in;
}

std::vector<int> PackModel::quadrature_components() const {
  std::vector<int> q;
  for (int k = layout_.first_cumulative; k < layout_.network_size; ++k) q.push_back(k);
  if (staggered_)  // held constant: the tracks carry the films (store_film_states())
    for (int f : layout_.ring_film) q.push_back(f);
  return q;
}

void PackModel::film_failed(std::size_t k, double t, double h_min_m,
                            const std::exception& ex) const {
  char where[96];
  std::snprintf(where, sizeof where, "\" at %.2f deg, h_min %.3g um)",
                std::fmod(omega_ * t * 180.0 / kPi, 720.0), h_min_m * 1e6);
  throw std::runtime_error(ex.what() + (" (oil film of ring \"" + e_.rings[k].name) + where +
                           "; try fewer lubrication.cells or a larger face_edge_radius_mm");
}

bool PackModel::film_tracked(std::size_t k, double t) const {
  if (!staggered_ || !tracks_[k].started()) return false;
  if (t < tracks_[k].first_time_s())  // the nodes kept reach two of the longest steps back
    throw std::logic_error("PackModel: a time before the staggered films' nodes");
  return true;
}

void PackModel::sample_films(double t, const double* y) {
  // Its own pressures: node_pressures() stays the last evaluate()'s.
  std::vector<double>& bp = sample_boundary_p_;
  std::vector<double>& p = sample_p_;
  bp = boundary_p_;
  bp[chamber_] = chamber_trace_.pressure_Pa(omega_ * t * 180.0 / kPi);
  bp[crankcase_] = e_.crankcase_pressure_Pa;
  net_.node_states(y, bp, p, sample_T_);
  for (std::size_t k = 0; k < rings_.size(); ++k) {
    const PackRing& pr = rings_[k];
    const FaceLoads L = pr.face_loads({p[pr.above], p[pr.below], p[pr.behind]});
    const FilmSample s{t, p[pr.above], p[pr.below],
                       pr.tension_line_load_N_m - L.inward_line_load_N_per_m,
                       layout_.has_motion(k) ? y[layout_.velocity(k)] : 0.0};
    std::vector<FilmSample>& v = samples_[k];
    while (!v.empty() && v.back().t >= t) v.pop_back();  // a step end past a restart
    v.push_back(s);
    if (v.size() > kFilmSamples) v.erase(v.begin());
  }
}

lube::RingFilmInputs PackModel::predicted_film_inputs(std::size_t k, double t) {
  // Linear in t through the newest sample and the newest one at least a quarter film step
  // before it (or the oldest kept); the groove velocity held (it jumps at impacts).
  const std::vector<FilmSample>& v = samples_[k];
  const FilmSample& b = v.back();
  const FilmSample* a = &v.front();
  for (std::size_t i = v.size() - 1; i-- > 0;)
    if (v[i].t <= b.t - 0.25 * film_step_s_) {
      a = &v[i];
      break;
    }
  const double w = b.t > a->t ? (t - b.t) / (b.t - a->t) : 0.0;
  auto ahead = [w](double x0, double x1) { return x1 + w * (x1 - x0); };
  const double theta = omega_ * t;
  return film_inputs(k, piston_distance_m(e_.crank, theta),
                     -omega_ * piston_distance_d1(e_.crank, theta) + b.v_ring_m_s, 0.0,
                     ahead(a->p_above_Pa, b.p_above_Pa), ahead(a->p_below_Pa, b.p_below_Pa),
                     ahead(a->load_N_per_m, b.load_N_per_m));
}

void PackModel::extend_film(std::size_t k, double t_ahead) {
  lube::FilmTrack& tr = tracks_[k];
  while (tr.last_time_s() < t_ahead) {
    try {
      tr.step(*rings_[k].film, [this, k](double T) { return predicted_film_inputs(k, T); });
    } catch (const std::exception& ex) {
      film_failed(k, tr.last_time_s(), tr.at(tr.last_time_s()).h_min_m, ex);
    }
  }
}

void PackModel::after_step(double t, const double* y) {
  // (CVODE also evaluates the root functions at a restart's own time: that state is sampled.)
  if (!staggered_ || !tracks_.front().started() || t == restart_t_) return;
  sample_films(t, y);
}

void PackModel::on_restart(double t, const double* y) {
  if (!staggered_) return;
  const lube::FilmTrack& first = tracks_.front();
  if (first.started()) {
    // An event inside the last step: the films go on, predicted from the state after it.
    // (A run's start calls restart_films() first; the nodes kept reach two of the longest
    // steps back.)
    if (!(t >= first.first_time_s() && t <= first.last_time_s()))
      throw std::logic_error("PackModel: a restart outside the staggered films' nodes");
    sample_films(t, y);
    restart_t_ = t;
    return;
  }
  // A start: the films from the state's h_min. A second sample a quarter film step ahead
  // along the state's rates (explicit Euler; the films solved directly) gives the first
  // nodes' inputs their slopes (the step ends before it replace it).
  const std::size_t n = static_cast<std::size_t>(layout_.size);
  std::vector<double> rate(n), ahead(y, y + n);
  evaluate(t, y, rate.data(), nullptr, nullptr);
  const double dt = 0.25 * film_step_s_;
  for (std::size_t i = 0; i < n; ++i) ahead[i] += dt * rate[i];
  for (auto& v : samples_) v.clear();
  sample_films(t, y);
  sample_films(t + dt, ahead.data());
  for (std::size_t k = 0; k < rings_.size(); ++k) {
    const double h = rings_[k].roughness_m * y[layout_.ring_film[k]];
    try {
      tracks_[k].start(*rings_[k].film, t, h, film_step_s_, film_kept_s_,
                       predicted_film_inputs(k, t));
    } catch (const std::exception& ex) {
      film_failed(k, t, h, ex);
    }
  }
  restart_t_ = t;
}

void PackModel::restart_films() {
  for (lube::FilmTrack& tr : tracks_) tr = lube::FilmTrack{};
}

void PackModel::store_film_states(double t, std::vector<double>& y) const {
  if (!staggered_) return;
  for (std::size_t k = 0; k < rings_.size(); ++k)
    if (tracks_[k].started())
      y[layout_.ring_film[k]] = tracks_[k].at(t).h_min_m / rings_[k].roughness_m;
}

void PackModel::set_seats(const std::vector<Seat>& seats) {
  if (seats.size() != seat_.size())
    throw std::invalid_argument("warm start: seats for " + std::to_string(seats.size()) +
                                " rings, the pack has " + std::to_string(seat_.size()));
  seat_ = seats;
  forget_film_results();
}

void PackModel::forget_film_results() {
  for (FilmMemory& m : film_memory_) m.t = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace ringtwist::ringgas
