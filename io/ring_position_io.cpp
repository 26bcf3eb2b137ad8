#include "io/ring_position_io.hpp"

namespace ringtwist::io {

nlohmann::json position_json(const mesh::RingPosition& p, const mesh::LightGapSummary* gap) {
  nlohmann::json j;
  j["axial_force_N"] = p.axial_force_N;
  j["twisting_moment_Nm"] = p.twisting_moment_Nm;
  j["area_above_m2"] = p.area_above_m2;
  j["area_below_m2"] = p.area_below_m2;
  j["area_face_m2"] = p.area_face_m2;
  j["contact_iterations"] = p.contact_iterations;
  j["flank_contacts"] = p.flank_contacts;
  j["floating"] = p.floating;
  j["max_penetration_m"] = p.max_penetration_m;
  j["upper_flank_force_N"] = p.upper_flank_force_N;
  j["lower_flank_force_N"] = p.lower_flank_force_N;
  j["liner_force_N"] = p.liner_force_N;
  j["soft_support_force_N"] = p.soft_support_force_N;
  j["rolling_iterations"] = p.rolling_iterations;
  j["warnings"] = p.warnings;
  nlohmann::json s = nlohmann::json::array();
  for (const mesh::SectionPosition& x : p.sections)
    s.push_back({{"theta_rad", x.theta_rad},
                 {"twist_rad", x.twist_rad},
                 {"centroid_dr_m", x.centroid_dr_m},
                 {"centroid_dz_m", x.centroid_dz_m},
                 {"gap_outer_top_m", x.gap_outer_top_m},
                 {"gap_inner_top_m", x.gap_inner_top_m},
                 {"gap_outer_bottom_m", x.gap_outer_bottom_m},
                 {"gap_inner_bottom_m", x.gap_inner_bottom_m},
                 {"liner_force_N", x.liner_force_N},
                 {"liner_contact_z_m", x.liner_contact_z_m},
                 {"force_outer_top_N", x.force_outer_top_N},
                 {"force_inner_top_N", x.force_inner_top_N},
                 {"force_outer_bottom_N", x.force_outer_bottom_N},
                 {"force_inner_bottom_N", x.force_inner_bottom_N},
                 {"bore_deviation_m", x.bore_deviation_m},
                 {"light_gap_m", x.light_gap_m},
                 {"liner_contact", x.liner_contact}});
  j["sections"] = s;
  if (gap) {
    constexpr double kDeg = 180.0 / 3.14159265358979323846;
    nlohmann::json stretches = nlohmann::json::array();
    for (const auto& [a, b] : gap->nonconforming_stretches_rad)
      stretches.push_back({a * kDeg, b * kDeg});
    j["light_gap"] = {{"max_light_gap_m", gap->max_light_gap_m},
                      {"theta_of_max_deg", gap->theta_of_max_rad * kDeg},
                      {"open_arc_deg", gap->open_arc_rad * kDeg},
                      {"nonconforming_arc_deg", gap->nonconforming_arc_rad * kDeg},
                      {"nonconforming_stretches_deg", stretches},
                      {"resolution_m", mesh::kLightGapResolution_m}};
  }
  j["conventions"] = kSignNote;
  return j;
}

}  // namespace ringtwist::io
