#pragma once
// `ringtwist cycle CASE [--out DIR] [--positions DEG,DEG,...]`: the coupled gas / ring cycle of
// an engine case; writes DIR/cycle.csv (one row per output crank angle of the converged cycle)
// and DIR/summary.json, and with --positions the FE ring positions at those crank angles
// (DIR/positions.json).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/picture_options.hpp"

namespace ringtwist::app {

struct CycleOptionsCli {
  std::string case_file;
  std::string out_dir = "out";
  std::vector<double> positions_deg;
  int threads = 0;
  bool png =
      false;  ///< the cycle charts (+ groove_<deg>deg.png with --positions)
  bool vtk = false;  ///< with --positions: ring<k>_<deg>deg.vtu and a ring<k>.pvd series
  std::string warm_start_file;  ///< start from this periodic state (io/cycle_start_json.hpp)
  std::string save_start_file;  ///< write the last cycle's start state here
  bool report = false;  ///< DIR/report.html with every picture (app/run_report.hpp)
  PictureSize size;
};

void add_cycle_command(CLI::App& app, CycleOptionsCli& o, int& exit_code);
int run_cycle(const CycleOptionsCli& o);

}  // namespace ringtwist::app
