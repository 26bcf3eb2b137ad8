# The only module that links VTK. Rendering is off-screen on OSMesa (offscreen_gl.hpp).
#
# Three libraries (viz/render_plugin.hpp):
#   ringtwist::viz_image  the VTK-free Image, its layout helpers, label checks, tick and
#                         number texts;
#   ringtwist::viz_vtk    every picture and VTK file, linked directly by the Python extension,
#                         the viz tests and benchmarks;
#   ringtwist_render      viz_vtk as a loadable module (build/lib/libringtwist_render.so);
#   ringtwist::viz        what the command line links: the same functions forwarding to the
#                         module, opened at the first picture, so VTK is never loaded otherwise.
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
  RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D InteractionStyle IOImage IOXML
  FiltersGeneral FiltersSources)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)

add_library(ringtwist_viz_image image.cpp image_layout.cpp text_boxes.cpp value_text.cpp axis_ticks.cpp)
add_library(ringtwist::viz_image ALIAS ringtwist_viz_image)
target_include_directories(ringtwist_viz_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtwist_viz_image PRIVATE ringtwist::options)

# The charts as data (VTK-free): the cycle charts' curves and panels, for both sides.
add_library(ringtwist_viz_charts cycle_charts.cpp)
add_library(ringtwist::viz_charts ALIAS ringtwist_viz_charts)
target_include_directories(ringtwist_viz_charts PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtwist_viz_charts PUBLIC ringtwist::viz_image ringtwist::ringgas PRIVATE ringtwist::options)
set_target_properties(ringtwist_viz_charts PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(ringtwist_viz_vtk
  offscreen_gl.cpp offscreen_renderer.cpp scene_helpers.cpp groove_snapshot.cpp ring_view_3d.cpp
  area_surface.cpp cycle_plots.cpp vtk_export.cpp map_plots.cpp line_chart.cpp
  convergence_plot.cpp labels.cpp plot_2d.cpp heat_map.cpp renderer_info.cpp)
add_library(ringtwist::viz_vtk ALIAS ringtwist_viz_vtk)
target_include_directories(ringtwist_viz_vtk PUBLIC ${PROJECT_SOURCE_DIR})
# OSMesa first: its GL symbols must win over libGL's (see offscreen_gl.hpp).
target_link_libraries(ringtwist_viz_vtk PUBLIC PkgConfig::OSMESA ringtwist::viz_image ringtwist::viz_charts ringtwist::common
                      ringtwist::mesh ringtwist::ringgas ${VTK_LIBRARIES} ${CMAKE_DL_LIBS}
                      PRIVATE ringtwist::options)
vtk_module_autoinit(TARGETS ringtwist_viz_vtk MODULES ${VTK_LIBRARIES})
# The static libraries go into a shared object: position-independent code.
set_target_properties(ringtwist_viz_vtk PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(ringtwist_render MODULE render_plugin_entry.cpp)
target_link_libraries(ringtwist_render PRIVATE ringtwist::viz_vtk ringtwist::options)
# -Bsymbolic: the module's own viz functions win over the executable's forwarders of the same
# names (the executables export their symbols, CMAKE_ENABLE_EXPORTS).
target_link_options(ringtwist_render PRIVATE -Wl,-Bsymbolic)
set_target_properties(ringtwist_render PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_library(ringtwist_viz render_loader.cpp)
add_library(ringtwist::viz ALIAS ringtwist_viz)
target_include_directories(ringtwist_viz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtwist_viz PUBLIC ringtwist::viz_image ringtwist::viz_charts ringtwist::mesh ringtwist::ringgas
                      ${CMAKE_DL_LIBS} PRIVATE ringtwist::options)
# Whatever links the forwarders gets the module built.
add_dependencies(ringtwist_viz ringtwist_render)
