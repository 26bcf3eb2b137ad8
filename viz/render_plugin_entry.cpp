// The loadable renderer's one exported symbol (viz/render_plugin.hpp). Linked with
// -Bsymbolic: the module's own definitions of the viz functions win over the forwarders of
// the same names that the executable exports.
#include "viz/render_plugin.hpp"

namespace {

ringtwist::viz::RenderApi make_api() {
  namespace v = ringtwist::viz;
  v::RenderApi a;
  a.render_area_surface = &v::render_area_surface;
  a.render_convergence = &v::render_convergence;
  a.render_pressure_plot = &v::render_pressure_plot;
  a.render_position_plot = &v::render_position_plot;
  a.render_flow_plot = &v::render_flow_plot;
  a.render_cumulative_flow_plot = &v::render_cumulative_flow_plot;
  a.render_film_plot = &v::render_film_plot;
  a.render_friction_plot = &v::render_friction_plot;
  a.snapshot_ring = &v::snapshot_ring;
  a.render_groove_snapshot = &v::render_groove_snapshot;
  a.render_line_chart = &v::render_line_chart;
  a.render_map = &v::render_map;
  a.render_ring_3d = &v::render_ring_3d;
  a.encode_png = &v::encode_png;
  a.write_png = &v::write_png;
  a.read_png = &v::read_png;
  a.ring_vtu_text = &v::ring_vtu_text;
  a.write_ring_vtu = &v::write_ring_vtu;
  a.pvd_text = &v::pvd_text;
  a.write_pvd = &v::write_pvd;
  a.area_matrices_vts_text = &v::area_matrices_vts_text;
  a.write_area_matrices_vts = &v::write_area_matrices_vts;
  a.renderer_version_text = &v::renderer_version_text;
  return a;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const ringtwist::viz::RenderApi*
ringtwist_render_api() {
  static const ringtwist::viz::RenderApi api = make_api();
  return &api;
}
