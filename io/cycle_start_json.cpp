#include "io/cycle_start_json.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "io/json_file.hpp"

namespace ringtwist::io {

namespace {

constexpr const char* kFormat = "ringtwist periodic start";
constexpr int kVersion = 1;
constexpr ringgas::Seat kSeats[] = {ringgas::Seat::Lower, ringgas::Seat::Upper,
                                    ringgas::Seat::Floating};

const char* seat_name(ringgas::Seat s) {
  switch (s) {
    case ringgas::Seat::Lower:
      return "lower";
    case ringgas::Seat::Upper:
      return "upper";
    case ringgas::Seat::Floating:
      break;
  }
  return "floating";
}

}  // namespace

nlohmann::json cycle_start_json(const ringgas::EngineCase& e, const ringgas::CycleStart& s) {
  nlohmann::json j;
  j["format"] = kFormat;
  j["version"] = kVersion;
  j["case"] = e.name;
  j["speed_rpm"] = e.speed_rpm;
  j["manifold_pressure_Pa"] = e.manifold_pressure_Pa;
  j["rings"] = nlohmann::json::array();
  for (const ringgas::RingInPack& r : e.rings) j["rings"].push_back(r.name);
  j["seats"] = nlohmann::json::array();
  for (ringgas::Seat seat : s.seats) j["seats"].push_back(seat_name(seat));
  j["state"] = s.state;
  return j;
}

ringgas::CycleStart read_cycle_start_json(const std::string& file, const ringgas::EngineCase& e) {
  const nlohmann::json j = read_json_file(file, "periodic-start file");
  auto fail = [&](const std::string& what) { throw std::runtime_error(file + ": " + what); };
  if (!j.is_object() || !j.contains("format") || j["format"] != kFormat)
    fail("not a periodic-start file (\"format\" must be \"" + std::string(kFormat) +
         "\"; write one with `ringtwist cycle CASE --save-start FILE`)");
  if (!j.contains("version") || j["version"] != kVersion)
    fail("\"version\" must be " + std::to_string(kVersion));
  for (const char* key : {"rings", "seats", "state"})
    if (!j.contains(key) || !j[key].is_array()) fail(std::string("missing array \"") + key + "\"");
  const nlohmann::json& rings = j["rings"];
  if (rings.size() != e.rings.size())
    fail("\"rings\": " + std::to_string(rings.size()) + " rings, but the engine case has " +
         std::to_string(e.rings.size()));
  for (std::size_t k = 0; k < rings.size(); ++k)
    if (!rings[k].is_string() || rings[k].get<std::string>() != e.rings[k].name)
      fail("\"rings\"[" + std::to_string(k) + "]: " + rings[k].dump() +
           " is not the engine case's ring \"" + e.rings[k].name + "\"");
  ringgas::CycleStart s;
  const nlohmann::json& seats = j["seats"];
  if (seats.size() != e.rings.size())
    fail("\"seats\": " + std::to_string(seats.size()) + " entries for " +
         std::to_string(e.rings.size()) + " rings");
  for (std::size_t k = 0; k < seats.size(); ++k) {
    const std::string name = seats[k].is_string() ? seats[k].get<std::string>() : seats[k].dump();
    const auto seat = std::find_if(std::begin(kSeats), std::end(kSeats),
                                   [&](ringgas::Seat t) { return name == seat_name(t); });
    if (seat == std::end(kSeats))
      fail("\"seats\"[" + std::to_string(k) + "]: " + name +
           " (allowed: \"lower\", \"upper\", \"floating\")");
    s.seats.push_back(*seat);
  }
  const nlohmann::json& state = j["state"];
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (!state[i].is_number() || !std::isfinite(state[i].get<double>()))
      fail("\"state\"[" + std::to_string(i) + "]: " + state[i].dump() + " is not a finite number");
    s.state.push_back(state[i].get<double>());
  }
  return s;
}

}  // namespace ringtwist::io
