// Reading engine cases: a key left out keeps the model's default (in SI, not in file units),
// the [lubrication] table reaches ringgas::LubricationCase, and bad values name the field.
#include "io/engine_case_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "test_paths.hpp"

namespace ringtwist {
namespace {

namespace fs = std::filesystem;

// Every `from` in `s` replaced by `to`.
std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string shipped_text() {
  std::ifstream in(std::string(test::kCasesDir) + "/engine_5p4_v8_2000rpm.toml");
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Ring cases named absolutely so that the copy can live anywhere.
  return replace_all(s, "case = \"", "case = \"" + std::string(test::kCasesDir) + "/");
}

// Remove the whole table `[name]` (header to the next header) from a case text.
std::string without_table(const std::string& s, const std::string& name) {
  const auto a = s.find("\n[" + name + "]");
  if (a == std::string::npos) throw std::logic_error("no table " + name);
  const auto b = s.find("\n[", a + 1);
  return s.substr(0, a) + s.substr(b);
}

std::string write_case(const std::string& text, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("ringtwist_io_" + tag);
  fs::create_directories(dir);
  const fs::path f = dir / "engine.toml";
  std::ofstream(f) << text;
  return f.string();
}

TEST(EngineCaseFile, OmittedTablesKeepTheModelDefaults) {
  std::string s = shipped_text();
  for (const char* t : {"oil", "crankcase", "lubrication"})
    if (s.find(std::string("\n[") + t + "]") != std::string::npos) s = without_table(s, t);
  const ringgas::EngineCase e = io::read_engine_case(write_case(s, "defaults"));
  const ringgas::EngineCase d;
  EXPECT_DOUBLE_EQ(e.oil_viscosity_Pa_s, d.oil_viscosity_Pa_s);
  EXPECT_DOUBLE_EQ(e.crankcase_pressure_Pa, d.crankcase_pressure_Pa);
  EXPECT_FALSE(e.lubrication.enabled);
  EXPECT_DOUBLE_EQ(e.lubrication.ring_roughness_m, d.lubrication.ring_roughness_m);
  EXPECT_DOUBLE_EQ(e.lubrication.liner_youngs_modulus_Pa, d.lubrication.liner_youngs_modulus_Pa);
  const ringgas::RingInPack r;
  EXPECT_DOUBLE_EQ(e.rings[0].min_film_m, r.min_film_m);
  EXPECT_DOUBLE_EQ(e.rings[0].depth_below_top_ring_m, 0.0);
}

TEST(EngineCaseFile, LubricationTableIsReadInSi) {
  std::string s = shipped_text();
  s +=
      "\n[lubrication]\nenabled = true\noil_grade = \"SAE 10W\"\nliner_temperature_K = [420, 380]\n"
      "ring_roughness_um = 0.25\nliner_roughness_um = 0.4\nliner_youngs_modulus_GPa = 120\n"
      "boundary_friction = 0.12\ncells = 60\ngrid = \"uniform\"\ncondition = \"half_sommerfeld\"\n"
      "supply_film_um = 5\ncoupling = \"monolithic\"\nfilm_step_deg = 0.25\n";
  const ringgas::EngineCase e = io::read_engine_case(write_case(s, "lube"));
  const auto& l = e.lubrication;
  EXPECT_TRUE(l.enabled);
  EXPECT_DOUBLE_EQ(l.ring_roughness_m, 0.25e-6);
  EXPECT_DOUBLE_EQ(l.liner_roughness_m, 0.4e-6);
  EXPECT_DOUBLE_EQ(l.liner_youngs_modulus_Pa, 120e9);
  EXPECT_DOUBLE_EQ(l.boundary_friction, 0.12);
  EXPECT_EQ(l.cells, 60);
  EXPECT_FALSE(l.graded_grid);
  EXPECT_TRUE(ringgas::LubricationCase{}.graded_grid);  // the default: graded, 32 cells
  EXPECT_EQ(ringgas::LubricationCase{}.cells, 32);
  EXPECT_EQ(l.condition, ringgas::lube::CavitationCondition::HalfSommerfeld);
  EXPECT_DOUBLE_EQ(l.supply_film_m, 5e-6);
  EXPECT_FALSE(l.staggered_film);
  EXPECT_TRUE(ringgas::LubricationCase{}.staggered_film);  // the default
  EXPECT_DOUBLE_EQ(l.film_step_deg, 0.25);
  const auto sae10 = ringgas::lube::vogel_constants(ringgas::lube::OilGrade::SAE10W);
  EXPECT_DOUBLE_EQ(l.oil.a_cP, sae10.a_cP);
  // Liner temperature: 420 K at TDC, 380 K one stroke (105.8 mm) below, linear between.
  EXPECT_NEAR(l.liner_temperature.at(0.0), 420.0, 1e-9);
  EXPECT_NEAR(l.liner_temperature.at(0.0529), 400.0, 1e-9);
}

TEST(EngineCaseFile, BadLubricationValuesNameTheField) {
  const std::string base = shipped_text() + "\n[lubrication]\nenabled = true\n";
  for (const auto& [extra, field] :
       {std::pair{"ring_roughness_um = 50\n", "lubrication.ring_roughness_um"},
        std::pair{"oil_grade = \"SAE 99\"\n", "lubrication.oil_grade"},
        std::pair{"cells = 7.5\n", "lubrication.cells"},
        std::pair{"cells = 193\n", "lubrication.cells"},
        std::pair{"grid = \"fine\"\n", "lubrication.grid"},
        std::pair{"coupling = \"loose\"\n", "lubrication.coupling"},
        std::pair{"film_step_deg = 0\n", "lubrication.film_step_deg"},
        std::pair{"film_step_deg = 5\n", "lubrication.film_step_deg"},
        std::pair{"liner_temperature_K = [420]\n", "lubrication.liner_temperature_K"},
        std::pair{"liner_poisson_ratio = 0.7\n", "lubrication.liner_poisson_ratio"},
        std::pair{"oil_grade = \"SAE 30\"\nvogel_a_cP = 0.1\n", "lubrication.vogel_a_cP"},
        std::pair{"viscosity = 3\n", "viscosity"}}) {
    try {
      io::read_engine_case(write_case(base + extra, "bad"));
      ADD_FAILURE() << "accepted " << extra;
    } catch (const std::exception& ex) {
      EXPECT_NE(std::string(ex.what()).find(field), std::string::npos) << ex.what();
      EXPECT_NE(std::string(ex.what()).find("engine.toml"), std::string::npos) << ex.what();
    }
  }
}

// The model's own validation (ringgas::validate, after the reader) names the field and, mapped
// back by the reader, the file and the line it is on.
TEST(EngineCaseFile, ModelValidationErrorsNameTheLine) {
  std::string s = replace_all(shipped_text(), "mode = \"twist\"",
                              "mode = \"no_twist\"");  // no area sweep
  const auto at = s.find("restitution = 0.3");
  s.replace(at, 17, "restitution = 3.0");
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += s[i] == '\n';
  studies::AreaLibrary library(1);
  try {
    io::load_engine_case(write_case(s, "model_validation"), library);
    ADD_FAILURE() << "restitution 3 accepted";
  } catch (const std::exception& ex) {
    EXPECT_NE(std::string(ex.what()).find("engine.toml:" + std::to_string(line) +
                                          ": rings[0].restitution"),
              std::string::npos)
        << ex.what();
  }
}

}  // namespace
}  // namespace ringtwist
