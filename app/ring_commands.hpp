#pragma once
// `ringtwist areas CASE [--out DIR] [--threads N]` and
// `ringtwist position CASE --force N --moment NM [--json FILE]`.
#include <CLI/CLI.hpp>
#include <string>

#include "app/picture_options.hpp"

namespace ringtwist::app {

struct AreasOptions {
  std::string case_file;
  std::string out_dir = "out";
  int threads = 0;
  bool png = false;  ///< DIR/areas_above.png, DIR/areas_below.png
  bool vtk = false;  ///< DIR/areas.vts
  bool report = false;  ///< DIR/report.html (app/run_report.hpp)
  PictureSize size;
};

struct PositionOptions {
  std::string case_file;
  double force_N = 0.0;
  double moment_Nm = 0.0;
  std::string json_path;
  std::string png_dir;   ///< DIR/groove.png (snapshot) and DIR/ring_3d.png
  std::string vtk_path;  ///< the ring as .vtu
  std::string light_gap_csv;  ///< the light gap per section (io/light_gap_csv.hpp)
  PictureSize size;
};

void add_ring_commands(CLI::App& app, AreasOptions& areas, PositionOptions& position,
                       int& exit_code);

int run_areas(const AreasOptions& o);
int run_position(const PositionOptions& o);

}  // namespace ringtwist::app
