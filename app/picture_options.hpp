#pragma once
// `--size WxH` for every command that draws pictures.
#include <CLI/CLI.hpp>
#include <string>

namespace ringtwist::app {

struct PictureSize {
  int width = 1200, height = 900;
};

/// Adds `--size WxH` (default 1200x900) to a command.
void add_size_option(CLI::App* cmd, PictureSize& size);

}  // namespace ringtwist::app
