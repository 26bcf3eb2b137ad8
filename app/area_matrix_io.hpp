#pragma once
// areas.json / areas.csv: the gas-flow area matrices of one ring case.
//
// JSON: {"axial_force_N":[...], "twisting_moment_Nm":[...], "area_above_m2":[[...]],
//        "area_below_m2":[[...]], "side_clearance_m":..., "throat_circumference_m":...,
//        "floating":[[...]], "static_twist_mean_rad":..., "ring":{...}, "conventions":"..."}
// with area_*[i][j] at force i, moment j. CSV: one row per (F, M).
#include <string>

#include "mesh/area_matrix.hpp"
#include "mesh/ring_case.hpp"

namespace ringtwist::app {

std::string area_matrices_json(const mesh::AreaMatrices& a, const mesh::RingCase& c);
std::string area_matrices_csv(const mesh::AreaMatrices& a);

/// Reads areas.json (as written above). Throws std::runtime_error naming the file and field.
mesh::AreaMatrices read_area_matrices_json(const std::string& file);

}  // namespace ringtwist::app
