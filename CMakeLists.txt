cmake_minimum_required(VERSION 3.22)
# C is enabled because Debian's VTK CMake config needs it (its MPI target).
project(ringtwist VERSION 0.1.0 LANGUAGES C CXX)

option(RINGTWIST_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(RINGTWIST_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(RINGTWIST_BUILD_TESTS "Build the test suite" ON)
option(RINGTWIST_BUILD_BENCH "Build the benchmarks" ON)
option(RINGTWIST_FUZZ "Build the libFuzzer targets of the case readers (clang; fuzz/)" OFF)
# The Python module (python/, pybind11). Not in the sanitizer or fuzz builds: an ASan-instrumented
# extension needs libasan preloaded into the Python interpreter.
if(RINGTWIST_SANITIZE OR RINGTWIST_FUZZ)
  set(_python_default OFF)
else()
  set(_python_default ON)
endif()
option(RINGTWIST_BUILD_PYTHON "Build the Python module (pybind11) into build/python/ringtwist" ${_python_default})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Executables export their symbols: viz's glXGetProcAddressARB / glewInit hooks must be seen by
# VTK's GLEW (viz/offscreen_gl.hpp).
set(CMAKE_ENABLE_EXPORTS ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also go into shared objects (the loadable renderer, viz/render_plugin.hpp,
# and the Python extension): position-independent code. -fno-semantic-interposition (below)
# keeps GCC inlining as it does for the executables.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# --- dependencies, found once -------------------------------------------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED CONFIG)  # Debian libnlopt-cxx-dev: nlopt.hpp (studies/)

# Warnings and sanitizers are applied per target through this interface library.
add_library(ringtwist_options INTERFACE)
add_library(ringtwist::options ALIAS ringtwist_options)
target_compile_features(ringtwist_options INTERFACE cxx_std_20)
target_compile_options(ringtwist_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast
                       # GCC 12 false positive in std::string concatenation (GCC bug 105329)
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
                       $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
if(RINGTWIST_WERROR)
  target_compile_options(ringtwist_options INTERFACE -Werror)
endif()
if(RINGTWIST_SANITIZE)
  target_compile_options(ringtwist_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(ringtwist_options INTERFACE -fsanitize=address,undefined)
endif()

if(RINGTWIST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RINGTWIST_FUZZ needs clang (libFuzzer): CXX=clang++-14")
  endif()
  target_compile_options(ringtwist_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(ringtwist_options INTERFACE -fsanitize=address,undefined)
endif()

# --- modules (dependencies point one way: app -> verify -> fea) ----------------
add_subdirectory(common)
add_subdirectory(fea)
add_subdirectory(mesh)
add_subdirectory(ringgas)
add_subdirectory(studies)
add_subdirectory(io)
add_subdirectory(viz)
add_subdirectory(verify)
add_subdirectory(app)
if(RINGTWIST_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(RINGTWIST_FUZZ)
  # The fuzz build runs only the fuzz targets (scripts/test.sh --fuzz).
  enable_testing()
  add_subdirectory(fuzz)
elseif(RINGTWIST_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RINGTWIST_BUILD_BENCH)
  add_subdirectory(bench)
endif()
