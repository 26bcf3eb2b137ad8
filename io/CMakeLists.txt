# Case readers (TOML), result writers (JSON, CSV), the atomic writer: no VTK, no command line.
# (verify: the verification table's JSON.)
add_library(ringtwist_io
  toml_reader.cpp ring_case_file.cpp engine_case_file.cpp area_matrix_io.cpp pressure_trace_csv.cpp
  ring_position_io.cpp point_json.cpp csv_text.cpp deactivation_case_file.cpp grid_text.cpp
  study_case_file.cpp cycle_output.cpp verification_json.cpp cycle_start_json.cpp json_file.cpp
  bore_radius_csv.cpp light_gap_csv.cpp table_lines.cpp)
add_library(ringtwist::io ALIAS ringtwist_io)
target_include_directories(ringtwist_io PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtwist_io PUBLIC ringtwist::studies ringtwist::verify ringtwist::ringgas ringtwist::mesh
                      tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                      PRIVATE ringtwist::options)
