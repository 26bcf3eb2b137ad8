# Writes OUT (app/build_versions.hpp) from IN at build time, so that a run report names the
# commit the executable was built from (and whether the tree had changes), not the commit of
# the last CMake run. Rewrites the file only when its text changes (no needless rebuilds).
# Variables: IN, OUT, SOURCE_DIR, GIT, PROJECT_VERSION, RINGTWIST_LIBRARY_VERSIONS.
set(RINGTWIST_GIT_COMMIT "unknown")
if(GIT)
  execute_process(COMMAND ${GIT} rev-parse --short HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE _commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE _rc)
  if(_rc EQUAL 0)
    set(RINGTWIST_GIT_COMMIT "${_commit}")
    execute_process(COMMAND ${GIT} diff --quiet HEAD -- WORKING_DIRECTORY ${SOURCE_DIR}
                    RESULT_VARIABLE _dirty ERROR_QUIET)
    if(NOT _dirty EQUAL 0)
      string(APPEND RINGTWIST_GIT_COMMIT ", with uncommitted changes")
    endif()
  endif()
endif()
configure_file(${IN} ${OUT}.new @ONLY)
file(READ ${OUT}.new _new)
set(_old "")
if(EXISTS ${OUT})
  file(READ ${OUT} _old)
endif()
if(NOT _new STREQUAL _old)
  file(RENAME ${OUT}.new ${OUT})
else()
  file(REMOVE ${OUT}.new)
endif()
