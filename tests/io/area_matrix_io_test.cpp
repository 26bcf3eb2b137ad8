// areas.json: the seated and free static twist, and files written before the seated state.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "io/area_matrix_io.hpp"

namespace ringtwist::io {
namespace {

mesh::AreaMatrices small_matrices() {
  mesh::AreaMatrices a;
  a.axial_force_N = {-1.0, 1.0};
  a.twisting_moment_Nm = {-0.1, 0.1};
  a.area_above_m2 = {{1e-6, 2e-6}, {3e-6, 4e-6}};
  a.area_below_m2 = {{4e-6, 3e-6}, {2e-6, 1e-6}};
  a.floating = {{0, 0}, {0, 0}};
  a.side_clearance_m = 3e-5;
  a.throat_circumference_m = 0.26;
  a.static_twist_mean_rad = -5.3e-3;
  a.static_twist_free_mean_rad = -5.5e-3;
  a.static_twist_theta_rad = {0.0, 1.0, 3.1};
  a.static_twist_rad = {-6e-3, -5e-3, -4e-3};
  a.static_twist_free_rad = {-7e-3, -5e-3, -3e-3};
  return a;
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / name;
  std::ofstream(p) << text;
  return p.string();
}

TEST(AreaMatrixIo, SeatedAndFreeStaticTwistRoundTrip) {
  mesh::RingCase c;
  c.name = "t";
  const mesh::AreaMatrices a = small_matrices();
  const std::string file = write_temp("ringtwist_areas_roundtrip.json", area_matrices_json(a, c));
  const mesh::AreaMatrices b = read_area_matrices_json(file);
  EXPECT_EQ(b.static_twist_mean_rad, a.static_twist_mean_rad);
  EXPECT_EQ(b.static_twist_free_mean_rad, a.static_twist_free_mean_rad);
  EXPECT_EQ(b.static_twist_theta_rad, a.static_twist_theta_rad);
  EXPECT_EQ(b.static_twist_rad, a.static_twist_rad);
  EXPECT_EQ(b.static_twist_free_rad, a.static_twist_free_rad);
}

// The face path and the seated light gap (a distorted bore) round trip; a file written before
// the face path reads as zeros; matrices of a distorted bore are refused for a round one.
TEST(AreaMatrixIo, FacePathAndLightGapRoundTrip) {
  mesh::RingCase c;
  c.name = "t";
  mesh::AreaMatrices a = small_matrices();
  a.area_face_m2 = {{0.0, 1e-9}, {2e-9, 0.0}};
  a.bore_deviation_m = {1e-5, -2e-6, 3e-6};
  a.light_gap_m = {0.0, 0.0, 4e-7};
  a.max_light_gap_m = 4e-7;
  a.nonconforming_arc_rad = 0.25;
  a.whole_ring = true;
  const std::string file = write_temp("ringtwist_areas_face.json", area_matrices_json(a, c));
  const mesh::AreaMatrices b = read_area_matrices_json(file);
  EXPECT_EQ(b.area_face_m2, a.area_face_m2);
  EXPECT_EQ(b.bore_deviation_m, a.bore_deviation_m);
  EXPECT_EQ(b.light_gap_m, a.light_gap_m);
  EXPECT_EQ(b.max_light_gap_m, a.max_light_gap_m);
  EXPECT_NEAR(b.nonconforming_arc_rad, a.nonconforming_arc_rad, 1e-15);
  EXPECT_TRUE(b.whole_ring);
  EXPECT_NE(area_matrices_csv(a).find("area_face_m2"), std::string::npos);

  nlohmann::json old = nlohmann::json::parse(area_matrices_json(small_matrices(), c));
  old.erase("area_face_m2");
  const mesh::AreaMatrices o =
      read_area_matrices_json(write_temp("ringtwist_areas_old.json", old.dump()));
  EXPECT_EQ(o.area_face_m2, (std::vector<std::vector<double>>{{0.0, 0.0}, {0.0, 0.0}}));

  nlohmann::json bad = nlohmann::json::parse(area_matrices_json(a, c));
  bad["area_face_m2"][0][1] = -1e-9;
  EXPECT_THROW(read_area_matrices_json(write_temp("ringtwist_areas_bad.json", bad.dump())),
               std::runtime_error);

  mesh::RingCase distorted = c;
  distorted.bore_distortion.harmonics = {{3, 2e-5, 0.5}};
  AreaMatrixInputs inputs;
  read_area_matrices_json(write_temp("ringtwist_areas_d.json", area_matrices_json(a, distorted)),
                          &inputs);
  EXPECT_NO_THROW(check_area_matrices_ring("f", inputs, distorted));
  try {
    check_area_matrices_ring("f", inputs, c);
    ADD_FAILURE() << "a distorted bore's matrices accepted for a round bore";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bore.distortion"), std::string::npos) << e.what();
  }
}

// Before the seated state, "static_twist_mean_rad" was the free ring's: read as the free
// value, the seated one unknown (NaN, written back as null and read as NaN again).
TEST(AreaMatrixIo, AFileWithoutTheFreeKeyCarriesTheFreeValue) {
  mesh::RingCase c;
  nlohmann::json j = nlohmann::json::parse(area_matrices_json(small_matrices(), c));
  for (const char* key : {"static_twist_free_mean_rad", "static_twist_theta_rad",
                          "static_twist_rad", "static_twist_free_rad"})
    j.erase(key);
  j["static_twist_mean_rad"] = -4.25e-3;
  const mesh::AreaMatrices old = read_area_matrices_json(write_temp("ringtwist_areas_old.json", j.dump()));
  EXPECT_EQ(old.static_twist_free_mean_rad, -4.25e-3);
  EXPECT_TRUE(std::isnan(old.static_twist_mean_rad));
  EXPECT_TRUE(old.static_twist_rad.empty());
  const nlohmann::json again = nlohmann::json::parse(area_matrices_json(old, c));
  EXPECT_TRUE(again["static_twist_mean_rad"].is_null());
  const mesh::AreaMatrices back =
      read_area_matrices_json(write_temp("ringtwist_areas_again.json", again.dump()));
  EXPECT_TRUE(std::isnan(back.static_twist_mean_rad));
  EXPECT_EQ(back.static_twist_free_mean_rad, -4.25e-3);
}

TEST(AreaMatrixIo, PerSectionTwistsMustHaveOneLength) {
  mesh::RingCase c;
  nlohmann::json j = nlohmann::json::parse(area_matrices_json(small_matrices(), c));
  j["static_twist_rad"] = {1.0};
  try {
    read_area_matrices_json(write_temp("ringtwist_areas_bad.json", j.dump()));
    ADD_FAILURE();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("static_twist_rad"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ringtwist::io
