#include "io/engine_case_file.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <tuple>

#include "common/number_text.hpp"
#include "io/area_matrix_io.hpp"
#include "io/csv_text.hpp"
#include "io/pressure_trace_csv.hpp"
#include "io/ring_case_file.hpp"
#include "io/toml_reader.hpp"
#include "mesh/cross_section.hpp"
#include "studies/engine_setup.hpp"

namespace ringtwist::io {

namespace {
namespace fs = std::filesystem;
constexpr double kMm = 1e-3, kMm2 = 1e-6, kMm3 = 1e-9;

std::string relative_to(const std::string& base_file, const std::string& name) {
  const fs::path p(name);
  return p.is_absolute() ? name : (fs::path(base_file).parent_path() / p).string();
}

double positive(TableReader& t, const std::string& key, double scale) {
  const double v = t.number(key, "> 0");
  if (!(v > 0)) t.fail(key, "must be > 0, got " + std::to_string(v));
  return v * scale;
}

double optional_value(TableReader& t, const std::string& key, double fallback, double scale = 1.0) {
  const auto v = t.optional_number(key);
  return v ? *v * scale : fallback;
}

// [chamber]: a measured trace, or the parameters of the zero-dimensional cycle (run when the
// operating point is run). Valve events and timings in crank degrees, 360 = firing TDC.
ringgas::ChamberSource read_chamber(TableReader& ch, const std::string& file,
                                    double compression_ratio) {
  ringgas::ChamberSource c;
  const std::string source = ch.string("source", {"model", "trace"});
  if (source == "trace") {
    const auto trace_file = ch.optional_string("trace_file");
    if (!trace_file) ch.fail("trace_file", "missing: source = \"trace\" needs a CSV file");
    const std::string trace = relative_to(file, *trace_file);
    try {
      c.measured = read_pressure_trace_csv(trace);
    } catch (const std::exception& ex) {
      ch.fail("trace_file", ex.what());
    }
    if (ch.has("model")) ch.fail("model", "not used with source = \"trace\"");
    return c;
  }
  if (ch.has("trace_file")) ch.fail("trace_file", "not used with source = \"model\"");
  TableReader g = ch.table("model", false);
  ringgas::ChamberModelParameters& p = c.model;
  p.compression_ratio = compression_ratio;
  auto value = [&](const char* key, double& v, double scale = 1.0) {
    v = optional_value(g, key, v, scale);
  };
  value("intake_temperature_K", p.intake_temperature_K);
  p.exhaust_pressure_Pa = optional_value(g, "exhaust_pressure_kPa", p.exhaust_pressure_Pa, 1e3);
  value("air_fuel_ratio", p.air_fuel_ratio);
  p.fuel_lower_heating_value_J_per_kg = optional_value(g, "fuel_lower_heating_value_MJ_per_kg",
                                                       p.fuel_lower_heating_value_J_per_kg, 1e6);
  value("combustion_efficiency", p.combustion_efficiency);
  value("spark_deg", p.spark_deg);
  value("burn_duration_deg", p.burn_duration_deg);
  value("burn_reference_speed_rpm", p.burn_reference_speed_rpm);
  value("burn_duration_speed_exponent", p.burn_duration_speed_exponent);
  value("wiebe_a", p.wiebe_a);
  value("wiebe_m", p.wiebe_m);
  value("intake_valve_opening_deg", p.intake_valve_opening_deg);
  value("intake_valve_closing_deg", p.intake_valve_closing_deg);
  value("exhaust_valve_opening_deg", p.exhaust_valve_opening_deg);
  value("exhaust_valve_closing_deg", p.exhaust_valve_closing_deg);
  value("intake_valve_diameter_mm", p.intake_valve_diameter_m, kMm);
  value("intake_valve_max_lift_mm", p.intake_valve_max_lift_m, kMm);
  value("exhaust_valve_diameter_mm", p.exhaust_valve_diameter_m, kMm);
  value("exhaust_valve_max_lift_mm", p.exhaust_valve_max_lift_m, kMm);
  value("valve_discharge_coefficient", p.valve_discharge_coefficient);
  value("wall_temperature_K", p.wall_temperature_K);
  if (const auto b = g.optional_bool("heat_transfer")) p.heat_transfer = *b;
  if (const auto b = g.optional_bool("combustion")) p.combustion = *b;
  if (g.has("volumetric_efficiency")) {
    TableReader ve = g.table("volumetric_efficiency", true);
    const auto speeds = ve.optional_number_array("speed_rpm");
    const auto eta = ve.optional_number_array("efficiency");
    if (!speeds || !eta)
      ve.fail(speeds ? "efficiency" : "speed_rpm",
              "missing: the curve needs speed_rpm and efficiency arrays");
    if (eta->size() != speeds->size())
      ve.fail("efficiency", "needs one value per speed (" + std::to_string(speeds->size()) +
                                "), got " + std::to_string(eta->size()));
    p.volumetric_efficiency = {*speeds, *eta};
    ve.reject_unknown();
  }
  g.reject_unknown();
  try {
    ringgas::validate(p);
  } catch (const std::invalid_argument& ex) {
    throw CaseFileError(file + ": " + ex.what());
  }
  return c;
}

// [lubrication]: the ring-face oil film (docs/lubrication.md).
void read_lubrication(TableReader t, ringgas::LubricationCase& l, double stroke_m) {
  if (const auto on = t.optional_bool("enabled")) l.enabled = *on;
  if (const auto g = t.optional_string("oil_grade")) {
    static const std::pair<const char*, ringgas::lube::OilGrade> grades[] = {
        {"SAE 5W", ringgas::lube::OilGrade::SAE5W},   {"SAE 10W", ringgas::lube::OilGrade::SAE10W},
        {"SAE 15W", ringgas::lube::OilGrade::SAE15W}, {"SAE 20", ringgas::lube::OilGrade::SAE20},
        {"SAE 30", ringgas::lube::OilGrade::SAE30},   {"SAE 40", ringgas::lube::OilGrade::SAE40},
        {"SAE 50", ringgas::lube::OilGrade::SAE50}};
    bool found = false;
    for (const auto& [name, grade] : grades)
      if (*g == name) {
        l.oil = ringgas::lube::vogel_constants(grade);
        found = true;
      }
    if (!found)
      t.fail("oil_grade", "\"" + *g +
                              "\" is not one of \"SAE 5W\", \"SAE 10W\", \"SAE 15W\", \"SAE 20\", "
                              "\"SAE 30\", \"SAE 40\", \"SAE 50\" (or give vogel_a_cP, "
                              "vogel_b_degC, vogel_c_degC)");
  }
  if (t.has("vogel_a_cP") || t.has("vogel_b_degC") || t.has("vogel_c_degC")) {
    if (t.has("oil_grade")) t.fail("vogel_a_cP", "give either oil_grade or the Vogel constants");
    l.oil = {positive(t, "vogel_a_cP", 1.0), positive(t, "vogel_b_degC", 1.0),
             t.number("vogel_c_degC", "a temperature offset [degC]")};
  }
  if (t.has("liner_temperature_K")) {
    const std::vector<double> tk = t.number_array_of_size("liner_temperature_K", 2);
    for (double v : tk)
      if (!(v > 250 && v < 700))
        t.fail("liner_temperature_K",
               "temperatures at TDC and one stroke below must be in "
               "(250, 700) K");
    l.liner_temperature = ringgas::lube::linear_liner_temperature(tk[0], tk[1], stroke_m);
  }
  l.ring_roughness_m = optional_value(t, "ring_roughness_um", l.ring_roughness_m, 1e-6);
  l.liner_roughness_m = optional_value(t, "liner_roughness_um", l.liner_roughness_m, 1e-6);
  l.liner_youngs_modulus_Pa =
      optional_value(t, "liner_youngs_modulus_GPa", l.liner_youngs_modulus_Pa, 1e9);
  l.liner_poisson_ratio = optional_value(t, "liner_poisson_ratio", l.liner_poisson_ratio);
  l.boundary_friction = optional_value(t, "boundary_friction", l.boundary_friction);
  if (const auto c = t.optional_number("cells")) {
    if (!(*c >= 8 && *c <= 192) || std::floor(*c) != *c)
      t.fail("cells", "must be an integer in [8, 192], got " + number_text(*c));
    l.cells = static_cast<int>(*c);
  }
  if (t.has("grid")) l.graded_grid = t.string("grid", {"graded", "uniform"}) == "graded";
  if (t.has("condition"))
    l.condition = t.string("condition", {"reynolds", "half_sommerfeld"}) == "reynolds"
                      ? ringgas::lube::CavitationCondition::Reynolds
                      : ringgas::lube::CavitationCondition::HalfSommerfeld;
  if (t.has("supply_film_um")) l.supply_film_m = positive(t, "supply_film_um", 1e-6);
  if (t.has("coupling"))
    l.staggered_film = t.string("coupling", {"staggered", "monolithic"}) == "staggered";
  l.film_step_deg = optional_value(t, "film_step_deg", l.film_step_deg);
  for (const auto& [v, key, lo, hi] :
       {std::tuple{l.ring_roughness_m * 1e6, "ring_roughness_um", 0.01, 10.0},
        std::tuple{l.liner_roughness_m * 1e6, "liner_roughness_um", 0.01, 10.0},
        std::tuple{l.liner_youngs_modulus_Pa / 1e9, "liner_youngs_modulus_GPa", 10.0, 500.0},
        std::tuple{l.liner_poisson_ratio, "liner_poisson_ratio", 0.0, 0.5},
        std::tuple{l.boundary_friction, "boundary_friction", 0.0, 1.0},
        std::tuple{l.film_step_deg, "film_step_deg", 0.01, 2.0}})
    if (!(v >= lo && v <= hi))
      t.fail(key, "must be in [" + number_text(lo) + ", " + number_text(hi) + "], got " +
                      number_text(v));
  t.reject_unknown();
}

ringgas::RingInPack read_ring(TableReader& r, const std::string& file, bool last) {
  ringgas::RingInPack ring;
  ring.name = r.optional_string("name").value_or("ring");
  const std::string case_file = relative_to(file, r.optional_string("case").value_or(""));
  if (!r.has("case")) r.fail("case", "missing: the ring case file (TOML) of this ring");
  if (!fs::exists(case_file)) r.fail("case", "no such file: " + case_file);
  ring.ring = read_ring_case(case_file);
  ring.mode = r.string("mode", {"twist", "no_twist"}) == "twist" ? ringgas::RingMode::Twist
                                                                 : ringgas::RingMode::NoTwist;
  if (r.has("mass_g")) ring.mass_kg = positive(r, "mass_g", 1e-3);  // else 0: from the ring
  ring.end_gap_area_m2 = r.number("end_gap_area_mm2", ">= 0") * kMm2;
  ring.groove_volume_m3 = positive(r, "groove_volume_mm3", kMm3);
  ring.groove_temperature_K = positive(r, "groove_temperature_K", 1.0);
  if (!last) {
    ring.land_below_volume_m3 = positive(r, "land_below_volume_mm3", kMm3);
    ring.land_below_temperature_K = positive(r, "land_below_temperature_K", 1.0);
  }
  ring.land_below_diameter_m = optional_value(r, "land_below_diameter_mm", 0.0, kMm);
  ring.seal_band_width_m = optional_value(r, "seal_band_width_mm", ring.seal_band_width_m, kMm);
  ring.depth_below_top_ring_m = optional_value(r, "depth_below_top_ring_mm", 0.0, kMm);
  if (!(ring.depth_below_top_ring_m >= 0 && ring.depth_below_top_ring_m < 0.1))
    r.fail("depth_below_top_ring_mm", "must be in [0, 100) mm");
  ring.face_edge_radius_m = optional_value(r, "face_edge_radius_mm", 0.0, kMm);
  ring.face_land_width_m = optional_value(r, "face_land_width_mm", 0.0, kMm);
  ring.restitution = optional_value(r, "restitution", ring.restitution);
  ring.squeeze_factor = optional_value(r, "squeeze_factor", ring.squeeze_factor);
  ring.adhesion_factor = optional_value(r, "adhesion_factor", ring.adhesion_factor);
  ring.min_film_m = optional_value(r, "min_film_um", ring.min_film_m, 1e-6);
  if (const auto areas = r.optional_string("areas_file")) {
    const std::string af = relative_to(file, *areas);
    try {
      AreaMatrixInputs id;
      mesh::AreaMatrices m = read_area_matrices_json(af, &id);
      check_area_matrices_ring(af, id, ring.ring);
      ring.areas = std::make_shared<const ringgas::AreaTable>(std::move(m));
    } catch (const std::exception& ex) {
      r.fail("areas_file", ex.what());
    }
  }
  r.reject_unknown();
  return ring;
}
}  // namespace

ringgas::EngineCase read_engine_case(const std::string& file) {
  const toml::table doc = parse_toml_file(file);
  TableReader root(&doc, file, "");
  ringgas::EngineCase e;
  TableReader eng = root.table("engine", true);
  e.name = eng.optional_string("name").value_or("engine");
  e.bore_m = positive(eng, "bore_mm", kMm);
  e.crank.crank_radius_m = 0.5 * positive(eng, "stroke_mm", kMm);
  e.crank.rod_length_m = positive(eng, "rod_length_mm", kMm);
  e.speed_rpm = positive(eng, "speed_rpm", 1.0);
  const double vacuum = optional_value(eng, "manifold_vacuum_inHg", 0.0);
  if (!(vacuum >= 0 && vacuum <= 29))
    eng.fail("manifold_vacuum_inHg", "must be in [0, 29] inHg, got " + std::to_string(vacuum));
  e.manifold_pressure_Pa = ringgas::manifold_pressure_from_vacuum_Pa(vacuum);
  const double cr = optional_value(eng, "compression_ratio", 9.0);
  if (!(cr > 1.5 && cr < 30.0))
    eng.fail("compression_ratio", "must be in (1.5, 30), got " + number_text(cr));
  eng.reject_unknown();
  TableReader gas = root.table("gas", false);
  e.gas.gamma = optional_value(gas, "gamma", e.gas.gamma);
  e.gas.discharge_coefficient =
      optional_value(gas, "discharge_coefficient", e.gas.discharge_coefficient);
  e.gas.gas_constant_J_per_kgK =
      optional_value(gas, "gas_constant_J_per_kgK", e.gas.gas_constant_J_per_kgK);
  gas.reject_unknown();
  TableReader cc = root.table("crankcase", false);
  e.crankcase_pressure_Pa = optional_value(cc, "pressure_kPa", e.crankcase_pressure_Pa, 1e3);
  e.crankcase_temperature_K = optional_value(cc, "temperature_K", e.crankcase_temperature_K);
  cc.reject_unknown();
  TableReader tl = root.table("top_land", true);
  e.top_land_volume_m3 = positive(tl, "volume_mm3", kMm3);
  e.top_land_temperature_K = positive(tl, "temperature_K", 1.0);
  e.top_land_flow_area_m2 = positive(tl, "flow_area_mm2", kMm2);
  e.top_land_diameter_m = optional_value(tl, "diameter_mm", 0.0, kMm);
  tl.reject_unknown();
  TableReader oil = root.table("oil", false);
  e.oil_viscosity_Pa_s = optional_value(oil, "viscosity_mPa_s", e.oil_viscosity_Pa_s, 1e-3);
  oil.reject_unknown();
  read_lubrication(root.table("lubrication", false), e.lubrication, 2.0 * e.crank.crank_radius_m);
  TableReader cyc = root.table("cycle", false);
  e.cycle.convergence_tolerance =
      optional_value(cyc, "convergence_tolerance", e.cycle.convergence_tolerance);
  if (const auto mc = cyc.optional_number("max_cycles")) {
    if (!(*mc >= 2 && *mc <= 1000) || std::floor(*mc) != *mc)
      cyc.fail("max_cycles", "must be an integer in [2, 1000], got " + number_text(*mc));
    e.cycle.max_cycles = static_cast<int>(*mc);
  }
  e.cycle.output_step_deg = optional_value(cyc, "output_step_deg", e.cycle.output_step_deg);
  e.cycle.relative_tolerance =
      optional_value(cyc, "relative_tolerance", e.cycle.relative_tolerance);
  e.cycle.max_step_deg = optional_value(cyc, "max_step_deg", e.cycle.max_step_deg);
  cyc.reject_unknown();
  TableReader ch = root.table("chamber", true);
  e.chamber_gas_temperature_K = optional_value(ch, "gas_temperature_K", e.top_land_temperature_K);
  e.chamber = read_chamber(ch, file, cr);
  ch.reject_unknown();

  const toml::node* rings = doc.get("rings");
  if (!rings || !rings->is_array_of_tables())
    root.fail("rings", "missing: the ring pack as [[rings]] tables (1 to 3)");
  root.mark_read("rings");
  const toml::array& arr = *rings->as_array();
  for (std::size_t k = 0; k < arr.size(); ++k) {
    TableReader r(arr[k].as_table(), file, "rings[" + std::to_string(k) + "]");
    e.rings.push_back(read_ring(r, file, k + 1 == arr.size()));
    for (std::size_t j = 0; j < k; ++j)
      if (csv_column_name(e.rings[j].name) == csv_column_name(e.rings[k].name))
        r.fail("name", "\"" + e.rings[k].name + "\" names the same ring (CSV column " +
                           csv_column_name(e.rings[k].name) + ") as rings[" + std::to_string(j) +
                           "]: ring names must differ");
  }
  root.reject_unknown();
  return e;
}

ringgas::EngineCase load_engine_case(const std::string& file, studies::AreaLibrary& library) {
  ringgas::EngineCase e = read_engine_case(file);
  try {
    return studies::prepare_engine(std::move(e), library);
  } catch (const std::invalid_argument& ex) {
    // The model's validation names the case file's field ("rings[0].restitution: ..."): add
    // the line it is on.
    const std::string m = ex.what();
    const std::size_t colon = m.find(": ");
    int line = 0;
    if (colon != std::string::npos) line = line_of(parse_toml_file(file), m.substr(0, colon));
    throw CaseFileError(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + m);
  }
}

std::vector<std::string> ring_case_files(const std::string& file) {
  const toml::table doc = parse_toml_file(file);
  std::vector<std::string> out;
  if (const toml::array* a = doc["rings"].as_array())
    for (const toml::node& n : *a)
      if (const toml::table* t = n.as_table())
        if (auto c = (*t)["case"].value<std::string>()) out.push_back(relative_to(file, *c));
  return out;
}

}  // namespace ringtwist::io
