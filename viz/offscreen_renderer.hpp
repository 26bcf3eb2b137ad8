#pragma once
// A VTK render window on an OffscreenContext, read back as an RGB image and written as PNG.
#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

#include "viz/image.hpp"
#include "viz/offscreen_gl.hpp"

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace ringtwist::viz {

class OffscreenRenderer {
 public:
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// A renderer covering [x0, x1] x [y0, y1] of the window (normalised, origin bottom-left).
  vtkRenderer* add_viewport(double x0, double y0, double x1, double y1, double r = 1, double g = 1,
                            double b = 1);
  vtkGenericOpenGLRenderWindow* window();
  /// Renders and reads the pixels back.
  Image capture();
  [[nodiscard]] int width() const { return context_.width(); }
  [[nodiscard]] int height() const { return context_.height(); }

 private:
  OffscreenContext context_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
};

}  // namespace ringtwist::viz
