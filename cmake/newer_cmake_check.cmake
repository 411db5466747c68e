# Configure-time guard (issue #29): the project's CMake files and `cmake -P` scripts must run on the CMake that
# cmake_minimum_required names (3.25, Debian 12's). A script runs only when its test does, so a command of a newer
# CMake there fails on a user's machine long after configure passed; this names the file and line at configure.
# The list holds the constructs of CMake 3.26 and later that a test script is likely to reach for; add to it when
# one is found.
set(_breach_newer_cmake
  "cmake_language\\(EXIT" "3.29: cmake_language(EXIT)"
  "cmake_pkg_config\\(" "3.31: cmake_pkg_config()"
  "cmake_file_api\\(" "3.27: cmake_file_api()"
  "\\$<LIST:" "3.27: $<LIST:...>"
  "\\$<QUOTE>" "3.30: $<QUOTE>"
  "\\$<COMPILE_ONLY:" "3.27: $<COMPILE_ONLY:...>"
  "\\$<BUILD_LOCAL_INTERFACE:" "3.26: $<BUILD_LOCAL_INTERFACE:...>"
  "\\$<TARGET_RUNTIME_DLL_PATHS:" "3.27: $<TARGET_RUNTIME_DLL_PATHS:...>"
  "\\$<TARGET_IMPORT_FILE" "3.27: $<TARGET_IMPORT_FILE...>"
  "file\\(ARCHIVE_[A-Z]+[^)]*COMPRESSION_LEVEL +[1-9][0-9]" "3.26: COMPRESSION_LEVEL above 9"
  "string\\(JSON [A-Z_]+ +[^ ]+ +STRING_ENCODE" "3.28: string(JSON ... STRING_ENCODE)")
file(GLOB_RECURSE _breach_cmake_files RELATIVE "${CMAKE_SOURCE_DIR}" CONFIGURE_DEPENDS
     "${CMAKE_SOURCE_DIR}/CMakeLists.txt" "${CMAKE_SOURCE_DIR}/cmake/*" "${CMAKE_SOURCE_DIR}/src/*CMakeLists.txt"
     "${CMAKE_SOURCE_DIR}/tests/*.cmake" "${CMAKE_SOURCE_DIR}/tests/*CMakeLists.txt"
     "${CMAKE_SOURCE_DIR}/bench/*CMakeLists.txt" "${CMAKE_SOURCE_DIR}/bench/*.cmake")
list(FILTER _breach_cmake_files EXCLUDE REGEX "^cmake/newer_cmake_check[.]cmake$")
# npm packages (tests/reference/node_modules, git-ignored) ship CMake files of their own: not the project's.
list(FILTER _breach_cmake_files EXCLUDE REGEX "/node_modules/")
set(_breach_found "")
foreach(f IN LISTS _breach_cmake_files)
  file(STRINGS "${CMAKE_SOURCE_DIR}/${f}" _lines)
  set(_n 0)
  foreach(line IN LISTS _lines)
    math(EXPR _n "${_n} + 1")
    if(line MATCHES "^[ \t]*#")
      continue()
    endif()
    set(_rules ${_breach_newer_cmake})
    while(_rules)
      list(POP_FRONT _rules _pattern _what)
      if(line MATCHES "${_pattern}")
        string(APPEND _breach_found "\n  ${f}:${_n}: ${_what} (this project needs CMake ${CMAKE_MINIMUM_REQUIRED_VERSION})")
      endif()
    endwhile()
  endforeach()
endforeach()
if(_breach_found)
  message(FATAL_ERROR "CMake constructs newer than cmake_minimum_required:${_breach_found}")
endif()
