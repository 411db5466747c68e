# CTest windows.rungs: under WGL (Wine, Mesa llvmpipe) every rung of the indirect renderer's ladder runs and draws
# the same pixels as the default rung: mdic through glMultiDrawElementsIndirectCountARB (the 4.6 name is not
# exported there: the context is 4.5), mdi, and baseinstance; and the report names the rung that ran.
# Inputs: WINE, HEADLESS, COMPARE, OUT_DIR.
cmake_policy(VERSION 3.25)
file(MAKE_DIRECTORY "${OUT_DIR}")
set(scene "synthetic:objects=600,meshes=6,seed=3")
foreach(path auto mdic mdi baseinstance)
  file(REMOVE "${OUT_DIR}/${path}.png" "${OUT_DIR}/${path}.json")
  execute_process(COMMAND "${WINE}" "${HEADLESS}" --scene "${scene}" --renderer indirect --path ${path} --size 320x240
                          --quiet --out "${OUT_DIR}/${path}.png" --report "${OUT_DIR}/${path}.json"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "--path ${path}: breach-headless.exe exited ${rc}:\n${out}${err}")
  endif()
  file(READ "${OUT_DIR}/${path}.json" report)
  string(JSON ran GET "${report}" run path)
  if(NOT path STREQUAL "auto" AND NOT ran STREQUAL path)
    message(FATAL_ERROR "--path ${path}: the report says the rung was '${ran}'")
  endif()
  message(STATUS "--path ${path}: ran ${ran}")
endforeach()
foreach(path mdic mdi baseinstance)
  execute_process(COMMAND "${WINE}" "${COMPARE}" "${OUT_DIR}/auto.png" "${OUT_DIR}/${path}.png" --pixel-bound 0:0
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${path} against auto: ${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "--path ${path} draws other pixels than the default rung")
  endif()
endforeach()
