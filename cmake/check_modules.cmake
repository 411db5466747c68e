# Checks that code under src/breach includes only what the module graph allows:
#   - src/breach/<m>/... may include "breach/<o>/..." only when <o> is <m> or one of <m>'s transitive dependencies;
#   - "breach/<o>/detail/..." is private to <o>: no other module includes it;
#   - every folder under src/breach is a declared module;
#   - operating-system headers (POSIX: <unistd.h>, <fcntl.h>, <dlfcn.h>, <sys/...> ...; <windows.h>) are included
#     only under src/breach/platform/: the library, the programs (src/) and the bench (bench/) are portable C++ and
#     ask platform/ for what the system must do. (Tests may use POSIX to build their fixtures, e.g. mkfifo.)
# The link graph cannot catch these: every module shares the include dir src/, so a wrong-way include compiles.
# Files outside src/breach (tests, tools, bench) may include anything. gl/glad (generated) is not scanned.
#
# Inputs: SOURCE_DIR (the repository root) and GRAPH_FILE, the module_graph.cmake that configure writes from the
# breach_module() calls in src/breach/CMakeLists.txt (<build>/src/breach/module_graph.cmake); the graph is
# declared only there. Script mode:
#   cmake -DSOURCE_DIR=<repo> -DGRAPH_FILE=<build>/src/breach/module_graph.cmake -P cmake/check_modules.cmake
# src/breach/CMakeLists.txt include()s this file from inside a function, with both variables set.
# Every violation is listed ("<file>:<line>: ..."), then message(FATAL_ERROR) fails the script or the configure.

cmake_policy(VERSION 3.25) # script mode starts with no policies set (IN_LIST needs CMP0057)

# The number of the first line of content ("\n" + the file) that is `line`: the newlines up to and including the one
# that starts it ("?" when it is not found).
function(_breach_line_number content line out)
  string(FIND "${content}" "\n${line}" pos)
  set(n "?")
  if(pos GREATER_EQUAL 0)
    math(EXPR len "${pos} + 1")
    string(SUBSTRING "${content}" 0 ${len} before)
    string(REGEX REPLACE "[^\n]" "" before "${before}")
    string(LENGTH "${before}" n)
  endif()
  set(${out} "${n}" PARENT_SCOPE)
endfunction()

function(_breach_check_modules source_dir graph_file)
  if(NOT source_dir OR NOT IS_DIRECTORY "${source_dir}/src/breach")
    message(FATAL_ERROR "check_modules: SOURCE_DIR='${source_dir}' has no src/breach folder")
  endif()
  if(NOT graph_file OR NOT EXISTS "${graph_file}")
    message(FATAL_ERROR "check_modules: GRAPH_FILE='${graph_file}' does not exist; pass "
                        "-DGRAPH_FILE=<build>/src/breach/module_graph.cmake (configure writes it)")
  endif()
  include("${graph_file}")
  if(NOT BREACH_MODULES)
    message(FATAL_ERROR "check_modules: ${graph_file} declares no modules")
  endif()

  set(violations "") # a list: no message may contain ';'

  # Transitive dependencies by fixed point; a module that reaches itself is a cycle.
  foreach(m IN LISTS BREACH_MODULES)
    foreach(d IN LISTS BREACH_MODULE_DEPS_${m})
      if(NOT d IN_LIST BREACH_MODULES)
        list(APPEND violations "module graph: '${m}' depends on '${d}', which is not a declared module")
      endif()
    endforeach()
    set(reach ${BREACH_MODULE_DEPS_${m}})
    set(grown TRUE)
    while(grown)
      set(grown FALSE)
      foreach(d IN LISTS reach)
        foreach(dd IN LISTS BREACH_MODULE_DEPS_${d})
          if(NOT dd IN_LIST reach)
            list(APPEND reach ${dd})
            set(grown TRUE)
          endif()
        endforeach()
      endforeach()
    endwhile()
    if(m IN_LIST reach)
      string(REPLACE ";" ", " through "${reach}")
      list(APPEND violations "module graph: '${m}' depends on itself (a cycle through ${through})")
    endif()
    set(reach_${m} ${reach})
  endforeach()

  file(GLOB_RECURSE files LIST_DIRECTORIES FALSE RELATIVE "${source_dir}"
       "${source_dir}/src/breach/*.h" "${source_dir}/src/breach/*.hpp" "${source_dir}/src/breach/*.cpp")
  list(FILTER files EXCLUDE REGEX "^src/breach/gl/glad/")
  list(SORT files)
  set(checked 0)
  foreach(file IN LISTS files)
    if(NOT file MATCHES "^src/breach/([^/]+)/")
      list(APPEND violations "${file}: not inside a module folder (src/breach/<module>/)")
      continue()
    endif()
    set(m "${CMAKE_MATCH_1}")
    if(NOT m IN_LIST BREACH_MODULES)
      list(APPEND violations
           "${file}: folder src/breach/${m} is not a module (declare it with breach_module() in src/breach/CMakeLists.txt)")
      continue()
    endif()
    # Only include lines are read; the file is read whole only to put a line number on a violation.
    file(STRINGS "${source_dir}/${file}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]breach/")
    set(content "")
    foreach(line IN LISTS lines)
      math(EXPR checked "${checked} + 1")
      if(NOT line MATCHES "[<\"]breach/([^\">]*)[\">]")
        continue()
      endif()
      set(inc "breach/${CMAKE_MATCH_1}")
      set(why "")
      if(NOT CMAKE_MATCH_1 MATCHES "^([^/]+)/(.*)$")
        set(why "is not inside a module")
      else()
        set(o "${CMAKE_MATCH_1}")
        set(rest "${CMAKE_MATCH_2}")
        if(NOT o STREQUAL m AND NOT o IN_LIST reach_${m})
          set(deps "${reach_${m}}")
          if(NOT deps)
            set(deps "none")
          endif()
          string(REPLACE ";" ", " deps "${deps}")
          if(o IN_LIST BREACH_MODULES)
            set(why "but '${o}' is not among the dependencies of '${m}' (transitively: ${deps})")
          else()
            set(why "but '${o}' is not a module")
          endif()
        elseif(NOT o STREQUAL m AND rest MATCHES "(^|/)detail/")
          set(why "but breach/${o}/detail/ is private to module '${o}'")
        endif()
      endif()
      if(why)
        if(content STREQUAL "")
          file(READ "${source_dir}/${file}" content)
          set(content "\n${content}")
        endif()
        _breach_line_number("${content}" "${line}" lineno)
        list(APPEND violations "${file}:${lineno}: module '${m}' includes \"${inc}\" ${why}")
      endif()
    endforeach()
  endforeach()

  # Operating-system headers outside platform/.
  file(GLOB_RECURSE os_files LIST_DIRECTORIES FALSE RELATIVE "${source_dir}"
       "${source_dir}/src/*.h" "${source_dir}/src/*.hpp" "${source_dir}/src/*.cpp" "${source_dir}/src/*.c"
       "${source_dir}/bench/*.h" "${source_dir}/bench/*.hpp" "${source_dir}/bench/*.cpp")
  list(FILTER os_files EXCLUDE REGEX "^src/breach/gl/glad/|^src/breach/platform/")
  list(SORT os_files)
  set(os_header_regex
      "^[ \t]*#[ \t]*include[ \t]*<((unistd|fcntl|dlfcn|link|dirent|pthread|poll|termios|pwd|grp|spawn|syslog|libgen|sched|semaphore|netdb|strings)\\.h|sys/[^>]*|arpa/[^>]*|netinet/[^>]*|windows\\.h|Windows\\.h|io\\.h|direct\\.h)>")
  foreach(file IN LISTS os_files)
    file(STRINGS "${source_dir}/${file}" hits REGEX "${os_header_regex}")
    if(NOT hits)
      continue()
    endif()
    file(READ "${source_dir}/${file}" content)
    set(content "\n${content}")
    foreach(line IN LISTS hits)
      string(REGEX MATCH "${os_header_regex}" _ "${line}")
      set(header "${CMAKE_MATCH_1}")
      _breach_line_number("${content}" "${line}" lineno)
      list(APPEND violations "${file}:${lineno}: includes <${header}>, an operating-system header: "
                             "only src/breach/platform/ may (ask it for what you need)")
    endforeach()
  endforeach()

  list(LENGTH files nfiles)
  list(LENGTH os_files nos)
  if(violations)
    list(LENGTH violations n)
    string(REPLACE ";" "\n  " text "${violations}")
    message(FATAL_ERROR "breach module graph: ${n} violation(s) (graph: src/breach/CMakeLists.txt, "
                        "docs/ARCHITECTURE.md):\n  ${text}")
  endif()
  message(STATUS "breach module graph: ${nfiles} files, ${checked} breach/ includes, no violations; "
                 "${nos} files outside platform/ without operating-system headers")
endfunction()

_breach_check_modules("${SOURCE_DIR}" "${GRAPH_FILE}")
