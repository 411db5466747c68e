# CTest modules.no_gl_probe_links: breach-no-gl-probe (breach_assets + breach_vertex only) carries no GL.
# Configure already walks the NO_GL modules' link dependencies (src/breach/CMakeLists.txt); this looks at what
# actually got linked. ldd alone is not enough: glad is a static library that dlopen()s libGL at run time, so it
# shows up only as symbols, hence nm as well.
# Inputs: PROBE (the executable), NM (CMAKE_NM; may be empty, then only ldd runs).
cmake_policy(VERSION 3.25)

find_program(LDD ldd REQUIRED)
execute_process(COMMAND ${LDD} ${PROBE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd ${PROBE} failed:\n${out}")
endif()
if(out MATCHES "lib(OSMesa|EGL|GL|GLX|OpenGL|GLdispatch)[.][^\n]*")
  message(FATAL_ERROR "${PROBE} needs a GL library: ${CMAKE_MATCH_0}\n${out}")
endif()
message(STATUS "ldd: no libOSMesa, libEGL or libGL")

if(NM)
  execute_process(COMMAND ${NM} ${PROBE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} ${PROBE} failed:\n${err}")
  endif()
  if(out MATCHES "[ \n](glad[A-Za-z_]*|OSMesa[A-Za-z]*|egl[A-Z][A-Za-z]*)\n")
    message(FATAL_ERROR "${PROBE} contains GL loader or context code: symbol ${CMAKE_MATCH_1}")
  endif()
  message(STATUS "nm: no glad, OSMesa or EGL symbols")
endif()
