#pragma once
// What the renderer was built with ("VTK 9.1.0, OSMesa 22.3"), for run reports. VTK-free
// header; the command line's forwarder loads the renderer module (viz/render_plugin.hpp).
#include <string>

namespace ringtwist::viz {

std::string renderer_version_text();

}  // namespace ringtwist::viz
