ringtwist_test(viz_test viz_test.cpp LIBS ringtwist::viz_vtk)
# The forwarders only (what the command line links): VTK must come from the loadable module.
ringtwist_test(viz_render_loader_test render_loader_test.cpp LIBS ringtwist::viz)
