add_library(ringtwist_verify
  verification_case.cpp straight_beam_cases.cpp ring_frame.cpp ring_cases.cpp run_all.cpp)
add_library(ringtwist::verify ALIAS ringtwist_verify)
target_include_directories(ringtwist_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtwist_verify PUBLIC ringtwist::fea PRIVATE ringtwist::options)
