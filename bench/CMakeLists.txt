find_package(benchmark REQUIRED)

add_executable(fea_bench fea_bench.cpp)
target_link_libraries(fea_bench PRIVATE ringtwist::fea benchmark::benchmark ringtwist::options)

add_executable(mesh_bench mesh_bench.cpp)
target_link_libraries(mesh_bench PRIVATE ringtwist::io benchmark::benchmark ringtwist::options)
target_compile_definitions(mesh_bench PRIVATE RINGTWIST_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

add_executable(ringgas_bench ringgas_bench.cpp)
target_link_libraries(ringgas_bench PRIVATE ringtwist::io benchmark::benchmark ringtwist::options)
target_compile_definitions(ringgas_bench PRIVATE RINGTWIST_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

add_executable(viz_bench viz_bench.cpp)
target_link_libraries(viz_bench PRIVATE ringtwist::app benchmark::benchmark ringtwist::options)
target_compile_definitions(viz_bench PRIVATE RINGTWIST_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

add_executable(map_bench map_bench.cpp)
target_link_libraries(map_bench PRIVATE ringtwist::io benchmark::benchmark ringtwist::options)
target_compile_definitions(map_bench PRIVATE RINGTWIST_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

add_executable(lubrication_bench lubrication_bench.cpp)
target_link_libraries(lubrication_bench PRIVATE ringtwist::ringgas benchmark::benchmark ringtwist::options)

add_executable(deactivation_bench deactivation_bench.cpp)
target_link_libraries(deactivation_bench PRIVATE ringtwist::io benchmark::benchmark ringtwist::options)
target_compile_definitions(deactivation_bench PRIVATE RINGTWIST_CASES_DIR="${PROJECT_SOURCE_DIR}/cases")

# Not a timing benchmark: the film's load and friction against the cells (docs/lubrication.md).
add_executable(film_grid_study film_grid_study.cpp)
target_link_libraries(film_grid_study PRIVATE ringtwist::io ringtwist::options)
