#include "app/picture_options.hpp"

#include <algorithm>
#include <cctype>

namespace ringtwist::app {

void add_size_option(CLI::App* cmd, PictureSize& size) {
  cmd->add_option_function<std::string>(
      "--size",
      [&size](const std::string& s) {
        const std::size_t x = s.find('x');
        auto digits = [](const std::string& t) {
          return !t.empty() && t.size() <= 5 &&
                 std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c); });
        };
        if (x == std::string::npos || !digits(s.substr(0, x)) || !digits(s.substr(x + 1)))
          throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT, e.g. 1600x1200");
        size.width = std::stoi(s.substr(0, x));
        size.height = std::stoi(s.substr(x + 1));
        if (size.width < 200 || size.height < 150 || size.width > 8192 || size.height > 8192)
          throw CLI::ValidationError("--size",
                                     "width in [200, 8192], height in [150, 8192] pixels");
      },
      "Picture size in pixels, WIDTHxHEIGHT (default 1200x900)");
}

}  // namespace ringtwist::app
