# The Windows build's tests (preset `windows`, MinGW-w64), run under Wine by scripts/test-windows:
#   windows.unit           the unit tests as one breach-unit-tests.exe (one Wine process: starting Wine per test
#                          would cost more than the tests), less test_condition_geometry.cpp (meshoptimizer, which
#                          this build has not); the package tests that run breach-condition or build LOD chains skip.
#   windows.imports        the .exe files import system DLLs only (the MinGW runtime is linked in statically).
#   windows.rungs          every rung of the indirect renderer (mdic, mdi, baseinstance) draws the default's pixels.
#   windows.golden.<name>  breach-headless.exe on each golden scene (direct, the goldens' renderer, and indirect,
#                          the capability ladder on WGL), compared by breach-compare.exe with the GL goldens' bound.
# GoogleTest is built from the source Debian's libgtest-dev ships (/usr/src/googletest).
if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
  message(STATUS "Windows tests built but not registered: no Wine found (wine64; scripts/setup installs it)")
endif()
set(BREACH_GTEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest's source (Debian: libgtest-dev)")
if(NOT EXISTS ${BREACH_GTEST_SOURCE}/CMakeLists.txt)
  message(FATAL_ERROR "the Windows tests build GoogleTest from source: ${BREACH_GTEST_SOURCE} is missing (libgtest-dev)")
endif()
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
add_subdirectory(${BREACH_GTEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)

set(unit_dir ${CMAKE_SOURCE_DIR}/tests/unit)
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${unit_dir}/*.cpp)
list(FILTER UNIT_SOURCES EXCLUDE REGEX "/test_condition_geometry[.]cpp$")
add_executable(breach-unit-tests ${UNIT_SOURCES})
target_compile_options(breach-unit-tests PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-unit-tests PRIVATE breach breach_viewer_input gtest_main TinyGLTF::TinyGLTF)
target_compile_definitions(breach-unit-tests PRIVATE
  BREACH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BREACH_BINARY_DIR="${CMAKE_BINARY_DIR}")
# What the .exe files import (no Wine needed): system DLLs only.
add_test(NAME windows.imports
  COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
          "-DEXES=$<TARGET_FILE:breach-headless>;$<TARGET_FILE:breach-compare>;$<TARGET_FILE:breach-unit-tests>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_imports.cmake)
set_tests_properties(windows.imports PROPERTIES LABELS windows)

if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
  return()
endif()
add_test(NAME windows.unit COMMAND breach-unit-tests --gtest_brief=1)
set_tests_properties(windows.unit PROPERTIES LABELS windows TIMEOUT 600)

# The harness on the golden scenes (tests/windows/golden_scenes.txt), two renderers each.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/golden_scenes.txt golden_lines REGEX "^[^#]")
foreach(line IN LISTS golden_lines)
  string(REPLACE "|" ";" f "${line}")
  list(GET f 0 name)
  list(GET f 1 where)
  list(GET f 2 path)
  list(GET f 3 camera)
  list(GET f 4 lights)
  if(where STREQUAL "synthetic")
    set(scene "${path}")
  elseif(where STREQUAL "assimp")
    set(scene "/usr/share/assimp/models/glTF2/${path}")
  elseif(where STREQUAL "shared")
    set(scene "${CMAKE_SOURCE_DIR}/../shared/scenes/${path}")
  elseif(where STREQUAL "assets")
    set(scene "${CMAKE_SOURCE_DIR}/assets/scenes/${path}")
  else()
    message(FATAL_ERROR "golden_scenes.txt: ${name}: unknown place '${where}'")
  endif()
  if(lights STREQUAL "-")
    set(lights "")
  else()
    set(lights "${CMAKE_SOURCE_DIR}/assets/lights/${lights}")
  endif()
  foreach(renderer direct indirect)
    add_test(NAME windows.golden.${name}.${renderer}
      COMMAND ${CMAKE_COMMAND} -DWINE=${CMAKE_CROSSCOMPILING_EMULATOR} -DHEADLESS=$<TARGET_FILE:breach-headless>
              -DCOMPARE=$<TARGET_FILE:breach-compare> -DSCENE=${scene} -DCAMERA=${camera} -DLIGHTS=${lights}
              -DRENDERER=${renderer} -DGOLDEN=${CMAKE_SOURCE_DIR}/tests/golden/${name}.png
              -DOUT=${CMAKE_BINARY_DIR}/golden-out/${name}.${renderer}.png -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
    set_tests_properties(windows.golden.${name}.${renderer} PROPERTIES SKIP_RETURN_CODE 77 LABELS windows TIMEOUT 300)
  endforeach()
endforeach()

add_test(NAME windows.rungs
  COMMAND ${CMAKE_COMMAND} -DWINE=${CMAKE_CROSSCOMPILING_EMULATOR} -DHEADLESS=$<TARGET_FILE:breach-headless>
          -DCOMPARE=$<TARGET_FILE:breach-compare> -DOUT_DIR=${CMAKE_BINARY_DIR}/rungs-out
          -P ${CMAKE_CURRENT_SOURCE_DIR}/rungs.cmake)
set_tests_properties(windows.rungs PROPERTIES LABELS windows TIMEOUT 300)
