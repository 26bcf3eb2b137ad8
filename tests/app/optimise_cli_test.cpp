// End-to-end runs of `ringtwist optimise`: the files a short study writes and what they hold,
// and the bad-input contract (a clear error naming file, line and field; exit 2; nothing
// written); a failing initial design is exit 4. The engine is the shipped 5.4 L V8 with every
// ring in no-twist mode (no area matrices to compute: these tests are about the command).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_helpers.hpp"
#include "viz/image.hpp"

namespace {

namespace fs = std::filesystem;
using ringtwist::test::kCasesDir;
const auto& run = ringtwist::test::run_ringtwist;
const auto& read = ringtwist::test::read_text;

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

// The study: the top ring's end gap and the second ring's thickness (test-2 bounds) at one point.
const char* const kStudy = R"([study]
name = "cli test"
engine_case = "engine.toml"

[objective]
kind = "blowby"
normalisation = "initial"

[algorithm]
method = "cobyla"
initial_step = 0.25
max_evaluations = 5

[[variables]]
ring = "top ring"
dimension = "end_gap"
lower_mm = 0.05
upper_mm = 2.0

[[variables]]
ring = "second ring"
dimension = "thickness"
initial_mm = 1.51
lower_mm = 0.5
upper_mm = 1.5246

[[points]]
speed_rpm = 2500
manifold_vacuum_inHg = 8
weight = 1.0

[maps]
speeds_rpm = [2000, 3000]
vacuums_inHg = "0:10:10"
)";

// The engine case (no-twist rings, ring cases by absolute path) and the study, with an edit.
fs::path study(const fs::path& dir, const std::string& from = "", const std::string& to = "") {
  std::string engine = read(fs::path(kCasesDir) / "engine_5p4_v8_2000rpm.toml");
  replace_all(engine, "case = \"", "case = \"" + std::string(kCasesDir) + "/");
  replace_all(engine, "mode = \"twist\"", "mode = \"no_twist\"");
  ringtwist::test::write_text(dir / "engine.toml", engine);
  std::string text = kStudy;
  if (!from.empty()) ringtwist::test::replace_once(text, from, to);
  return ringtwist::test::write_text(dir / "study.toml", text);
}

TEST(OptimiseCli, WritesHistoryResultConvergenceAndMapsSideBySide) {
  const fs::path dir = ringtwist::test::fresh_dir("optimise_ok");
  const auto r = run("optimise " + study(dir).string() + " --out " + (dir / "out").string() +
                     " --threads 2 --size 400x300");
  ASSERT_EQ(r.status, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(read(dir / "out" / "result.json"));
  const int n = j["evaluations"].get<int>();
  EXPECT_GE(n, 2);
  EXPECT_LE(n, 5);
  EXPECT_DOUBLE_EQ(j["initial_G"].get<double>(), 1.0);
  EXPECT_LE(j["final_G"].get<double>(), 1.0);
  EXPECT_FALSE(j["convergence_reason"].get<std::string>().empty());
  ASSERT_EQ(j["variables"].size(), 2u);
  EXPECT_EQ(j["variables"][0]["name"].get<std::string>(), "top ring end gap");
  EXPECT_DOUBLE_EQ(j["variables"][0]["initial_mm"].get<double>(), 0.2);  // the ring case's
  for (const auto& v : j["variables"]) {
    EXPECT_GE(v["optimum_mm"].get<double>(), v["lower_mm"].get<double>());
    EXPECT_LE(v["optimum_mm"].get<double>(), v["upper_mm"].get<double>());
  }
  // G = |blow-by| / |initial blow-by| at the one point (normalisation "initial").
  const double b0 = j["initial"]["points"][0]["blowby_mg_per_cycle"].get<double>();
  const double b1 = j["optimum"]["points"][0]["blowby_mg_per_cycle"].get<double>();
  EXPECT_NEAR(j["final_G"].get<double>(), std::abs(b1 / b0), 1e-9);
  EXPECT_NEAR(j["scale_per_mg_per_cycle"].get<double>(), 1.0 / std::abs(b0), 1e-9 / std::abs(b0));
  // history.csv: a header and one row per evaluation, the first the initial design.
  std::istringstream csv(read(dir / "out" / "history.csv"));
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  int rows = 1;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, n);
  EXPECT_EQ(header.rfind("evaluation,request,role,perturbed_variable,perturbation_sign,"
                         "top_ring_end_gap_mm,second_ring_thickness_mm,objective_G",
                         0),
            0u)
      << header;
  EXPECT_NE(header.find("p1_2500rpm_8inHg_blowby_mg_per_cycle"), std::string::npos);
  EXPECT_EQ(first.rfind("0,-1,initial,,0,0.2,1.51,1,", 0), 0u) << first;
  // The maps: 2 x 2 points for each design; the pictures side by side (twice as wide).
  EXPECT_EQ(j["maps"]["initial"]["blowby_L_per_min"].size(), 4u);
  EXPECT_EQ(j["maps"]["optimised"]["backflow_mg_per_cycle"].size(), 4u);
  const ringtwist::viz::Image m =
      ringtwist::viz::read_png((dir / "out" / "maps_blowby.png").string());
  EXPECT_EQ(m.width, 800);
  EXPECT_EQ(m.height, 300);
  EXPECT_TRUE(fs::exists(dir / "out" / "maps_backflow.png"));
  EXPECT_GT(ringtwist::viz::read_png((dir / "out" / "convergence.png").string()).distinct_colours(),
            3u);
  fs::remove_all(dir);
}

TEST(OptimiseCli, AFailingInitialDesignIsExitFourAndWritesNothing) {
  const fs::path dir = ringtwist::test::fresh_dir("optimise_fail");
  const auto r = run(
      "optimise " + study(dir, "manifold_vacuum_inHg = 8", "manifold_vacuum_inHg = 28.5").string() +
      " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 4) << r.output;
  EXPECT_NE(r.output.find("initial design fails at 2500 rpm, 28.5 inHg"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

struct BadStudy {
  const char* what;
  const char* from;
  const char* to;
  const char* expect;  ///< in the message, after "study.toml:<line>: "
};

class OptimiseCliBadInput : public ::testing::TestWithParam<BadStudy> {};

TEST_P(OptimiseCliBadInput, IsAClearErrorNamingTheLineAndWritesNothing) {
  const BadStudy& b = GetParam();
  const fs::path dir = ringtwist::test::fresh_dir(std::string("optimise_") + b.what);
  const auto r =
      run("optimise " + study(dir, b.from, b.to).string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(b.expect), std::string::npos) << r.output;
  EXPECT_GE(ringtwist::test::line_named(r.output, "study.toml"), 1)
      << "no line number: " << r.output;
  EXPECT_FALSE(fs::exists(dir / "out"));
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, OptimiseCliBadInput,
    ::testing::Values(
        BadStudy{"unknown_field", "initial_step = 0.25", "initial_stepp = 0.25",
                 "algorithm.initial_stepp: unknown field"},
        BadStudy{
            "unknown_ring", "ring = \"top ring\"", "ring = \"first ring\"",
            "variables[0].ring: \"first ring\" is not a ring of the engine case (\"top ring\", "
            "\"second ring\", \"oil ring\")"},
        BadStudy{"thinner_than_the_model", "lower_mm = 0.5", "lower_mm = 0.2",
                 "variables[1].lower_mm: the second ring thickness of 0.2 mm is outside the ring "
                 "model: groove.height_mm"},
        BadStudy{"initial_outside", "initial_mm = 1.51", "initial_mm = 1.6",
                 "variables[1].initial_mm: must be within [0.5 mm, 1.5246 mm]"},
        BadStudy{"bounds_reversed", "upper_mm = 2.0", "upper_mm = 0.01",
                 "variables[0].upper_mm: must be above lower_mm"},
        BadStudy{"zero_weight", "weight = 1.0", "weight = 0", "points[0].weight: must be > 0"},
        BadStudy{"step_for_cobyla", "initial_step = 0.25", "step = 0.01",
                 "algorithm.step: the finite-difference step is for slsqp only"},
        BadStudy{"bad_method", "method = \"cobyla\"", "method = \"sqp\"",
                 "algorithm.method: \"sqp\" is not one of"},
        BadStudy{"bad_map_grid", "vacuums_inHg = \"0:10:10\"", "vacuums_inHg = \"10:0:10\"",
                 "maps.vacuums_inHg"}),
    [](const ::testing::TestParamInfo<BadStudy>& i) { return std::string(i.param.what); });

}  // namespace
