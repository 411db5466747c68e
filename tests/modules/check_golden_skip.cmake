# CTest windows.golden_skip_path: tests/windows/golden.cmake's skip on this machine's CMake (issue #29: it once used
# cmake_language(EXIT), which CMake 3.25 does not have, so every absent scene failed instead of skipping). Runs the
# script for a shared scene under an empty BREACH_SCENES_DIR and expects exit 0 with the line that the Windows
# tests' SKIP_REGULAR_EXPRESSION turns into a skip; then a present synthetic scene must get past the check.
# Inputs: SCRIPT (golden.cmake), WORK_DIR.
cmake_policy(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}/empty")
set(ENV{BREACH_SCENES_DIR} "${WORK_DIR}/empty")
execute_process(COMMAND ${CMAKE_COMMAND} -DSCENE=shared:dabrovic-sponza/sponza.gltf -DSHARED_DIR=/nonexistent
                        -DWINE=/bin/false -DHEADLESS=none -DCOMPARE=none -DCAMERA=auto -DRENDERER=direct
                        -DGOLDEN=none -DOUT=${WORK_DIR}/out.png -P ${SCRIPT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "skipped: [^\n]*/empty/dabrovic-sponza/sponza.gltf is not on this machine")
  message(FATAL_ERROR "golden.cmake did not skip an absent scene (exit ${rc}):\n${out}")
endif()
# A scene that is there goes on to run the harness (here /bin/false, so it must fail, naming the exit).
execute_process(COMMAND ${CMAKE_COMMAND} -DSCENE=synthetic:objects=1 -DWINE=/bin/false -DHEADLESS=none
                        -DCOMPARE=none -DCAMERA=auto -DRENDERER=direct -DGOLDEN=none -DOUT=${WORK_DIR}/out.png
                        -P ${SCRIPT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out2 ERROR_VARIABLE out2)
if(rc EQUAL 0 OR out2 MATCHES "skipped:")
  message(FATAL_ERROR "golden.cmake skipped or passed a scene that is there (exit ${rc}):\n${out2}")
endif()
message("windows.golden_skip_path: an absent scene skips on CMake ${CMAKE_VERSION}:\n${out}")
