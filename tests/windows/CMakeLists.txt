# The Windows build's tests (preset `windows`, MinGW-w64), run under Wine by scripts/test-windows:
#   windows.unit           the unit tests as one breach-unit-tests.exe (one Wine process: starting Wine per test
#                          would cost more than the tests), less test_condition_geometry.cpp (meshoptimizer, which
#                          this build has not); the package tests that run breach-condition or build LOD chains skip.
#   windows.gl.a/.b        breach-gl-tests.exe in-process on WGL: the context, goldens, indirect == direct, shadows,
#                          shading, dynamic scenes, expand, culling accuracy, the light grid (windows.gl.rest, label
#                          windows-long, has the other suites and is not run by scripts/test-windows).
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
list(FILTER UNIT_SOURCES EXCLUDE REGEX "/test_gltf_meshopt(_corpus)?[.]cpp$") # EXT_meshopt_compression: meshoptimizer too
add_executable(breach-unit-tests ${UNIT_SOURCES})
target_compile_options(breach-unit-tests PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-unit-tests PRIVATE breach breach_viewer_input gtest_main TinyGLTF::TinyGLTF)
target_compile_definitions(breach-unit-tests PRIVATE
  BREACH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BREACH_BINARY_DIR="${CMAKE_BINARY_DIR}"
  BREACH_HAVE_DRACO=${BREACH_HAVE_DRACO} BREACH_HAVE_WEBP=${BREACH_HAVE_WEBP}) # 0 here: the refusals are tested
# What the .exe files import (no Wine needed): system DLLs only.
add_test(NAME windows.imports
  COMMAND ${CMAKE_COMMAND} -DOBJDUMP=${CMAKE_OBJDUMP}
          "-DEXES=$<TARGET_FILE:breach-headless>;$<TARGET_FILE:breach-compare>;$<TARGET_FILE:breach-unit-tests>;$<TARGET_FILE:breach-gl-tests>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_imports.cmake)
set_tests_properties(windows.imports PROPERTIES LABELS windows)

if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
  return()
endif()
# GL tests in-process on WGL (the same fixture: KHR_debug fails a test on any GL error): every file of tests/gl but
# those that drive the command line through POSIX (popen, wait status, mkfifo: found by what they include); the
# harness tests below cover the command line on Windows.
set(gl_dir ${CMAKE_SOURCE_DIR}/tests/gl)
file(GLOB GL_SOURCES CONFIGURE_DEPENDS ${gl_dir}/*.cpp)
set(gl_windows_sources "")
foreach(f IN LISTS GL_SOURCES)
  file(STRINGS ${f} posix REGEX "cli_run[.]h|sys/wait[.]h|BREACH_HEADLESS_EXE|BREACH_CONDITION_EXE|mkfifo")
  get_filename_component(n ${f} NAME)
  if(posix OR n STREQUAL "cli_run.cpp")
    list(APPEND gl_left_out ${n})
  else()
    list(APPEND gl_windows_sources ${f})
  endif()
endforeach()
string(REPLACE ";" ", " gl_left_out_text "${gl_left_out}")
message(STATUS "Windows GL tests leave out (command line through POSIX): ${gl_left_out_text}")
add_executable(breach-gl-tests ${gl_windows_sources})
target_compile_options(breach-gl-tests PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-gl-tests PRIVATE breach gtest_main)
target_compile_definitions(breach-gl-tests PRIVATE
  BREACH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BREACH_BINARY_DIR="${CMAKE_BINARY_DIR}")

add_test(NAME windows.unit COMMAND breach-unit-tests --gtest_brief=1)
set_tests_properties(windows.unit PROPERTIES LABELS windows TIMEOUT 600)
# Under Wine all of breach-gl-tests.exe takes 98 s on this 2-core machine (139 tests), too much of CI's 15 minutes
# beside the Linux run: scripts/test-windows runs two shards of the suites below (about 30 s each, in parallel)
# and leaves windows.gl.rest (label windows-long: the frame-architecture, vertex-fetch, direct-invariant, mesh-pool
# and claims suites, about 55 s) to `ctest --test-dir build/windows -L windows-long`.
set(gl_shard_a "Context.*:Scenes/Golden.*:Indirect.*:Scenes/IndirectScenes.*:Renderers/Shadows.*:Shading.*:TextureUpload.*:DepthPyramidTest.*")
set(gl_shard_b "Renderers/DynamicScene.*:ExpandCases.*:Scenes/ExpandScenes.*:CullAccuracy*:LightGridTest.*")
add_test(NAME windows.gl.a COMMAND breach-gl-tests --gtest_brief=1 --gtest_filter=${gl_shard_a})
add_test(NAME windows.gl.b COMMAND breach-gl-tests --gtest_brief=1 --gtest_filter=${gl_shard_b})
add_test(NAME windows.gl.rest COMMAND breach-gl-tests --gtest_brief=1 --gtest_filter=*-${gl_shard_a}:${gl_shard_b})
set_tests_properties(windows.gl.a windows.gl.b PROPERTIES LABELS windows TIMEOUT 600 ENVIRONMENT BREACH_TEST_BACKEND=wgl)
set_tests_properties(windows.gl.rest PROPERTIES LABELS windows-long TIMEOUT 600 ENVIRONMENT BREACH_TEST_BACKEND=wgl)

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
    set(scene "shared:${path}") # golden.cmake resolves it (BREACH_SCENES_DIR, or ../shared/scenes)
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
              -DRENDERER=${renderer} -DSHARED_DIR=${CMAKE_SOURCE_DIR}/../shared/scenes -DGOLDEN=${CMAKE_SOURCE_DIR}/tests/golden/${name}.png
              -DOUT=${CMAKE_BINARY_DIR}/golden-out/${name}.${renderer}.png -P ${CMAKE_CURRENT_SOURCE_DIR}/golden.cmake)
    set_tests_properties(windows.golden.${name}.${renderer} PROPERTIES LABELS windows TIMEOUT 300
      # A script run by `cmake -P` cannot choose its exit code before CMake 3.29 (cmake_language(EXIT)): golden.cmake
      # says "skipped: ..." and returns, and this turns that line into CTest's skip.
      SKIP_REGULAR_EXPRESSION "skipped: [^\n]* is not on this machine")
  endforeach()
endforeach()

add_test(NAME windows.rungs
  COMMAND ${CMAKE_COMMAND} -DWINE=${CMAKE_CROSSCOMPILING_EMULATOR} -DHEADLESS=$<TARGET_FILE:breach-headless>
          -DCOMPARE=$<TARGET_FILE:breach-compare> -DOUT_DIR=${CMAKE_BINARY_DIR}/rungs-out
          -P ${CMAKE_CURRENT_SOURCE_DIR}/rungs.cmake)
set_tests_properties(windows.rungs PROPERTIES LABELS windows TIMEOUT 300)
