# CTest modules.graph_rejects_violation: proves cmake/check_modules.cmake can fail, and fails for the right reason.
# Builds tiny trees under WORK_DIR and runs the checker on each with the real module graph (GRAPH_FILE):
# a clean tree must pass (so the failures below are not a broken setup), and each bad tree must fail with a
# message naming the file, the line and the include.
# Inputs: CHECKER (cmake/check_modules.cmake), GRAPH_FILE (<build>/src/breach/module_graph.cmake), WORK_DIR.
cmake_policy(VERSION 3.25)

set(failures "")

# write_tree(<dir> <relative path> <content> [<relative path> <content>]...)
function(write_tree dir)
  file(REMOVE_RECURSE "${dir}")
  file(MAKE_DIRECTORY "${dir}/src/breach")
  set(args ${ARGN})
  while(args)
    list(POP_FRONT args path content)
    file(WRITE "${dir}/${path}" "${content}")
  endwhile()
endfunction()

# expect(<name> <graph file> <PASS | regex the failure output must match>)
function(expect name graph want)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK_DIR}/${name} -DGRAPH_FILE=${graph} -P ${CHECKER}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(want STREQUAL "PASS")
    if(NOT rc EQUAL 0)
      set(failures "${failures}\n${name}: expected the checker to pass, it failed:\n${out}" PARENT_SCOPE)
      return()
    endif()
  elseif(rc EQUAL 0)
    set(failures "${failures}\n${name}: expected the checker to fail, it passed:\n${out}" PARENT_SCOPE)
    return()
  elseif(NOT out MATCHES "${want}")
    set(failures "${failures}\n${name}: the checker failed without the expected message /${want}/:\n${out}"
        PARENT_SCOPE)
    return()
  endif()
  message(STATUS "${name}: as expected")
endfunction()

# Allowed: own headers, own detail/, a transitive dependency (render -> resources -> vertex), anything from
# outside src/breach, and generated glad code, which is not scanned.
write_tree(${WORK_DIR}/clean
  src/breach/scene/a.h "#pragma once\n#include \"breach/scene/b.h\"\n"
  src/breach/render/r.cpp "#include \"breach/render/detail/x.h\"\n#include \"breach/vertex/vertex_format.h\"\n"
  src/breach/gl/glad/include/g.h "#include \"breach/render/r.h\"\n"
  tests/t.cpp "#include \"breach/assets/detail/gltf_guard.h\"\n")
expect(clean ${GRAPH_FILE} PASS)

# scene depends on nothing: including render is the violation (on line 3; line 2 is fine).
write_tree(${WORK_DIR}/graph
  src/breach/scene/x.cpp "// fake\n#include \"breach/scene/scene.h\"\n#include \"breach/render/y.h\"\n")
expect(graph ${GRAPH_FILE} "src/breach/scene/x\\.cpp:3: module 'scene' includes \"breach/render/y\\.h\"")

# vertex may include scene, but not scene's private detail/ headers.
write_tree(${WORK_DIR}/detail
  src/breach/vertex/v.cpp "  #  include <breach/scene/detail/q.h>\n")
expect(detail ${GRAPH_FILE}
  "src/breach/vertex/v\\.cpp:1: module 'vertex' includes \"breach/scene/detail/q\\.h\" but breach/scene/detail/ is private")

# A folder that no breach_module() declares would not be built, let alone checked.
write_tree(${WORK_DIR}/folder src/breach/extra/e.cpp "\n")
expect(folder ${GRAPH_FILE} "src/breach/extra is not a module")

# The graph itself: a cycle is rejected (the breach_module() order already forbids one; a hand-made graph does not).
write_tree(${WORK_DIR}/cycle)
file(WRITE ${WORK_DIR}/cycle/graph.cmake
  "set(BREACH_MODULES \"a;b\")\nset(BREACH_MODULE_DEPS_a \"b\")\nset(BREACH_MODULE_DEPS_b \"a\")\n")
expect(cycle ${WORK_DIR}/cycle/graph.cmake "'a' depends on itself")

# Operating-system headers belong to platform/ alone: in the library, a program or the bench they are a violation.
write_tree(${WORK_DIR}/os_clean
  src/breach/platform/p.cpp "#include <unistd.h>\n#include <sys/stat.h>\n"
  src/breach/scene/s.cpp "#include <cstdio>\n#include <filesystem>\n"
  tests/t.cpp "#include <sys/stat.h>\n")
expect(os_clean ${GRAPH_FILE} PASS)
write_tree(${WORK_DIR}/os_library src/breach/assets/a.cpp "#include <cstring>\n#include <sys/stat.h>\n")
expect(os_library ${GRAPH_FILE} "src/breach/assets/a\\.cpp:2: includes <sys/stat\\.h>, an operating-system header")
write_tree(${WORK_DIR}/os_program src/viewer/main.cpp "  #  include <unistd.h>\n")
expect(os_program ${GRAPH_FILE} "src/viewer/main\\.cpp:1: includes <unistd\\.h>")
write_tree(${WORK_DIR}/os_bench bench/b.cpp "\n#include <windows.h>\n")
expect(os_bench ${GRAPH_FILE} "bench/b\\.cpp:2: includes <windows\\.h>")

if(failures)
  message(FATAL_ERROR "check_modules.cmake misbehaved:${failures}")
endif()
