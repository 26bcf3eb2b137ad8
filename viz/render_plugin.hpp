#pragma once
// The renderer as a separately loaded library.
//
// Everything in viz/ that touches VTK or OSMesa is built twice over: as the static library
// ringtwist::viz_vtk (linked directly by the Python extension, the viz tests and benchmarks)
// and wrapped in the loadable module libringtwist_render.so. The command line links only
// ringtwist::viz: the same public functions (area_surface.hpp, groove_snapshot.hpp, ... with
// their VTK-free headers), each forwarding to the module, which is opened with dlopen at the
// first picture or VTK file. A run that writes none never loads VTK (about 80 shared
// libraries) and starts in a fraction of the time.
//
// The module exports one C function returning the table below; the table is checked by its
// version and size, so a module from another build is refused with a clear error.
#include <cstddef>

#include "viz/area_surface.hpp"
#include "viz/convergence_plot.hpp"
#include "viz/cycle_plots.hpp"
#include "viz/groove_snapshot.hpp"
#include "viz/image.hpp"
#include "viz/line_chart.hpp"
#include "viz/map_plots.hpp"
#include "viz/renderer_info.hpp"
#include "viz/ring_view_3d.hpp"
#include "viz/vtk_export.hpp"

namespace ringtwist::viz {

inline constexpr int kRenderApiVersion = 2;

struct RenderApi {
  int version = kRenderApiVersion;
  std::size_t size = sizeof(RenderApi);
  decltype(&::ringtwist::viz::render_area_surface) render_area_surface = nullptr;
  decltype(&::ringtwist::viz::render_convergence) render_convergence = nullptr;
  decltype(&::ringtwist::viz::render_pressure_plot) render_pressure_plot = nullptr;
  decltype(&::ringtwist::viz::render_position_plot) render_position_plot = nullptr;
  decltype(&::ringtwist::viz::render_flow_plot) render_flow_plot = nullptr;
  decltype(&::ringtwist::viz::render_cumulative_flow_plot) render_cumulative_flow_plot = nullptr;
  decltype(&::ringtwist::viz::render_film_plot) render_film_plot = nullptr;
  decltype(&::ringtwist::viz::render_friction_plot) render_friction_plot = nullptr;
  decltype(&::ringtwist::viz::snapshot_ring) snapshot_ring = nullptr;
  decltype(&::ringtwist::viz::render_groove_snapshot) render_groove_snapshot = nullptr;
  decltype(&::ringtwist::viz::render_line_chart) render_line_chart = nullptr;
  decltype(&::ringtwist::viz::render_map) render_map = nullptr;
  decltype(&::ringtwist::viz::render_ring_3d) render_ring_3d = nullptr;
  decltype(&::ringtwist::viz::encode_png) encode_png = nullptr;
  decltype(&::ringtwist::viz::write_png) write_png = nullptr;
  decltype(&::ringtwist::viz::read_png) read_png = nullptr;
  decltype(&::ringtwist::viz::ring_vtu_text) ring_vtu_text = nullptr;
  decltype(&::ringtwist::viz::write_ring_vtu) write_ring_vtu = nullptr;
  decltype(&::ringtwist::viz::pvd_text) pvd_text = nullptr;
  decltype(&::ringtwist::viz::write_pvd) write_pvd = nullptr;
  decltype(&::ringtwist::viz::area_matrices_vts_text) area_matrices_vts_text = nullptr;
  decltype(&::ringtwist::viz::write_area_matrices_vts) write_area_matrices_vts = nullptr;
  decltype(&::ringtwist::viz::renderer_version_text) renderer_version_text = nullptr;
};

/// The module's file name, looked for beside the executable (../lib/ and the executable's own
/// directory) unless the environment variable RINGTWIST_RENDER_LIBRARY names the file.
inline constexpr const char* kRenderLibraryName = "libringtwist_render.so";
/// The symbol the module exports: `const RenderApi* ringtwist_render_api()`.
inline constexpr const char* kRenderApiSymbol = "ringtwist_render_api";

/// The module's table, loading it at the first call (thread-safe). Throws std::runtime_error
/// naming the paths tried and the loader's message when the module cannot be loaded.
const RenderApi& render_api();

}  // namespace ringtwist::viz
