#include "app/areas_report.hpp"

#include <algorithm>

#include "mesh/ring_model.hpp"

namespace ringtwist::app {

namespace {
std::pair<double, double> range_mm2(const std::vector<std::vector<double>>& A) {
  double lo = 1e300, hi = -1e300;
  for (const auto& row : A)
    for (double v : row) {
      lo = std::min(lo, v * 1e6);
      hi = std::max(hi, v * 1e6);
    }
  return {lo, hi};
}
}  // namespace

std::string areas_report_html(const mesh::RingCase& c, const std::string& case_file,
                              const mesh::AreaMatrices& a, double seconds,
                              const std::string& png_above, const std::string& png_below) {
  RunReport r;
  r.title = "ringtwist areas: " + c.name;
  r.command_line = command_line_text();
  r.case_file = case_file;
  r.case_text = file_text(case_file);
  const auto [above_lo, above_hi] = range_mm2(a.area_above_m2);
  const auto [below_lo, below_hi] = range_mm2(a.area_below_m2);
  int floating = 0;
  for (const auto& row : a.floating)
    for (auto f : row) floating += f ? 1 : 0;
  r.tables.push_back(
      {"Key numbers",
       {{"grid (force x moment)", std::to_string(a.axial_force_N.size()) + " x " +
                                      std::to_string(a.twisting_moment_Nm.size())},
        {"axial force F [N]", g4(a.axial_force_N.front()) + " ... " + g4(a.axial_force_N.back())},
        {"twisting moment M [N m]",
         g4(a.twisting_moment_Nm.front()) + " ... " + g4(a.twisting_moment_Nm.back())},
        {"area above the ring [mm^2]", g4(above_lo) + " ... " + g4(above_hi)},
        {"area below the ring [mm^2]", g4(below_lo) + " ... " + g4(below_hi)},
        {"side clearance [mm]", g4(a.side_clearance_m * 1e3)},
        {"throat circumference [mm]", g4(a.throat_circumference_m * 1e3)},
        {"mean static twist [mrad]", g4(a.static_twist_mean_rad * 1e3)},
        {"load pairs where the ring floats", std::to_string(floating)},
        {"largest corner penetration [um]", g4(a.max_penetration_m * 1e6)},
        {"contact iterations", std::to_string(a.contact_iterations)},
        {"wall time [s]", g4(seconds)}}});
  if (!c.bore_distortion.empty()) {
    auto& rows = r.tables.back().rows;
    const auto [face_lo, face_hi] = range_mm2(a.area_face_m2);
    rows.insert(rows.end() - 1,
                {{"bore", std::string("distorted (") + (a.whole_ring ? "whole" : "half") +
                              " ring modelled)"},
                 {"seated: largest light gap [um]", g4(a.max_light_gap_m * 1e6)},
                 {"seated: arc failing to conform [deg]",
                  g4(a.nonconforming_arc_rad * 180.0 / 3.14159265358979323846)},
                 {"face path [mm^2]", g4(face_lo) + " ... " + g4(face_hi)}});
  }
  if (a.max_penetration_m > mesh::kPenetrationWarningFraction * a.side_clearance_m)
    r.warnings.push_back("at the grid's largest loads corners sink " +
                         g4(a.max_penetration_m * 1e6) + " um into the flanks, " +
                         g4(100.0 * a.max_penetration_m / a.side_clearance_m) +
                         " % of the side clearance; the open areas there err by about that "
                         "fraction");
  r.pictures.push_back({"gas-flow area above the ring over (F, M): 3-D surface and top view", png_above});
  r.pictures.push_back({"gas-flow area below the ring over (F, M): 3-D surface and top view", png_below});
  return report_html(r);
}

}  // namespace ringtwist::app
