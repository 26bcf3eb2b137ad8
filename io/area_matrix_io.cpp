#include "io/area_matrix_io.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "io/json_file.hpp"
#include "mesh/area_matrix_inputs.hpp"

namespace ringtwist::io {

namespace {
constexpr const char* kConventions =
    "SI units. axial force positive up (toward the combustion chamber); twisting moment "
    "positive when it lifts the ring's outer (liner-side) edge. area_*[i][j] at "
    "axial_force_N[i], twisting_moment_Nm[j]; areas for the whole ring.";
}

std::string area_matrices_json(const mesh::AreaMatrices& a, const mesh::RingCase& c) {
  nlohmann::json j;
  j["axial_force_N"] = a.axial_force_N;
  j["twisting_moment_Nm"] = a.twisting_moment_Nm;
  j["area_above_m2"] = a.area_above_m2;
  j["area_below_m2"] = a.area_below_m2;
  // Matrices built without the face path (a round bore) are written with zeros.
  j["area_face_m2"] = a.area_face_m2.empty()
                          ? std::vector<std::vector<double>>(
                                a.area_below_m2.size(),
                                std::vector<double>(a.twisting_moment_Nm.size(), 0.0))
                          : a.area_face_m2;
  nlohmann::json fl = nlohmann::json::array();
  for (const auto& row : a.floating) {
    nlohmann::json r = nlohmann::json::array();
    for (char f : row) r.push_back(f != 0);
    fl.push_back(r);
  }
  j["floating"] = fl;
  j["side_clearance_m"] = a.side_clearance_m;
  j["throat_circumference_m"] = a.throat_circumference_m;
  // Seated (the headline figure) and free static twist; NaN (unknown) is written as null.
  auto number_or_null = [](double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
  };
  j["static_twist_mean_rad"] = number_or_null(a.static_twist_mean_rad);
  j["static_twist_free_mean_rad"] = number_or_null(a.static_twist_free_mean_rad);
  j["static_twist_theta_rad"] = a.static_twist_theta_rad;
  j["static_twist_rad"] = a.static_twist_rad;
  j["static_twist_free_rad"] = a.static_twist_free_rad;
  // The seated ring against its bore: light gap per section and where the face is open.
  j["whole_ring"] = a.whole_ring;
  j["bore_deviation_m"] = a.bore_deviation_m;
  j["light_gap_m"] = a.light_gap_m;
  j["max_light_gap_m"] = a.max_light_gap_m;
  j["nonconforming_arc_deg"] = a.nonconforming_arc_rad * 180.0 / 3.14159265358979323846;
  j["contact_iterations"] = a.contact_iterations;
  j["max_penetration_m"] = a.max_penetration_m;
  j["ring"] = {{"name", c.name},
               {"radial_width_m", c.section.radial_width_m},
               {"height_m", c.section.height_m},
               {"groove_height_m", c.groove.height_m},
               {"bore_diameter_m", c.bore_diameter_m},
               {"end_gap_m", c.end_gap_m},
               {"tangential_force_N", c.tangential_force_N}};
  nlohmann::json inputs = nlohmann::json::object();
  for (const auto& [name, value] : mesh::area_matrix_inputs(c)) inputs[name] = value;
  j["inputs"] = inputs;
  j["conventions"] = kConventions;
  return j.dump(1) + "\n";
}

std::string area_matrices_csv(const mesh::AreaMatrices& a) {
  std::ostringstream s;
  s << "axial_force_N,twisting_moment_Nm,area_above_m2,area_below_m2,area_face_m2,floating\n";
  char buf[200];
  for (std::size_t i = 0; i < a.axial_force_N.size(); ++i)
    for (std::size_t k = 0; k < a.twisting_moment_Nm.size(); ++k) {
      std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g,%.10g,%d\n", a.axial_force_N[i],
                    a.twisting_moment_Nm[k], a.area_above_m2[i][k], a.area_below_m2[i][k],
                    a.area_face_m2.empty() ? 0.0 : a.area_face_m2[i][k],
                    a.floating[i][k] ? 1 : 0);
      s << buf;
    }
  return s.str();
}

mesh::AreaMatrices read_area_matrices_json(const std::string& file, AreaMatrixInputs* inputs) {
  const nlohmann::json j = read_json_file(file, "area-matrix file");
  mesh::AreaMatrices a;
  auto need = [&](const char* key) -> const nlohmann::json& {
    if (!j.contains(key)) throw std::runtime_error(file + ": missing field \"" + key + "\"");
    return j[key];
  };
  try {
    a.axial_force_N = need("axial_force_N").get<std::vector<double>>();
    a.twisting_moment_Nm = need("twisting_moment_Nm").get<std::vector<double>>();
    a.area_above_m2 = need("area_above_m2").get<std::vector<std::vector<double>>>();
    a.area_below_m2 = need("area_below_m2").get<std::vector<std::vector<double>>>();
    // Files written before the face path: a round bore's, zero.
    if (j.contains("area_face_m2"))
      a.area_face_m2 = j["area_face_m2"].get<std::vector<std::vector<double>>>();
    else
      a.area_face_m2.assign(a.area_below_m2.size(),
                            std::vector<double>(a.area_below_m2.empty() ? 0 : a.area_below_m2[0].size(), 0.0));
    if (j.contains("whole_ring")) a.whole_ring = j["whole_ring"].get<bool>();
    for (auto [key, v] : {std::pair{"bore_deviation_m", &a.bore_deviation_m},
                          std::pair{"light_gap_m", &a.light_gap_m}})
      if (j.contains(key)) *v = j[key].get<std::vector<double>>();
    if (j.contains("max_light_gap_m")) a.max_light_gap_m = j["max_light_gap_m"].get<double>();
    if (j.contains("nonconforming_arc_deg"))
      a.nonconforming_arc_rad =
          j["nonconforming_arc_deg"].get<double>() * 3.14159265358979323846 / 180.0;
    a.side_clearance_m = need("side_clearance_m").get<double>();
    a.throat_circumference_m = need("throat_circumference_m").get<double>();
    if (j.contains("max_penetration_m")) a.max_penetration_m = j["max_penetration_m"].get<double>();
    // Files written before the seated state carry only "static_twist_mean_rad", the free
    // ring's value: read it as the free value and leave the seated one unknown (NaN).
    auto number = [&](const char* key) {
      return j[key].is_null() ? std::nan("") : j[key].get<double>();
    };
    if (j.contains("static_twist_free_mean_rad")) {
      a.static_twist_free_mean_rad = number("static_twist_free_mean_rad");
      if (j.contains("static_twist_mean_rad"))
        a.static_twist_mean_rad = number("static_twist_mean_rad");
    } else if (j.contains("static_twist_mean_rad")) {
      a.static_twist_free_mean_rad = number("static_twist_mean_rad");
      a.static_twist_mean_rad = std::nan("");
    }
    for (auto [key, v] : {std::pair{"static_twist_theta_rad", &a.static_twist_theta_rad},
                          std::pair{"static_twist_rad", &a.static_twist_rad},
                          std::pair{"static_twist_free_rad", &a.static_twist_free_rad}})
      if (j.contains(key)) *v = j[key].get<std::vector<double>>();
    const std::size_t ns = a.static_twist_theta_rad.size();
    if (a.static_twist_rad.size() != ns || a.static_twist_free_rad.size() != ns)
      throw std::runtime_error(file +
                               ": static_twist_theta_rad, static_twist_rad and "
                               "static_twist_free_rad must have the same length");
    if (inputs) {
      if (!j.contains("inputs"))
        throw std::runtime_error(file +
                                 ": no \"inputs\" block (written by an older ringtwist): "
                                 "recompute the matrices with `ringtwist areas`");
      *inputs = j["inputs"].get<AreaMatrixInputs>();
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + ": wrong type of a field: " + e.what());
  }
  const std::size_t nf = a.axial_force_N.size(), nm = a.twisting_moment_Nm.size();
  if (nf < 2 || nm < 2) throw std::runtime_error(file + ": the grids need at least 2 points each");
  for (const auto* m : {&a.area_above_m2, &a.area_below_m2, &a.area_face_m2}) {
    if (m->size() != nf)
      throw std::runtime_error(file + ": area matrix rows do not match axial_force_N");
    for (const auto& row : *m)
      if (row.size() != nm)
        throw std::runtime_error(file + ": area matrix columns do not match twisting_moment_Nm");
  }
  for (const auto* g : {&a.axial_force_N, &a.twisting_moment_Nm})
    for (std::size_t k = 0; k < g->size(); ++k)
      if (!std::isfinite((*g)[k]) || (k > 0 && !((*g)[k] > (*g)[k - 1])))
        throw std::runtime_error(file + ": " +
                                 (g == &a.axial_force_N ? "axial_force_N" : "twisting_moment_Nm") +
                                 " must be finite and strictly increasing");
  for (const auto* m : {&a.area_above_m2, &a.area_below_m2, &a.area_face_m2})
    for (const auto& row : *m)
      for (double v : row)
        if (!std::isfinite(v) || v < 0.0)
          throw std::runtime_error(file + ": " +
                                   (m == &a.area_above_m2   ? "area_above_m2"
                                    : m == &a.area_below_m2 ? "area_below_m2"
                                                            : "area_face_m2") +
                                   " has a negative or non-finite area");
  if ((!a.bore_deviation_m.empty() && a.bore_deviation_m.size() != a.static_twist_theta_rad.size()) ||
      (!a.light_gap_m.empty() && a.light_gap_m.size() != a.static_twist_theta_rad.size()))
    throw std::runtime_error(file + ": bore_deviation_m and light_gap_m must have one value per "
                                    "section of static_twist_theta_rad");
  a.floating.assign(nf, std::vector<char>(nm, 0));
  return a;
}

void check_area_matrices_ring(const std::string& file, const AreaMatrixInputs& inputs,
                              const mesh::RingCase& c) {
  std::string differ;
  for (const auto& [name, value] : mesh::area_matrix_inputs(c)) {
    const auto it = inputs.find(name);
    const std::string in_file = it == inputs.end() ? "(absent)" : it->second;
    if (in_file != value) {
      if (!differ.empty()) differ += "; ";
      differ += name + " " + in_file + " in the file, " + value + " in the ring case";
    }
  }
  // Inputs listed only when not at their default (a distorted bore, the whole ring): a file
  // that has them does not match a ring case without them.
  const auto listed = mesh::area_matrix_inputs(c);
  for (const auto& [name, value] : inputs) {
    if (name.rfind("bore.", 0) != 0 && name != "model.whole_ring") continue;
    bool found = false;
    for (const auto& [n, v] : listed) found = found || n == name;
    if (!found) {
      if (!differ.empty()) differ += "; ";
      differ += name + " " + value + " in the file, (absent) in the ring case";
    }
  }
  if (!differ.empty())
    throw std::runtime_error(file + ": the area matrices were computed for a different ring: " +
                             differ + "; recompute them with `ringtwist areas`");
}

}  // namespace ringtwist::io
