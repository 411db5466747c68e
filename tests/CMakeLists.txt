find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: no GL context needed.
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(breach-unit-tests ${UNIT_SOURCES})
target_compile_options(breach-unit-tests PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-unit-tests PRIVATE breach breach_viewer_input GTest::gtest_main TinyGLTF::TinyGLTF)
target_compile_definitions(breach-unit-tests PRIVATE
  BREACH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BREACH_BINARY_DIR="${CMAKE_BINARY_DIR}"
  BREACH_CONDITION_EXE="$<TARGET_FILE:breach-condition>")
add_dependencies(breach-unit-tests breach-condition)
# The optional decoders' tests (unit/test_gltf_draco.cpp, test_gltf_webp.cpp) encode their input with the same
# libraries; where a decoder is not compiled in they test its one-line refusal instead.
target_link_libraries(breach-unit-tests PRIVATE ${BREACH_DRACO_TARGET} ${BREACH_WEBP_TARGET})
target_compile_definitions(breach-unit-tests PRIVATE BREACH_HAVE_DRACO=${BREACH_HAVE_DRACO} BREACH_HAVE_WEBP=${BREACH_HAVE_WEBP})
# unit/test_gltf_meshopt.cpp makes its EXT_meshopt_compression streams with meshoptimizer's encoders.
target_link_libraries(breach-unit-tests PRIVATE ${BREACH_MESHOPTIMIZER_TARGET})
# The test programs' own files at -O1 with line tables only (-g1, which sanitizer reports need): they are mostly
# GoogleTest macros, whose optimised, fully debug-annotated build under the sanitizers was most of the test build
# (5m10 -> 3m38 with -O1 -> 2m38 with -g1 too, of CI's 15 minutes, measured on 2 cores); the code under test keeps
# the preset's flags (the asan preset: -O2 -g1), and the tests' CPU references (cull_exact, light_grid_reference)
# stay optimised enough.
set(BREACH_TEST_OPT $<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-O1 -g1>)
target_compile_options(breach-unit-tests PRIVATE ${BREACH_TEST_OPT})
gtest_discover_tests(breach-unit-tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# GL tests: headless on llvmpipe, once through OSMesa and once through EGL (each test in its own process).
file(GLOB GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
add_executable(breach-gl-tests ${GL_SOURCES})
target_compile_options(breach-gl-tests PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-gl-tests PRIVATE breach GTest::gtest_main)
target_compile_definitions(breach-gl-tests PRIVATE
  BREACH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BREACH_BINARY_DIR="${CMAKE_BINARY_DIR}"
  BREACH_HEADLESS_EXE="$<TARGET_FILE:breach-headless>" BREACH_COMPARE_EXE="$<TARGET_FILE:breach-compare>"
  BREACH_CONDITION_EXE="$<TARGET_FILE:breach-condition>")
add_dependencies(breach-gl-tests breach-headless breach-compare breach-condition)
# gl/test_compressed_render.cpp reads draco's quantization from the streams it compares (skips without draco).
target_link_libraries(breach-gl-tests PRIVATE ${BREACH_DRACO_TARGET})
target_compile_definitions(breach-gl-tests PRIVATE BREACH_HAVE_DRACO=${BREACH_HAVE_DRACO})
target_compile_options(breach-gl-tests PRIVATE ${BREACH_TEST_OPT})
foreach(backend osmesa egl)
  gtest_discover_tests(breach-gl-tests TEST_SUFFIX .${backend} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "BREACH_TEST_BACKEND=${backend};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endforeach()

# Module graph (src/breach/CMakeLists.txt, cmake/check_modules.cmake). Configure runs the include check already;
# modules.graph repeats it on the tree as it is at test time (an edited include does not re-run configure), and
# modules.graph_rejects_violation shows the check can fail, on bad trees it writes into the build dir.
add_test(NAME modules.graph
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DGRAPH_FILE=${BREACH_MODULE_GRAPH_FILE}
          -P ${CMAKE_SOURCE_DIR}/cmake/check_modules.cmake)
add_test(NAME modules.graph_rejects_violation
  COMMAND ${CMAKE_COMMAND} -DCHECKER=${CMAKE_SOURCE_DIR}/cmake/check_modules.cmake
          -DGRAPH_FILE=${BREACH_MODULE_GRAPH_FILE} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/modules-violation
          -P ${CMAKE_CURRENT_SOURCE_DIR}/modules/check_rejects_violation.cmake)
set_tests_properties(modules.graph modules.graph_rejects_violation PROPERTIES LABELS modules)

# The shared scenes are looked up in one place (tests/common/shared_scenes.h; scripts/lone-pass relies on it), and
# the Windows golden script's skip works on the CMake the project builds with (issue #29).
add_test(NAME scenes.one_lookup
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/modules/check_scene_lookups.cmake)
add_test(NAME windows.golden_skip_path
  COMMAND ${CMAKE_COMMAND} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/windows/golden.cmake
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/golden-skip -P ${CMAKE_CURRENT_SOURCE_DIR}/modules/check_golden_skip.cmake)
# docs/ARCHITECTURE.md's binding tables hold every binding and unit of glsl/shared/constants.h, with its number.
add_test(NAME docs.bindings
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/modules/check_doc_bindings.cmake)
set_tests_properties(scenes.one_lookup windows.golden_skip_path docs.bindings PROPERTIES LABELS modules)

# The offline conditioning tool's link line, without GL: assets + vertex formats (and scene through them) only.
add_executable(breach-no-gl-probe modules/no_gl_probe.cpp)
target_compile_options(breach-no-gl-probe PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-no-gl-probe PRIVATE breach_assets breach_vertex)
add_test(NAME modules.no_gl_probe
  COMMAND breach-no-gl-probe /usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf)
add_test(NAME modules.no_gl_probe_links
  COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:breach-no-gl-probe> -DNM=${CMAKE_NM}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/modules/check_no_gl_link.cmake)
set_tests_properties(modules.no_gl_probe PROPERTIES SKIP_RETURN_CODE 77 LABELS modules
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
set_tests_properties(modules.no_gl_probe_links PROPERTIES LABELS modules)
# breach-condition (src/tools) is the offline conditioning tool itself: the same check on its binary.
add_test(NAME modules.condition_links
  COMMAND ${CMAKE_COMMAND} -DPROBE=$<TARGET_FILE:breach-condition> -DNM=${CMAKE_NM}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/modules/check_no_gl_link.cmake)
set_tests_properties(modules.condition_links PROPERTIES LABELS modules)

# libtinygltf.so ahead of libdraco.so in every binary that needs both (cmake/optional_decoders.cmake says why).
if(BREACH_HAVE_DRACO AND CMAKE_READELF)
  set(draco_exes $<TARGET_FILE:breach-headless> $<TARGET_FILE:breach-unit-tests> $<TARGET_FILE:breach-gl-tests>
                 $<TARGET_FILE:breach-condition> $<TARGET_FILE:breach-no-gl-probe>)
  foreach(t breach-viewer breach-bench)
    if(TARGET ${t})
      list(APPEND draco_exes $<TARGET_FILE:${t}>)
    endif()
  endforeach()
  add_test(NAME modules.tinygltf_before_draco
    COMMAND ${CMAKE_COMMAND} -DREADELF=${CMAKE_READELF} "-DEXES=${draco_exes}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/modules/check_tinygltf_first.cmake)
  set_tests_properties(modules.tinygltf_before_draco PROPERTIES LABELS modules)
endif()

# gltf-transform's draco and WebP outputs of BoxTextured drawn against the original (tests/reference/make-compressed
# --check): lossless WebP pixel for pixel, draco within its quantization. Skips, saying so, without the npm tools.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME reference.compressed
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/reference/make-compressed --build ${CMAKE_BINARY_DIR}
            --out ${CMAKE_CURRENT_BINARY_DIR}/compressed --check)
  set_tests_properties(reference.compressed PROPERTIES SKIP_RETURN_CODE 77 LABELS reference
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()

# The viewer in a real window under Xvfb (started by the test), against breach-headless (tests/viewer).
if(TARGET breach-viewer)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME viewer.xvfb
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/test_viewer.py $<TARGET_FILE:breach-viewer>
            $<TARGET_FILE:breach-headless> $<TARGET_FILE:breach-compare> ${CMAKE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR}/viewer-test $<TARGET_FILE:breach-condition>)
  # COST: the longest single test (30-35 s in the sanitized build); started first, so a fresh clone's ctest -j does
  # not end on it alone (it started last of 527 and ran by itself at the end).
  set_tests_properties(viewer.xvfb PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 LABELS viewer COST 1000
    ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endif()
