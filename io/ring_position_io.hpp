#pragma once
// JSON form of a ring position (SPEC 3.7), shared by `position` and the cycle post-pass.
#include <nlohmann/json.hpp>

#include "mesh/light_gap.hpp"
#include "mesh/ring_model.hpp"

namespace ringtwist::io {

inline constexpr const char* kSignNote =
    "Signs: axial force positive up (toward the combustion chamber); twisting moment and twist "
    "positive when they lift the ring's outer (liner-side) edge and lower its inner edge.";

/// With `gap`, a "light_gap" block: the largest light gap and where, the arc where the face
/// does not touch the bore and its stretches (docs/model.md, "Bore distortion").
nlohmann::json position_json(const mesh::RingPosition& p,
                             const mesh::LightGapSummary* gap = nullptr);

}  // namespace ringtwist::io
