#include "app/deactivation_command.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "app/map_command.hpp"
#include "app/progress_bar.hpp"
#include "common/file_output.hpp"
#include "common/number_text.hpp"
#include "io/csv_text.hpp"
#include "io/deactivation_case_file.hpp"
#include "io/engine_case_file.hpp"
#include "io/grid_text.hpp"
#include "studies/deactivation.hpp"
#include "studies/operating_point.hpp"
#include "viz/line_chart.hpp"

namespace ringtwist::app {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Pictures = std::vector<std::pair<std::string, viz::Image>>;

constexpr double kSeedZeroAngle1500_deg = 53.0;  // seed l. 726, Fig. 31
constexpr double kMg = 1e6;                      // kg -> mg

std::string g9(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

viz::LineChart chart(std::string title, std::string x_title, std::string y_title) {
  viz::LineChart c;
  c.title = std::move(title);
  c.x_title = std::move(x_title);
  c.y_title = std::move(y_title);
  return c;
}

viz::Curve curve(std::string name, std::vector<double> x = {}, std::vector<double> y = {},
                 bool markers = false) {
  viz::Curve c;
  c.name = std::move(name);
  c.x = std::move(x);
  c.y = std::move(y);
  c.markers = markers;
  return c;
}

std::string rpm_text(double rpm) {
  return number_text(rpm) + "rpm";
}

// --- settings ------------------------------------------------------------------------------

struct Settings {
  std::string engine_file;
  studies::FastTransientOptions fast;
  studies::SlowTransientOptions slow;
};

Settings settings(const DeactivationOptionsCli& o) {
  Settings s;
  std::optional<double> vacuum;
  if (io::is_deactivation_case(o.case_file)) {
    const io::DeactivationStudyCase c = io::read_deactivation_case(o.case_file);
    s.engine_file = c.engine_case_file;
    if (c.fast) s.fast = *c.fast;
    vacuum = c.fast_vacuum_inHg;
    if (c.slow) s.slow = *c.slow;
  } else {
    s.engine_file = o.case_file;
  }
  if (!o.vacuum.empty()) vacuum = io::parse_grid(o.vacuum, "--vacuum").front();
  s.fast.manifold_vacuum_inHg =
      vacuum ? *vacuum : studies::vacuum_inHg(io::read_engine_case(s.engine_file).manifold_pressure_Pa);
  if (o.cycles > 0) s.fast.cycles = s.slow.cycles = o.cycles;
  if (!o.speeds.empty()) s.fast.speeds_rpm = io::parse_grid(o.speeds, "--speeds");
  if (!o.speeds.empty() || !o.angles.empty()) {
    std::vector<double> speeds;
    if (!o.speeds.empty())
      speeds = io::parse_grid(o.speeds, "--speeds");
    else
      for (const auto& sp : s.slow.speeds) speeds.push_back(sp.speed_rpm);
    const std::vector<double> angles =
        io::parse_grid(o.angles.empty() ? "0:180:30" : o.angles, "--angles");
    s.slow.speeds.clear();
    for (double v : speeds) s.slow.speeds.push_back({v, angles});
  }
  if (o.mode == "fast")
    studies::validate(s.fast);
  else
    studies::validate(s.slow);
  return s;
}

// --- fast transient ------------------------------------------------------------------------

double cycle_start_deg(int k, double evo) {
  return k == 0 ? evo : studies::kExchangeAngle_deg + 720.0 * (k - 1);
}

std::string fast_cycles_csv(const studies::FastTransientResult& r) {
  std::ostringstream s;
  s << "speed_rpm,ok,cycle,start_deg,end_deg,mass_mg,peak_pressure_Pa,peak_pressure_deg,"
       "first_tdc_pressure_Pa,second_tdc_pressure_Pa,wall_heat_loss_J,forward_mg,backward_mg,"
       "net_mg,backflow_mg,backflow_gap_mg,backflow_behind_mg,blowby_mg,pack_mass_change_mg,"
       "mass_residual_rel";
  for (const std::string& n : r.ring_names)
    s << "," << io::csv_column_name(n) << "_lower_flank_fraction," << io::csv_column_name(n)
      << "_upper_flank_fraction";
  s << ",error\n";
  for (const studies::FastRun& f : r.runs) {
    if (!f.ok) {
      s << g9(f.speed_rpm) << ",0";
      for (int i = 0; i < 18 + 2 * static_cast<int>(r.ring_names.size()); ++i) s << ",";
      s << "," << io::csv_field(f.error) << "\n";
      continue;
    }
    for (const studies::FastCycle& c : f.cycles) {
      const studies::PackExchange& x = c.exchange;
      s << g9(f.speed_rpm) << ",1," << c.cycle;
      for (double v : {cycle_start_deg(c.cycle, f.evo_deg), cycle_start_deg(c.cycle + 1, f.evo_deg),
                       c.mass_kg * kMg, c.peak_pressure_Pa, c.peak_pressure_deg,
                       c.first_tdc_pressure_Pa, c.second_tdc_pressure_Pa, c.wall_heat_loss_J,
                       x.forward_kg * kMg, x.backward_kg * kMg, x.net_kg() * kMg,
                       x.backflow_kg * kMg, x.backflow_gap_kg * kMg, x.backflow_behind_kg * kMg,
                       x.blowby_kg * kMg, x.pack_mass_change_kg * kMg, x.mass_residual_rel})
        s << "," << g9(v);
      for (std::size_t k = 0; k < r.ring_names.size(); ++k)
        s << "," << g9(c.ring_lower_fraction[k]) << "," << g9(c.ring_upper_fraction[k]);
      s << ",\n";
    }
  }
  return s.str();
}

std::string fast_trace_csv(const studies::FastTransientResult& r, const studies::FastRun& f) {
  std::ostringstream s;
  s << "crank_angle_deg,p_chamber_Pa";
  for (const std::string& v : r.volume_names) s << ",p_" << io::csv_column_name(v) << "_Pa";
  for (const std::string& n : r.ring_names) s << "," << io::csv_column_name(n) << "_position_m";
  s << ",mdot_chamber_top_land_kg_s\n";
  const studies::TransientTrace& t = f.trace;
  char b[32];
  for (std::size_t i = 0; i < t.crank_angle_deg.size(); ++i) {
    std::snprintf(b, sizeof b, "%.4f", t.crank_angle_deg[i]);
    s << b << "," << g9(t.chamber_pressure_Pa[i]);
    for (const auto& v : t.volume_pressure_Pa) s << "," << g9(v[i]);
    for (const auto& x : t.ring_position_m) s << "," << g9(x[i]);
    s << "," << g9(t.chamber_flow_kg_s[i]) << "\n";
  }
  return s.str();
}

json fast_json(const studies::FastTransientResult& r, const ringgas::EngineCase& e,
               const std::string& engine_file) {
  json j;
  j["mode"] = "fast";
  j["case"] = e.name;
  j["engine_case_file"] = engine_file;
  j["manifold_vacuum_inHg"] = r.options.manifold_vacuum_inHg;
  j["deactivated_cycles"] = r.options.cycles;
  j["volume_names"] = r.volume_names;
  j["ring_names"] = r.ring_names;
  j["failed_speeds"] = r.failed;
  j["speeds"] = json::array();
  for (const studies::FastRun& f : r.runs) {
    json s{{"speed_rpm", f.speed_rpm}, {"ok", f.ok}, {"error", f.error}};
    if (f.ok) {
      s["firing_cycles"] = f.firing_cycles;
      s["firing_converged"] = f.firing_converged;
      s["firing_peak_pressure_Pa"] = f.firing_peak_pressure_Pa;
      s["evo_deg"] = f.evo_deg;
      s["evo_pressure_Pa"] = f.evo_pressure_Pa;
      s["first_rise_rel"] = f.first_rise_rel();
      s["decay_rel"] = f.decay_rel();
      const double last = f.cycles.back().exchange.net_kg();
      s["net_flow_first_over_last"] = last != 0.0 ? f.cycles[1].exchange.net_kg() / last : 0.0;
      s["cycles"] = json::array();
      for (const studies::FastCycle& c : f.cycles) {
        const studies::PackExchange& x = c.exchange;
        json rings = json::array();
        for (std::size_t k = 0; k < r.ring_names.size(); ++k)
          rings.push_back({{"name", r.ring_names[k]},
                           {"lower_flank_fraction", c.ring_lower_fraction[k]},
                           {"upper_flank_fraction", c.ring_upper_fraction[k]}});
        s["cycles"].push_back({{"cycle", c.cycle},
                               {"start_deg", cycle_start_deg(c.cycle, f.evo_deg)},
                               {"end_deg", cycle_start_deg(c.cycle + 1, f.evo_deg)},
                               {"mass_kg", c.mass_kg},
                               {"peak_pressure_Pa", c.peak_pressure_Pa},
                               {"peak_pressure_deg", c.peak_pressure_deg},
                               {"first_tdc_pressure_Pa", c.first_tdc_pressure_Pa},
                               {"second_tdc_pressure_Pa", c.second_tdc_pressure_Pa},
                               {"wall_heat_loss_J", c.wall_heat_loss_J},
                               {"forward_kg", x.forward_kg},
                               {"backward_kg", x.backward_kg},
                               {"net_kg", x.net_kg()},
                               {"backflow_kg", x.backflow_kg},
                               {"backflow_gap_kg", x.backflow_gap_kg},
                               {"backflow_behind_kg", x.backflow_behind_kg},
                               {"blowby_kg", x.blowby_kg},
                               {"pack_mass_change_kg", x.pack_mass_change_kg},
                               {"mass_residual_rel", x.mass_residual_rel},
                               {"rings", rings}});
      }
    }
    j["speeds"].push_back(s);
  }
  j["conventions"] =
      "SI units unless a field says otherwise; crank angle from the start of cycle 0 (0 = TDC "
      "of the last firing cycle's intake); cycle 0 fires until EVO and is trapped from EVO to "
      "BDC (540 deg), cycle k >= 1 runs from BDC to BDC (540 + 720 (k - 1) to 540 + 720 k deg); "
      "forward / backward / net: the chamber's exchange with the top land (net = the chamber's "
      "mass loss); back flow: toward the chamber through the top ring (Ejakov 1998, Fig. 21), "
      "gap part incl. the face while collapsed, behind part over the upper flank";
  return j;
}

Pictures fast_pictures(const studies::FastTransientResult& r, const std::string& name,
                       const viz::LineChartOptions& po) {
  Pictures out;
  viz::LineChart peaks =
      chart(name + ": peak chamber pressure per cycle (0: firing)", "cycle", "peak pressure [bar]");
  viz::LineChart flows = chart(name + ": net flow from the chamber per cycle (Fig. 20)", "cycle",
                               "net flow [mg/cycle]");
  viz::LineChart back = chart(name + ": back flow through the top ring per cycle (Fig. 21)",
                              "cycle", "back flow [mg/cycle]");
  for (const studies::FastRun& f : r.runs) {
    if (!f.ok) continue;
    const std::string label = number_text(f.speed_rpm) + " rpm";
    viz::Curve p = curve(label), n = curve(label), b = curve(label);
    for (const studies::FastCycle& c : f.cycles) {
      p.x.push_back(c.cycle);
      p.y.push_back(c.peak_pressure_Pa / 1e5);
      if (c.cycle == 0) continue;  // 50 deg from EVO to BDC only
      n.x.push_back(c.cycle);
      n.y.push_back(c.exchange.net_kg() * kMg);
      b.x.push_back(c.cycle);
      b.y.push_back(c.exchange.backflow_kg * kMg);
    }
    peaks.curves.push_back(p);
    if (!n.x.empty()) {
      flows.curves.push_back(n);
      back.curves.push_back(b);
    }
    // The traces over the transient.
    const studies::TransientTrace& t = f.trace;
    viz::LineChart pr =
        chart(name + ", " + label + ": pressures, cut at EVO (" + number_text(f.evo_deg) + " deg)",
              "crank angle from the last firing cycle's start [deg]", "pressure [bar]");
    pr.log_y = true;
    auto scaled = [](std::vector<double> v, double k) {
      for (double& x : v) x *= k;
      return v;
    };
    pr.curves.push_back(curve("chamber", t.crank_angle_deg, scaled(t.chamber_pressure_Pa, 1e-5)));
    for (std::size_t v = 0; v < r.volume_names.size(); ++v)
      pr.curves.push_back(
          curve(r.volume_names[v], t.crank_angle_deg, scaled(t.volume_pressure_Pa[v], 1e-5)));
    // The top land and the groove behind the top ring follow the chamber within a line's
    // width: drawn nested (widest first) so that all three show, as in the cycle's pressures.
    for (std::size_t k = 0; k < std::min<std::size_t>(3, pr.curves.size()); ++k)
      pr.curves[k].width_px = 2.0 + 2.5 * static_cast<double>(std::min<std::size_t>(3, pr.curves.size()) - 1 - k);
    out.emplace_back("fast_pressure_" + rpm_text(f.speed_rpm) + ".png",
                     viz::render_line_chart(pr, po));
    viz::LineChart rings =
        chart(name + ", " + label + ": ring positions (twist mode: scaled area ratio, Eq. 84)",
              "crank angle from the last firing cycle's start [deg]",
              "height above the lower flank [um]");
    for (std::size_t k = 0; k < r.ring_names.size(); ++k)
      rings.curves.push_back(
          curve(r.ring_names[k], t.crank_angle_deg, scaled(t.ring_position_m[k], 1e6)));
    out.emplace_back("fast_rings_" + rpm_text(f.speed_rpm) + ".png",
                     viz::render_line_chart(rings, po));
  }
  if (!peaks.curves.empty()) out.emplace_back("fast_peaks.png", viz::render_line_chart(peaks, po));
  if (!flows.curves.empty()) {
    out.emplace_back("fast_flows.png", viz::render_line_chart(flows, po));
    out.emplace_back("fast_backflow.png", viz::render_line_chart(back, po));
  }
  return out;
}

// --- slow transient ------------------------------------------------------------------------

std::string slow_cycles_csv(const studies::SlowTransientResult& r) {
  std::ostringstream s;
  s << "speed_rpm,reference_angle_deg,cycle,mass_mg,tdc_pressure_Pa,bdc_pressure_Pa,forward_mg,"
       "backward_mg,net_mg,backflow_mg,blowby_mg,pack_mass_change_mg,mass_residual_rel\n";
  for (const studies::SlowPoint& p : r.points)
    for (std::size_t k = 0; k < p.cycles.size(); ++k) {
      const studies::SlowCycle& c = p.cycles[k];
      const studies::PackExchange& x = c.exchange;
      s << g9(p.speed_rpm) << "," << g9(p.reference_angle_deg) << "," << k + 1;
      for (double v : {c.mass_kg * kMg, c.tdc_pressure_Pa, c.bdc_pressure_Pa, x.forward_kg * kMg,
                       x.backward_kg * kMg, x.net_kg() * kMg, x.backflow_kg * kMg,
                       x.blowby_kg * kMg, x.pack_mass_change_kg * kMg, x.mass_residual_rel})
        s << "," << g9(v);
      s << "\n";
    }
  return s.str();
}

double mean_net(const studies::SlowPoint& p) {
  return p.cycles.empty() ? 0.0 : p.total_net_kg / static_cast<double>(p.cycles.size());
}

std::string slow_points_csv(const studies::SlowTransientResult& r) {
  std::ostringstream s;
  s << "speed_rpm,reference_angle_deg,ok,initial_mass_mg,warmup_cycles,warmup_converged,"
       "periodic_net_mg_per_cycle,mean_net_mg_per_cycle,total_net_mg,total_backflow_mg,"
       "first_tdc_pressure_Pa,tdc_change_rel,bdc_change_rel,error\n";
  for (const studies::SlowPoint& p : r.points) {
    s << g9(p.speed_rpm) << "," << g9(p.reference_angle_deg) << "," << (p.ok ? 1 : 0);
    s << "," << g9(p.initial_mass_kg * kMg) << "," << p.warmup_cycles << ","
      << (p.warmup_converged ? 1 : 0);
    for (double v :
         {p.periodic_net_kg * kMg, mean_net(p) * kMg, p.total_net_kg * kMg,
          p.total_backflow_kg * kMg, p.cycles.empty() ? 0.0 : p.cycles.front().tdc_pressure_Pa,
          p.tdc_change_rel, p.bdc_change_rel})
      s << "," << g9(v);
    s << "," << io::csv_field(p.error) << "\n";
  }
  return s.str();
}

json slow_json(const studies::SlowTransientResult& r, const ringgas::EngineCase& e,
               const std::string& engine_file) {
  const studies::SlowTransientOptions& o = r.options;
  json j;
  j["mode"] = "slow";
  j["case"] = e.name;
  j["engine_case_file"] = engine_file;
  j["options"] = {{"cycles", o.cycles},
                  {"gamma", o.gamma},
                  {"reference_pressure_Pa", o.reference_pressure_Pa},
                  {"reference_temperature_K", o.reference_temperature_K},
                  {"relative_tolerance", o.relative_tolerance},
                  {"zero_angle_tolerance_deg", o.zero_angle_tolerance_deg}};
  j["failed"] = r.failed;
  j["points"] = json::array();
  for (const studies::SlowPoint& p : r.points) {
    json q{{"speed_rpm", p.speed_rpm},
           {"reference_angle_deg", p.reference_angle_deg},
           {"ok", p.ok},
           {"error", p.error}};
    if (p.ok) {
      q["initial_mass_kg"] = p.initial_mass_kg;
      q["warmup_cycles"] = p.warmup_cycles;
      q["warmup_converged"] = p.warmup_converged;
      q["periodic_net_kg_per_cycle"] = p.periodic_net_kg;
      q["mean_net_kg_per_cycle"] = mean_net(p);
      q["total_net_kg"] = p.total_net_kg;
      q["total_backflow_kg"] = p.total_backflow_kg;
      q["tdc_change_rel"] = p.tdc_change_rel;
      q["bdc_change_rel"] = p.bdc_change_rel;
      json c;
      for (const char* k : {"mass_kg", "tdc_pressure_Pa", "bdc_pressure_Pa", "forward_kg",
                            "backward_kg", "net_kg", "backflow_kg", "blowby_kg"})
        c[k] = json::array();
      for (const studies::SlowCycle& y : p.cycles) {
        c["mass_kg"].push_back(y.mass_kg);
        c["tdc_pressure_Pa"].push_back(y.tdc_pressure_Pa);
        c["bdc_pressure_Pa"].push_back(y.bdc_pressure_Pa);
        c["forward_kg"].push_back(y.exchange.forward_kg);
        c["backward_kg"].push_back(y.exchange.backward_kg);
        c["net_kg"].push_back(y.exchange.net_kg());
        c["backflow_kg"].push_back(y.exchange.backflow_kg);
        c["blowby_kg"].push_back(y.exchange.blowby_kg);
      }
      q["cycles"] = c;
    }
    j["points"].push_back(q);
  }
  j["zero_net_flow"] = json::array();
  for (const studies::ZeroNetFlow& z : r.zero_net_flow) {
    json q{{"speed_rpm", z.speed_rpm},
           {"bracket_deg", {z.bracket_low_deg, z.bracket_high_deg}},
           {"ok", z.ok},
           {"error", z.error},
           {"angle_deg", z.angle_deg},
           {"interpolated_deg", z.interpolated_deg},
           {"residual_net_kg_per_cycle", z.residual_net_kg},
           {"evaluations", z.evaluations}};
    if (z.speed_rpm == 1500.0) q["seed_angle_deg"] = kSeedZeroAngle1500_deg;
    j["zero_net_flow"].push_back(q);
  }
  j["conventions"] =
      "SI units unless a field says otherwise; per point the cycles after the pack's periodic "
      "warm-up at the initial mass; chamber pressure (m / m_0) p_ref (V(theta_ref) / "
      "V(theta))^gamma, so TDC and BDC pressures change by the same factor; forward / backward / "
      "net: the chamber's exchange with the top land per cycle (net = the chamber's mass loss); "
      "zero_net_flow: the reference angle whose periodic pack cycle has no net exchange (root "
      "finding inside the bracket of the sweep's sign change)";
  return j;
}

Pictures slow_pictures(const studies::SlowTransientResult& r, const std::string& name,
                       const viz::LineChartOptions& po) {
  Pictures out;
  const std::string n = number_text(r.options.cycles);
  viz::LineChart net = chart(name +
                                 ": net flow per cycle at the reference state (the periodic pack "
                                 "cycle), zero net flow marked",
                             "reference angle [deg]", "net flow from the chamber [mg/cycle]");
  viz::LineChart moved = chart(name + ": net mass from the chamber over " + n + " cycles (Fig. 31)",
                               "reference angle [deg]", "net mass [mg]");
  viz::LineChart back =
      chart(name + ": back flow through the top ring over " + n + " cycles (Fig. 31)",
            "reference angle [deg]", "back flow [mg]");
  std::vector<viz::Curve> zeros;
  for (const auto& sp : r.options.speeds) {
    const int style = static_cast<int>(net.curves.size());  // the marker takes its line's colour
    const std::string label = number_text(sp.speed_rpm) + " rpm";
    viz::Curve f = curve(label), c = curve(label), b = curve(label);
    viz::LineChart pr =
        chart(name + ", " + label + ": TDC (and BDC) pressure over the cycles (Fig. 29-30)",
              "cycle", "change from the first cycle [%]");
    // The periodic net flow at the sweep's angles and at the roots found between them.
    std::vector<std::pair<double, double>> periodic;
    for (const studies::SlowPoint& p : r.points) {
      if (p.speed_rpm != sp.speed_rpm || !p.ok) continue;
      periodic.emplace_back(p.reference_angle_deg, p.periodic_net_kg * kMg);
      c.x.push_back(p.reference_angle_deg);
      c.y.push_back(p.total_net_kg * kMg);
      b.x.push_back(p.reference_angle_deg);
      b.y.push_back(p.total_backflow_kg * kMg);
      viz::Curve h = curve(number_text(p.reference_angle_deg) + " deg");
      for (std::size_t k = 0; k < p.cycles.size(); ++k) {
        h.x.push_back(static_cast<double>(k + 1));
        h.y.push_back(100.0 * (p.cycles[k].tdc_pressure_Pa / p.cycles.front().tdc_pressure_Pa - 1));
      }
      pr.curves.push_back(h);
    }
    if (c.x.empty()) continue;
    for (const studies::ZeroNetFlow& z : r.zero_net_flow)
      if (z.ok && z.speed_rpm == sp.speed_rpm) {
        periodic.emplace_back(z.angle_deg, z.residual_net_kg * kMg);
        zeros.push_back(curve("zero net flow, " + label + ": " +
                                  number_text(std::round(z.angle_deg * 10) / 10) + " deg",
                              {z.angle_deg}, {z.residual_net_kg * kMg}, true));
        zeros.back().style = style;
      }
    std::sort(periodic.begin(), periodic.end());
    for (const auto& [a, v] : periodic) {
      f.x.push_back(a);
      f.y.push_back(v);
    }
    net.curves.push_back(f);
    moved.curves.push_back(c);
    back.curves.push_back(b);
    out.emplace_back("slow_pressure_" + rpm_text(sp.speed_rpm) + ".png",
                     viz::render_line_chart(pr, po));
  }
  if (net.curves.empty()) return out;
  net.curves.insert(net.curves.end(), zeros.begin(), zeros.end());
  out.emplace_back("slow_net_flow.png", viz::render_line_chart(net, po));
  out.emplace_back("slow_transferred.png", viz::render_line_chart(moved, po));
  out.emplace_back("slow_backflow.png", viz::render_line_chart(back, po));
  return out;
}

}  // namespace

void add_deactivation_command(CLI::App& app, DeactivationOptionsCli& o, int& exit_code) {
  CLI::App* cmd = app.add_subcommand(
      "deactivation",
      "The deactivated cylinder (seed Ch. 3): --mode fast, the burned charge trapped after the "
      "last firing cycle, cycle by cycle with wall heat and the pack's breathing (fast_cycles.csv, "
      "fast_trace_<rpm>rpm.csv); --mode slow, the closed cylinder's isentrope from a reference "
      "angle over hundreds of cycles, the trapped mass updated by the pack's net exchange, and the "
      "zero-net-flow angle (slow_cycles.csv, slow_points.csv); both deactivation.json. Runs on "
      "threads and, under mpirun, on MPI ranks. Exit 3: a firing cycle or warm-up did not "
      "converge; 4: a speed, point or root failed (the outputs are written either way).");
  cmd->add_option("case", o.case_file,
                  "Engine case (chamber source \"model\" for --mode fast) or deactivation study "
                  "case (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--mode", o.mode, "fast or slow")
      ->required()
      ->check(CLI::IsMember({"fast", "slow"}));
  cmd->add_option("--speeds", o.speeds,
                  "Speeds [rpm]: FIRST:LAST:STEP or A,B,... (default: the case's, else fast "
                  "1500:3500:500, slow 1500)");
  cmd->add_option("--angles", o.angles,
                  "Slow: reference angles [deg] for every speed (default: the case's, else "
                  "0:180:30)");
  cmd->add_option("--vacuum", o.vacuum,
                  "Fast: manifold vacuum of the firing point [inHg] (default: the case's)");
  cmd->add_option("--cycles", o.cycles,
                  "Deactivated cycles (default: the case's, else fast 7, slow 500)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--out", o.out_dir, "Output directory")->capture_default_str();
  cmd->add_option("--threads", o.threads, "Worker threads per process (0: all cores)");
  cmd->add_flag("--png", o.png, "Also draw the pictures (see the output list in the help)");
  add_size_option(cmd, o.size);
  cmd->callback([&o, &exit_code] { exit_code = run_deactivation_command(o); });
}

int run_deactivation_command(const DeactivationOptionsCli& o) {
  const Settings s = settings(o);  // before the area matrices are computed
  const studies::Communicator comm;
  const auto t0 = std::chrono::steady_clock::now();
  studies::AreaLibrary library(o.threads);
  const ringgas::EngineCase e = io::load_engine_case(s.engine_file, library);
  ProgressBar bar("deactivation");
  studies::TransientRunOptions ro;
  ro.threads = o.threads;
  if (comm.rank() == 0) ro.progress = [&bar](int done, int total) { bar.update(done, total); };
  const fs::path dir(o.out_dir);
  const viz::LineChartOptions po{o.size.width, o.size.height};
  int failed = 0, not_converged = 0;
  if (o.mode == "fast") {
    const studies::FastTransientResult r = studies::run_fast_transient(e, s.fast, ro, comm);
    if (comm.rank() != 0) return 0;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Pictures pictures = o.png ? fast_pictures(r, e.name, po) : Pictures{};
    json j = fast_json(r, e, s.engine_file);
    j["wall_time_s"] = seconds;
    OutputSet out;
    out.add(dir / "fast_cycles.csv", fast_cycles_csv(r));
    for (const studies::FastRun& f : r.runs)
      if (f.ok)
        out.add(dir / ("fast_trace_" + rpm_text(f.speed_rpm) + ".csv"), fast_trace_csv(r, f));
    for (const auto& [file, image] : pictures) out.add(dir / file, viz::encode_png(image));
    out.add(dir / "deactivation.json", j.dump(1) + "\n");
    out.commit();
    std::printf(
        "%s: fast transient, %zu speed(s) at %s inHg, %d deactivated cycles, %.2f s on %d "
        "rank(s)\n",
        e.name.c_str(), r.runs.size(), number_text(s.fast.manifold_vacuum_inHg).c_str(),
        s.fast.cycles, seconds, comm.size());
    for (const studies::FastRun& f : r.runs) {
      if (!f.ok) {
        std::printf("  %6.0f rpm: failed: %s\n", f.speed_rpm, f.error.c_str());
        ++failed;
        continue;
      }
      not_converged += f.firing_converged ? 0 : 1;
      const double last = f.cycles.back().exchange.net_kg();
      std::printf(
          "  %6.0f rpm: firing peak %.2f bar, first deactivated peak %.2f bar (%+.1f %%), "
          "after %d cycles %.2f bar (%+.1f %% from the first); net flow %.3f -> %.3f "
          "mg/cycle\n",
          f.speed_rpm, f.firing_peak_pressure_Pa / 1e5, f.cycles[1].peak_pressure_Pa / 1e5,
          100 * f.first_rise_rel(), s.fast.cycles, f.cycles.back().peak_pressure_Pa / 1e5,
          100 * f.decay_rel(), f.cycles[1].exchange.net_kg() * kMg, last * kMg);
    }
  } else {
    const studies::SlowTransientResult r = studies::run_slow_transient(e, s.slow, ro, comm);
    if (comm.rank() != 0) return 0;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const Pictures pictures = o.png ? slow_pictures(r, e.name, po) : Pictures{};
    json j = slow_json(r, e, s.engine_file);
    j["wall_time_s"] = seconds;
    OutputSet out;
    out.add(dir / "slow_cycles.csv", slow_cycles_csv(r));
    out.add(dir / "slow_points.csv", slow_points_csv(r));
    for (const auto& [file, image] : pictures) out.add(dir / file, viz::encode_png(image));
    out.add(dir / "deactivation.json", j.dump(1) + "\n");
    out.commit();
    std::printf("%s: slow transient, %zu point(s), %d cycles each, %.2f s on %d rank(s)\n",
                e.name.c_str(), r.points.size(), s.slow.cycles, seconds, comm.size());
    for (const studies::SlowPoint& p : r.points) {
      if (!p.ok) {
        std::printf("  %6.0f rpm %5.1f deg: failed: %s\n", p.speed_rpm, p.reference_angle_deg,
                    p.error.c_str());
        continue;
      }
      not_converged += p.warmup_converged ? 0 : 1;
      std::printf(
          "  %6.0f rpm %5.1f deg: TDC %.4g bar, %+.2f %% over the cycles; net %.4g "
          "mg/cycle\n",
          p.speed_rpm, p.reference_angle_deg, p.cycles.front().tdc_pressure_Pa / 1e5,
          100 * p.tdc_change_rel, mean_net(p) * kMg);
    }
    for (const studies::ZeroNetFlow& z : r.zero_net_flow) {
      if (z.ok)
        std::printf("  zero net flow at %.0f rpm: %.2f deg (between %.0f and %.0f deg)%s\n",
                    z.speed_rpm, z.angle_deg, z.bracket_low_deg, z.bracket_high_deg,
                    z.speed_rpm == 1500.0 ? "; seed: 53 deg" : "");
      else
        std::printf("  zero net flow at %.0f rpm: failed: %s\n", z.speed_rpm, z.error.c_str());
    }
    failed = r.failed;
  }
  std::printf("wrote %s\n", dir.c_str());
  if (failed > 0) return kExitPointFailed;
  return not_converged > 0 ? kExitNotConverged : 0;
}

}  // namespace ringtwist::app
