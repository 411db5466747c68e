# CTest windows.golden.<scene>.<renderer>: breach-headless.exe renders one golden scene under Wine (WGL on Mesa's
# llvmpipe through Wine's GLX), then breach-compare.exe holds the frame to tests/golden/<scene>.png with the GL
# goldens' bound (RMSE <= 1.0, at most 2 pixels differing by more than 2 levels: tests/gl/test_golden.cpp).
# Prints "skipped: <file> is not on this machine ..." and returns when the scene's file is absent: the test's
# SKIP_REGULAR_EXPRESSION makes that CTest's skip (cmake -P has no exit code of its own choosing before 3.29).
# Inputs: WINE, HEADLESS, COMPARE, SCENE (a path, a synthetic: spec, or shared:<path under the shared scenes>),
# SHARED_DIR (the shared scenes; the environment's BREACH_SCENES_DIR wins: scripts/lone-pass), CAMERA, LIGHTS
# ("" for none), RENDERER, GOLDEN, OUT.
cmake_policy(VERSION 3.25)
if(SCENE MATCHES "^shared:(.*)$")
  message("[shared-scene] ${CMAKE_MATCH_1}")
  if(DEFINED ENV{BREACH_SCENES_DIR} AND NOT "$ENV{BREACH_SCENES_DIR}" STREQUAL "")
    set(SHARED_DIR "$ENV{BREACH_SCENES_DIR}")
  endif()
  set(SCENE "${SHARED_DIR}/${CMAKE_MATCH_1}")
endif()
if(NOT SCENE MATCHES "^synthetic:" AND NOT EXISTS "${SCENE}")
  message("skipped: ${SCENE} is not on this machine (../shared/scenes or assimp-testmodels)")
  return()
endif()
get_filename_component(out_dir "${OUT}" DIRECTORY)
file(MAKE_DIRECTORY "${out_dir}")
file(REMOVE "${OUT}")
set(lights_args "")
if(LIGHTS)
  set(lights_args --lights "${LIGHTS}")
endif()
execute_process(COMMAND "${WINE}" "${HEADLESS}" --scene "${SCENE}" --camera "${CAMERA}" ${lights_args} --size 320x240
                        --renderer "${RENDERER}" --quiet --out "${OUT}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS "${OUT}")
  message(FATAL_ERROR "breach-headless.exe exited ${rc}:\n${out}${err}")
endif()
execute_process(COMMAND "${WINE}" "${COMPARE}" "${GOLDEN}" "${OUT}" --max-rmse 1.0 --pixel-bound 2:2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the Windows frame is outside the golden's bound (breach-compare.exe exited ${rc})")
endif()
