ringtwist_test(viz_test viz_test.cpp LIBS ringtwist::viz_vtk)
# The forwarders only (what the command line links): VTK must come from the loadable module.
ringtwist_test(viz_render_loader_test render_loader_test.cpp LIBS ringtwist::viz)
# The pictures' readability rules on the shipped cases' results (labels, axes, colours).
ringtwist_test(viz_picture_rules_test picture_rules_test.cpp LIBS ringtwist::viz_vtk ringtwist::io)
ringtwist_test(viz_picture_text_test picture_text_test.cpp LIBS ringtwist::viz_image)
