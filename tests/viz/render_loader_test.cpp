// The loadable renderer (viz/render_plugin.hpp): a process that links only the forwarders has
// no VTK mapped until its first picture; the module then draws through the same functions; a
// module that cannot be loaded gives an error naming what was tried. Each test runs in its own
// process (gtest_discover_tests), so each starts with the module not loaded.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "viz/image.hpp"
#include "viz/line_chart.hpp"
#include "viz/render_plugin.hpp"

namespace ringtwist::viz {
namespace {

std::string mapped_files() {
  std::ifstream in("/proc/self/maps");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool mapped(const std::string& name) {
  return mapped_files().find(name) != std::string::npos;
}

// ctest runs each test in a fresh process; run by hand in one process, the later tests would see
// the module already loaded.
#define REQUIRE_MODULE_NOT_LOADED() \
  if (mapped(kRenderLibraryName)) GTEST_SKIP() << "needs a process of its own (ctest)"

LineChart ramp_chart() {
  LineChart c;
  c.title = "ramp";
  c.x_title = "x [-]";
  c.y_title = "y [-]";
  c.curves.push_back({"y = 2x", {0.0, 1.0, 2.0}, {0.0, 2.0, 4.0}, false});
  return c;
}

TEST(RenderLoader, VtkIsLoadedOnlyAtTheFirstPicture) {
  ::unsetenv("DISPLAY");
  ::unsetenv("RINGTWIST_RENDER_LIBRARY");
  REQUIRE_MODULE_NOT_LOADED();
  EXPECT_FALSE(mapped("libvtk"));
  EXPECT_FALSE(mapped(kRenderLibraryName));
  const Image img = render_line_chart(ramp_chart(), {320, 240});
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
  EXPECT_GT(img.distinct_colours(), 3u);  // axes, text and the curve on a white ground
  EXPECT_TRUE(mapped(kRenderLibraryName));
  EXPECT_TRUE(mapped("libvtkRenderingCore"));
  EXPECT_TRUE(mapped("libOSMesa"));
}

// Every entry of the module's table is set (a function added to the table but not to
// render_plugin_entry.cpp would be a null call), and the newest ones answer.
TEST(RenderLoader, EveryTableEntryIsSet) {
  ::unsetenv("DISPLAY");
  ::unsetenv("RINGTWIST_RENDER_LIBRARY");
  const RenderApi& api = render_api();
  // The entries are function pointers after the version and size fields.
  constexpr std::size_t kFirst = offsetof(RenderApi, render_area_surface);
  static_assert((sizeof(RenderApi) - kFirst) % sizeof(void (*)()) == 0);
  const auto* bytes = reinterpret_cast<const unsigned char*>(&api);
  for (std::size_t at = kFirst; at < sizeof(RenderApi); at += sizeof(void (*)())) {
    void (*entry)() = nullptr;
    std::memcpy(&entry, bytes + at, sizeof entry);
    EXPECT_NE(entry, nullptr) << "table entry at byte " << at;
  }
  EXPECT_EQ(renderer_version_text().rfind("VTK 9", 0), 0u) << renderer_version_text();
}

TEST(RenderLoader, PngRoundTripThroughTheModule) {
  ::unsetenv("DISPLAY");
  const Image img = render_line_chart(ramp_chart(), {200, 150});
  const auto path = std::filesystem::temp_directory_path() / "ringtwist_render_loader_test.png";
  write_png(img, path.string());
  const Image back = read_png(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.height, img.height);
  EXPECT_EQ(back.rgb, img.rgb);  // PNG is lossless
}

TEST(RenderLoader, MissingModuleNamesThePathAndTheVariableThenRecovers) {
  REQUIRE_MODULE_NOT_LOADED();
  ::setenv("RINGTWIST_RENDER_LIBRARY", "/nonexistent/dir/libringtwist_render.so", 1);
  try {
    (void)render_api();
    FAIL() << "a missing module must not load";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent/dir/libringtwist_render.so: no such file"), std::string::npos)
        << msg;
    EXPECT_NE(msg.find("RINGTWIST_RENDER_LIBRARY"), std::string::npos) << msg;
  }
  EXPECT_FALSE(mapped("libvtk"));
  ::unsetenv("RINGTWIST_RENDER_LIBRARY");
  EXPECT_EQ(render_api().version, kRenderApiVersion);  // a failed load is retried
}

TEST(RenderLoader, ALibraryWithoutTheEntryPointIsRefused) {
  REQUIRE_MODULE_NOT_LOADED();
  // Any shared library this process already maps will do: libstdc++ has no such symbol.
  const std::string maps = mapped_files();
  const auto at = maps.find("libstdc++.so");
  ASSERT_NE(at, std::string::npos);
  const auto start = maps.rfind(' ', at) + 1;
  const std::string path = maps.substr(start, maps.find('\n', at) - start);
  ::setenv("RINGTWIST_RENDER_LIBRARY", path.c_str(), 1);
  try {
    (void)render_api();
    FAIL() << "a library without " << kRenderApiSymbol << " must be refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": has no symbol ringtwist_render_api"),
              std::string::npos)
        << e.what();
  }
  ::unsetenv("RINGTWIST_RENDER_LIBRARY");
}

}  // namespace
}  // namespace ringtwist::viz
