#include "viz/offscreen_renderer.hpp"

#include <unistd.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <filesystem>
#include <stdexcept>

#include "common/file_output.hpp"

namespace ringtwist::viz {

OffscreenRenderer::OffscreenRenderer(int width, int height)
    : context_(width, height), window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()) {
  window_->SetSize(width, height);
  window_->SetReadyForRendering(true);  // the context is ours and already current
  window_->SetIsCurrent(true);
  window_->SetOffScreenRendering(true);
  window_->SetMultiSamples(0);
}

OffscreenRenderer::~OffscreenRenderer() {
  window_->Finalize();
}

vtkGenericOpenGLRenderWindow* OffscreenRenderer::window() {
  return window_;
}

vtkRenderer* OffscreenRenderer::add_viewport(double x0, double y0, double x1, double y1, double r,
                                             double g, double b) {
  vtkNew<vtkRenderer> ren;
  ren->SetViewport(x0, y0, x1, y1);
  ren->SetBackground(r, g, b);
  window_->AddRenderer(ren);
  return ren;  // owned by the window
}

Image OffscreenRenderer::capture() {
  context_.make_current();
  window_->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window_);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* img = grab->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  Image out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  auto* data = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < out.height; ++y)  // VTK's row 0 is the bottom
    std::copy(data + 3 * static_cast<std::size_t>(y) * out.width,
              data + 3 * static_cast<std::size_t>(y + 1) * out.width,
              out.rgb.begin() + 3 * static_cast<std::size_t>(out.height - 1 - y) * out.width);
  return out;
}

std::string encode_png(const Image& image) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(image.width, image.height, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* data = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < image.height; ++y)
    std::copy(image.rgb.begin() + 3 * static_cast<std::size_t>(image.height - 1 - y) * image.width,
              image.rgb.begin() + 3 * static_cast<std::size_t>(image.height - y) * image.width,
              data + 3 * static_cast<std::size_t>(y) * image.width);
  vtkNew<vtkPNGWriter> w;
  w->SetWriteToMemory(1);
  w->SetInputData(img);
  w->Write();
  vtkUnsignedCharArray* bytes = w->GetResult();
  if (w->GetErrorCode() != 0 || !bytes || bytes->GetNumberOfValues() == 0)
    throw std::runtime_error("cannot encode a PNG image");
  return std::string(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                     static_cast<std::size_t>(bytes->GetNumberOfValues()));
}

void write_png(const Image& image, const std::string& path) {
  write_file_atomically(path, encode_png(image));
}

Image read_png(const std::string& path) {
  vtkNew<vtkPNGReader> r;
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error(path + ": not a PNG file");
  r->SetFileName(path.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  int dims[3];
  img->GetDimensions(dims);
  const int nc = img->GetNumberOfScalarComponents();
  Image out;
  out.width = dims[0];
  out.height = dims[1];
  out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  auto* data = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 3; ++c)
        out.rgb[3 * (static_cast<std::size_t>(out.height - 1 - y) * out.width + x) + c] =
            data[nc * (static_cast<std::size_t>(y) * out.width + x) + (nc >= 3 ? c : 0)];
  return out;
}

}  // namespace ringtwist::viz
