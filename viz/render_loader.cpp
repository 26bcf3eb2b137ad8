// The command line's side of the loadable renderer (viz/render_plugin.hpp): finds and opens
// libringtwist_render.so at the first picture or VTK file, and forwards every public viz
// function to it.
#include <dlfcn.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "viz/render_plugin.hpp"

namespace ringtwist::viz {

namespace {

std::filesystem::path executable_directory() {
  std::vector<char> buf(PATH_MAX + 1, '\0');
  const ssize_t n = readlink("/proc/self/exe", buf.data(), PATH_MAX);
  if (n <= 0) return {};
  return std::filesystem::path(std::string(buf.data(), static_cast<std::size_t>(n))).parent_path();
}

std::vector<std::string> candidate_paths() {
  if (const char* env = std::getenv("RINGTWIST_RENDER_LIBRARY"); env != nullptr && *env != '\0')
    return {env};
  const std::filesystem::path dir = executable_directory();
  return {(dir / ".." / "lib" / kRenderLibraryName).lexically_normal().string(),
          (dir / kRenderLibraryName).string()};
}

const RenderApi* load() {
  std::string tried;
  for (const std::string& path : candidate_paths()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += "\n  " + path + ": no such file";
      continue;
    }
    // RTLD_LOCAL: VTK's GLEW must find the module's GL hooks first in its own lookup scope
    // (viz/offscreen_gl.hpp). Never closed: VTK keeps static state until the process ends.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* err = dlerror();
      tried += "\n  " + path + ": " + (err != nullptr ? err : "dlopen failed");
      continue;
    }
    using Entry = const RenderApi* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, kRenderApiSymbol));
    if (entry == nullptr) {
      tried += "\n  " + path + ": has no symbol " + kRenderApiSymbol;
      continue;
    }
    const RenderApi* api = entry();
    if (api == nullptr || api->version != kRenderApiVersion || api->size != sizeof(RenderApi)) {
      tried += "\n  " + path + ": built for another version of ringtwist (render API " +
               std::to_string(api != nullptr ? api->version : -1) + ", expected " +
               std::to_string(kRenderApiVersion) + ")";
      continue;
    }
    return api;
  }
  throw std::runtime_error(
      std::string("pictures and VTK files need the renderer library ") + kRenderLibraryName +
      " (VTK on OSMesa), which could not be loaded; tried:" + tried +
      "\nset RINGTWIST_RENDER_LIBRARY to its path, or rebuild (it is built with ringtwist)");
}

}  // namespace

const RenderApi& render_api() {
  static std::once_flag once;
  static const RenderApi* api = nullptr;
  std::call_once(once, [] { api = load(); });  // a throw leaves the flag unset: retried
  return *api;
}

// --- forwarders: the same functions as the VTK library, for the command line ----------------

Image render_area_surface(const mesh::AreaMatrices& a, Flank which, const AreaSurfaceOptions& o,
                          AreaSurfaceInfo* info) {
  return render_api().render_area_surface(a, which, o, info);
}
Image render_convergence(const ConvergenceSeries& s, const ConvergencePlotOptions& o) {
  return render_api().render_convergence(s, o);
}
Image render_pressure_plot(const ringgas::CycleResult& r, const CyclePlotOptions& o,
                           LineChartInfo* info) {
  return render_api().render_pressure_plot(r, o, info);
}
Image render_position_plot(const ringgas::CycleResult& r,
                           const std::vector<std::string>& ring_names, const CyclePlotOptions& o) {
  return render_api().render_position_plot(r, ring_names, o);
}
Image render_flow_plot(const ringgas::CycleResult& r, const CyclePlotOptions& o,
                       LineChartInfo* info) {
  return render_api().render_flow_plot(r, o, info);
}
Image render_cumulative_flow_plot(const ringgas::CycleResult& r, double speed_rpm,
                                  const CyclePlotOptions& o, LineChartInfo* info) {
  return render_api().render_cumulative_flow_plot(r, speed_rpm, o, info);
}
Image render_film_plot(const ringgas::CycleResult& r, const std::vector<std::string>& ring_names,
                       const CyclePlotOptions& o) {
  return render_api().render_film_plot(r, ring_names, o);
}
Image render_friction_plot(const ringgas::CycleResult& r,
                           const std::vector<std::string>& ring_names, const CyclePlotOptions& o) {
  return render_api().render_friction_plot(r, ring_names, o);
}
SnapshotRing snapshot_ring(const mesh::RingModel& model, const mesh::RingPosition& position,
                           std::string name) {
  return render_api().snapshot_ring(model, position, std::move(name));
}
Image render_groove_snapshot(const std::vector<SnapshotRing>& rings, const SnapshotOptions& o,
                             SnapshotLayout* layout) {
  return render_api().render_groove_snapshot(rings, o, layout);
}
Image render_line_chart(const LineChart& chart, const LineChartOptions& o, LineChartInfo* info) {
  return render_api().render_line_chart(chart, o, info);
}
Image render_map(const MapField& field, const MapPlotOptions& o, MapPlotInfo* info) {
  return render_api().render_map(field, o, info);
}
Image render_ring_3d(const SnapshotRing& ring, const RingViewOptions& o, RingViewInfo* info) {
  return render_api().render_ring_3d(ring, o, info);
}
std::string encode_png(const Image& image) {
  return render_api().encode_png(image);
}
void write_png(const Image& image, const std::string& path) {
  render_api().write_png(image, path);
}
Image read_png(const std::string& path) {
  return render_api().read_png(path);
}
std::string ring_vtu_text(const mesh::RingModel& model, const mesh::RingPosition& position) {
  return render_api().ring_vtu_text(model, position);
}
void write_ring_vtu(const mesh::RingModel& model, const mesh::RingPosition& position,
                    const std::string& path) {
  render_api().write_ring_vtu(model, position, path);
}
std::string pvd_text(const std::vector<SeriesEntry>& entries) {
  return render_api().pvd_text(entries);
}
void write_pvd(const std::vector<SeriesEntry>& entries, const std::string& path) {
  render_api().write_pvd(entries, path);
}
std::string area_matrices_vts_text(const mesh::AreaMatrices& a) {
  return render_api().area_matrices_vts_text(a);
}
void write_area_matrices_vts(const mesh::AreaMatrices& a, const std::string& path) {
  render_api().write_area_matrices_vts(a, path);
}

std::string renderer_version_text() {
  return render_api().renderer_version_text();
}

}  // namespace ringtwist::viz
