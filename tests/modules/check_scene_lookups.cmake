# CTest scenes.one_lookup: the shared scenes (../shared/scenes) are named in one place per language of the tests,
# so that scripts/lone-pass finds every test that reads them (each lookup prints "[shared-scene] <path>") and
# BREACH_SCENES_DIR reaches them all: tests/common/shared_scenes.h (C++), shared_scene() in
# tests/viewer/test_viewer.py, and tests/windows (the CMake default that golden.cmake resolves). Any other file of
# tests/ that spells the folder out fails here, named with its line.
# Input: SOURCE_DIR.
cmake_policy(VERSION 3.25)
file(GLOB_RECURSE files RELATIVE "${SOURCE_DIR}" "${SOURCE_DIR}/tests/*.cpp" "${SOURCE_DIR}/tests/*.h"
     "${SOURCE_DIR}/tests/*.py" "${SOURCE_DIR}/tests/*.cmake" "${SOURCE_DIR}/tests/*CMakeLists.txt")
list(FILTER files EXCLUDE REGEX "/node_modules/") # tests/reference's npm packages (git-ignored)
set(allowed tests/common/shared_scenes.h tests/viewer/test_viewer.py tests/windows/CMakeLists.txt
            tests/modules/check_scene_lookups.cmake)
set(bad "")
foreach(f IN LISTS files)
  if(f IN_LIST allowed)
    continue()
  endif()
  file(STRINGS "${SOURCE_DIR}/${f}" lines REGEX "\\.\\./shared/scenes/|\"shared\", *\"scenes\"")
  foreach(l IN LISTS lines)
    string(APPEND bad "\n  ${f}: ${l}")
  endforeach()
endforeach()
list(LENGTH files n)
if(bad)
  message(FATAL_ERROR "these lines name ../shared/scenes outside the one lookup (tests/common/shared_scenes.h):${bad}")
endif()
message("scenes.one_lookup: ${n} test files, the shared scenes named only in the lookups")
