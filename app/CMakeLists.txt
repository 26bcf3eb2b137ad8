# The command line: options, calls studies / io / viz. The library part is what the CLI tests
# and benchmarks of whole commands link.
add_library(ringtwist_app_lib verify_command.cpp progress_bar.cpp ring_commands.cpp
  cycle_command.cpp picture_options.cpp map_command.cpp deactivation_command.cpp
  optimise_command.cpp run_report.cpp areas_report.cpp cycle_report.cpp map_report.cpp)
add_library(ringtwist::app ALIAS ringtwist_app_lib)
target_include_directories(ringtwist_app_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ringtwist_app_lib PUBLIC ringtwist::io ringtwist::verify ringtwist::studies
                      ringtwist::viz CLI11::CLI11 PRIVATE ringtwist::options)

# The versions a run report names (app/run_report.hpp): ringtwist's, the commit it is built
# from (written at every build, cmake/write_build_versions.cmake), and the libraries found for
# this build (the renderer reports VTK's itself).
find_package(SUNDIALS QUIET)
find_package(Git QUIET)
set(_cholmod "unknown")
foreach(_h cholmod_core.h cholmod.h)
  if(CHOLMOD_INCLUDE_DIR AND EXISTS "${CHOLMOD_INCLUDE_DIR}/${_h}")
    file(STRINGS "${CHOLMOD_INCLUDE_DIR}/${_h}" _lines REGEX "^#define CHOLMOD_(MAIN|SUB|SUBSUB)_VERSION ")
    set(_parts "")
    foreach(_part MAIN SUB SUBSUB)
      foreach(_l ${_lines})
        if(_l MATCHES "^#define CHOLMOD_${_part}_VERSION +([0-9]+)")
          list(APPEND _parts ${CMAKE_MATCH_1})
        endif()
      endforeach()
    endforeach()
    list(LENGTH _parts _n)
    if(_n EQUAL 3)
      list(JOIN _parts "." _cholmod)
      break()
    endif()
  endif()
endforeach()
# "Name version|Name version|..." (no semicolons: they would split the command's argument)
set(_libs "Eigen ${Eigen3_VERSION}|CHOLMOD ${_cholmod}|SUNDIALS ${SUNDIALS_VERSION}|NLopt ${NLopt_VERSION}|toml++ ${tomlplusplus_VERSION}|CLI11 ${CLI11_VERSION}|nlohmann_json ${nlohmann_json_VERSION}")
set(_versions ${CMAKE_CURRENT_BINARY_DIR}/generated/app/build_versions.hpp)
add_custom_target(ringtwist_build_versions
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/build_versions.hpp.in -DOUT=${_versions}
          -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE} -DPROJECT_VERSION=${PROJECT_VERSION}
          "-DRINGTWIST_LIBRARY_VERSIONS=${_libs}" -P ${PROJECT_SOURCE_DIR}/cmake/write_build_versions.cmake
  BYPRODUCTS ${_versions} VERBATIM
  COMMENT "ringtwist: the commit and library versions for run reports")
add_dependencies(ringtwist_app_lib ringtwist_build_versions)
target_include_directories(ringtwist_app_lib PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(ringtwist main.cpp)
target_link_libraries(ringtwist PRIVATE ringtwist::app ringtwist::options)
