find_package(benchmark REQUIRED)

add_executable(fea_bench fea_bench.cpp)
target_link_libraries(fea_bench PRIVATE ringtwist::fea benchmark::benchmark ringtwist::options)
