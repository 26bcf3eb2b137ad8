# The command line: options, calls studies / io / viz. The library part is what the CLI tests
# and benchmarks of whole commands link.
add_library(ringtwist_app_lib verify_command.cpp progress_bar.cpp ring_commands.cpp
  cycle_command.cpp picture_options.cpp map_command.cpp deactivation_command.cpp
  optimise_command.cpp run_report.cpp areas_report.cpp cycle_report.cpp map_report.cpp)
add_library(ringtwist::app ALIAS ringtwist_app_lib)
target_include_directories(ringtwist_app_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtwist_app_lib PUBLIC ringtwist::io ringtwist::verify ringtwist::studies
                      ringtwist::viz CLI11::CLI11 PRIVATE ringtwist::options)

# The versions a run report names (app/run_report.hpp): ringtwist's, its commit at configure
# time, and the libraries found for this build (the renderer reports VTK's itself).
find_package(SUNDIALS QUIET)
find_package(Git QUIET)
set(_commit "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE _commit
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _git_rc)
  if(NOT _git_rc EQUAL 0)
    set(_commit "unknown")
  endif()
endif()
set(_cholmod "unknown")
if(CHOLMOD_INCLUDE_DIR AND EXISTS "${CHOLMOD_INCLUDE_DIR}/cholmod.h")
  file(STRINGS "${CHOLMOD_INCLUDE_DIR}/cholmod.h" _v REGEX "^#define CHOLMOD_(MAIN|SUB|SUBSUB)_VERSION")
  string(REGEX REPLACE ".*MAIN_VERSION[ \t]+([0-9]+).*SUB_VERSION[ \t]+([0-9]+).*SUBSUB_VERSION[ \t]+([0-9]+).*"
         "\\1.\\2.\\3" _cholmod "${_v}")
endif()
set(RINGTWIST_LIBRARY_VERSIONS "Eigen ${Eigen3_VERSION}; CHOLMOD ${_cholmod}; SUNDIALS ${SUNDIALS_VERSION}; NLopt ${NLopt_VERSION}; toml++ ${tomlplusplus_VERSION}; CLI11 ${CLI11_VERSION}; nlohmann_json ${nlohmann_json_VERSION}")
set(RINGTWIST_GIT_COMMIT "${_commit}")
configure_file(build_versions.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/build_versions.hpp @ONLY)
target_include_directories(ringtwist_app_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(ringtwist main.cpp)
target_link_libraries(ringtwist PRIVATE ringtwist::app ringtwist::options)
