#pragma once
// areas.json / areas.csv: the gas-flow area matrices of one ring case.
//
// JSON: {"axial_force_N":[...], "twisting_moment_Nm":[...], "area_above_m2":[[...]],
//        "area_below_m2":[[...]], "side_clearance_m":..., "throat_circumference_m":...,
//        "floating":[[...]], "static_twist_mean_rad":..., "static_twist_free_mean_rad":...,
//        "static_twist_theta_rad":[...], "static_twist_rad":[...], "static_twist_free_rad":[...],
//        "ring":{...}, "inputs":{...}, "conventions":"..."}
// static_twist_mean_rad is the seated ring's (RingModel::seat); files without
// static_twist_free_mean_rad (older) carry the free ring's value under static_twist_mean_rad
// and are read so: free = that value, seated = NaN (written back as null).
// with area_*[i][j] at force i, moment j. CSV: one row per (F, M).
#include <map>
#include <string>

#include "mesh/area_matrix.hpp"
#include "mesh/ring_case.hpp"

namespace ringtwist::io {

std::string area_matrices_json(const mesh::AreaMatrices& a, const mesh::RingCase& c);
std::string area_matrices_csv(const mesh::AreaMatrices& a);

/// The inputs an areas.json was computed for (its "inputs" block: mesh::area_matrix_inputs).
using AreaMatrixInputs = std::map<std::string, std::string>;

/// Reads areas.json (as written above). Throws std::runtime_error naming the file and field for
/// a missing or mistyped field, grids that are not strictly increasing and finite, matrices of
/// the wrong shape, and areas that are negative or not finite.
mesh::AreaMatrices read_area_matrices_json(const std::string& file,
                                           AreaMatrixInputs* inputs = nullptr);

/// Throws std::runtime_error naming what differs if `inputs` (from an areas.json) are not those
/// of ring case `c`.
void check_area_matrices_ring(const std::string& file, const AreaMatrixInputs& inputs,
                              const mesh::RingCase& c);

}  // namespace ringtwist::io
