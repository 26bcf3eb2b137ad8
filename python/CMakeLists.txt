# The Python module: build/python/ringtwist/ (the package's __init__.py and the compiled
# extension _ringtwist), importable with PYTHONPATH=build/python. Debian: pybind11-dev,
# python3-numpy (scripts/setup.sh). The interpreter is Debian's /usr/bin/python3 (where
# python3-numpy is installed) unless Python3_EXECUTABLE is given.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the module")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
set(RINGTWIST_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

set(package_dir ${CMAKE_BINARY_DIR}/python/ringtwist)

# NO_EXTRAS: no LTO (the libraries are not LTO objects; it only slows the link).
pybind11_add_module(_ringtwist MODULE NO_EXTRAS ringtwist_module.cpp)
target_link_libraries(_ringtwist PRIVATE ringtwist::io ringtwist::studies ringtwist::verify
                      ringtwist::viz_vtk ringtwist::options)
set_target_properties(_ringtwist PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python part of the package, copied next to the extension at build time.
set(py_sources __init__.py _keywords.py)
set(copied)
foreach(f ${py_sources})
  add_custom_command(OUTPUT ${package_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/ringtwist/${f}
                             ${package_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ringtwist/${f})
  list(APPEND copied ${package_dir}/${f})
endforeach()
add_custom_target(ringtwist_python ALL DEPENDS ${copied} _ringtwist)
