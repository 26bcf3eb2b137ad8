find_package(GTest REQUIRED)
include(GoogleTest)

# ringtwist_test(<name> <source> LIBS <libs...>): one GoogleTest executable per source file,
# each test registered with CTest.
function(ringtwist_test name source)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main ringtwist::options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${RINGTWIST_TEST_INCLUDE})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# Paths of the shipped cases and the built executable, for tests (never the working directory).
set(RINGTWIST_TEST_INCLUDE ${CMAKE_CURRENT_BINARY_DIR})
configure_file(test_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/test_paths.hpp @ONLY)

add_subdirectory(fea)
add_subdirectory(mesh)
add_subdirectory(ringgas)
add_subdirectory(verify)
add_subdirectory(app)
