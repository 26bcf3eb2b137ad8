find_package(GTest REQUIRED)
include(GoogleTest)

# ringtwist_test(<name> <source> LIBS <libs...>): one GoogleTest executable per source file,
# each test registered with CTest.
# ONE_PROCESS: the file's tests run as one ctest test in one process (gtest still reports and
# fails each), for files whose tests share an expensive fixture kept for the process (the
# shipped engine case's area matrices and cycle): computed once instead of once per test.
function(ringtwist_test name source)
  cmake_parse_arguments(T "ONE_PROCESS" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main ringtwist::options)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${RINGTWIST_TEST_INCLUDE})
  if(T_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# Paths of the shipped cases and the built executable, for tests (never the working directory).
set(RINGTWIST_TEST_INCLUDE ${CMAKE_CURRENT_BINARY_DIR})
configure_file(test_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/test_paths.hpp @ONLY)

add_subdirectory(common)
add_subdirectory(fea)
add_subdirectory(mesh)
add_subdirectory(ringgas)
add_subdirectory(studies)
add_subdirectory(io)
add_subdirectory(viz)
add_subdirectory(verify)
add_subdirectory(app)
add_subdirectory(python)

# Every shipped case is a runnable, tested document: run each one headless.
foreach(ring_case top_ring_barrel second_ring_taper_bevel)
  add_test(NAME case_${ring_case}
           COMMAND ringtwist areas ${PROJECT_SOURCE_DIR}/cases/${ring_case}.toml --out ${CMAKE_BINARY_DIR}/case_runs/${ring_case})
endforeach()
add_test(NAME case_oil_ring_three_piece
         COMMAND ringtwist position ${PROJECT_SOURCE_DIR}/cases/oil_ring_three_piece.toml --force -20 --moment 0)
add_test(NAME case_engine_5p4_v8_2000rpm
         COMMAND ringtwist cycle ${PROJECT_SOURCE_DIR}/cases/engine_5p4_v8_2000rpm.toml --out ${CMAKE_BINARY_DIR}/case_runs/engine
                 --positions 58,97,346,493)
add_test(NAME case_engine_5p4_v8_2000rpm_lubricated
         COMMAND ringtwist cycle ${PROJECT_SOURCE_DIR}/cases/engine_5p4_v8_2000rpm_lubricated.toml --out ${CMAKE_BINARY_DIR}/case_runs/engine_lubricated --png)
# The deactivation study case, both modes, with few cycles (the shipped 500 take a minute).
add_test(NAME case_deactivation_table3_slow
         COMMAND ringtwist deactivation ${PROJECT_SOURCE_DIR}/cases/deactivation_table3.toml --mode slow
                 --cycles 2 --out ${CMAKE_BINARY_DIR}/case_runs/deactivation_slow)
add_test(NAME case_deactivation_table3_fast
         COMMAND ringtwist deactivation ${PROJECT_SOURCE_DIR}/cases/deactivation_table3.toml --mode fast
                 --cycles 1 --out ${CMAKE_BINARY_DIR}/case_runs/deactivation_fast)
