#include "viz/renderer_info.hpp"

#include <GL/osmesa.h>
#include <vtkVersion.h>

namespace ringtwist::viz {

std::string renderer_version_text() {
  return std::string("VTK ") + vtkVersion::GetVTKVersion() + ", OSMesa API " +
         std::to_string(OSMESA_MAJOR_VERSION) + "." + std::to_string(OSMESA_MINOR_VERSION);
}

}  // namespace ringtwist::viz
