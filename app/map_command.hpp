#pragma once
// `ringtwist map CASE [--speeds A:B:STEP] [--vacuum A:B:STEP] [--out DIR] [--threads N]
// [--png] [--no-warm-start]`: the engine map over speed x manifold vacuum (seed Ch. 4), on
// threads, and on MPI ranks under mpirun. Writes DIR/map.csv and DIR/map.json (rank 0).
// Exit status: 0 every point converged, 3 some point hit the cycle cap, 4 some point failed
// (its error is in the outputs); the map is written either way.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/picture_options.hpp"

namespace ringtwist::app {

inline constexpr int kExitNotConverged = 3;
inline constexpr int kExitPointFailed = 4;

struct MapOptionsCli {
  std::string case_file;
  std::string out_dir = "out";
  std::string speeds = "1000:5000:500";
  std::string vacuums = "0:22:2";
  int threads = 0;
  bool png = false;
  bool report = false;  ///< DIR/report.html with the maps (app/run_report.hpp)
  bool no_warm_start = false;
  PictureSize size;
};

void add_map_command(CLI::App& app, MapOptionsCli& o, int& exit_code);
int run_map_command(const MapOptionsCli& o);

}  // namespace ringtwist::app
