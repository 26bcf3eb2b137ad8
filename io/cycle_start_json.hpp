#pragma once
// A converged cycle's start state as a file (`ringtwist cycle --save-start FILE`), to start a
// later run of the same pack from it (`--warm-start FILE`): one cycle then suffices when the
// operating point is unchanged, a few when it is near.
//
// JSON: {"format":"ringtwist periodic start", "version":1, "case":"...", "speed_rpm":...,
//        "manifold_pressure_Pa":..., "rings":["top ring", ...], "seats":["lower"|"upper"|
//        "floating", ...], "state":[...]}
// "state" is the pack's ODE state in its layout order (gas masses and pressures of the volumes,
// then cumulative path masses, ignored on reading, then ring positions and velocities and film
// states); "seats" is per ring.
#include <nlohmann/json.hpp>
#include <string>

#include "ringgas/cycle_solver.hpp"
#include "ringgas/engine_case.hpp"

namespace ringtwist::io {

nlohmann::json cycle_start_json(const ringgas::EngineCase& e, const ringgas::CycleStart& s);

/// Reads a start written by cycle_start_json for engine case e. Throws std::runtime_error naming
/// the file and field for a file that cannot be read or parsed, another format, a missing or
/// mistyped field, a value that is not finite, an unknown seat, or rings that are not e's (by
/// count and name). The state's length is checked against the pack by run_cycles.
ringgas::CycleStart read_cycle_start_json(const std::string& file, const ringgas::EngineCase& e);

}  // namespace ringtwist::io
