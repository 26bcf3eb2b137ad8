#include "app/picture_options.hpp"

#include <regex>

namespace ringtwist::app {

void add_size_option(CLI::App* cmd, PictureSize& size) {
  cmd->add_option_function<std::string>(
         "--size",
         [&size](const std::string& s) {
           static const std::regex re("^([0-9]{2,5})x([0-9]{2,5})$");
           std::smatch m;
           if (!std::regex_match(s, m, re)) throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT, e.g. 1600x1200");
           size.width = std::stoi(m[1]);
           size.height = std::stoi(m[2]);
           if (size.width < 200 || size.height < 150 || size.width > 8192 || size.height > 8192)
             throw CLI::ValidationError("--size", "width in [200, 8192], height in [150, 8192] pixels");
         },
         "Picture size in pixels, WIDTHxHEIGHT (default 1200x900)");
}

}  // namespace ringtwist::app
