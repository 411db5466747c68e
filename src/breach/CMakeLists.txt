# The module graph is declared here (the breach_module() calls below) and documented in docs/ARCHITECTURE.md.
# Each folder is one static library that links only the modules it is allowed to see, so a tool that needs assets
# and vertex formats (offline conditioning) links without GL or OSMesa. cmake/check_modules.cmake reads the same
# declarations (through the generated module_graph.cmake) and fails the configure on includes that the link graph
# alone would let through: every module shares the include dir ${CMAKE_SOURCE_DIR}/src, so they would compile.

# glad is generated code (scripts/gen-glad), so it is not a module: no project warnings, not scanned by the checker.
# EGL is a Linux backend here: the Windows build loads GL through WGL (context/wgl.cpp) and has no egl.c.
if(WIN32)
  add_library(breach_glad STATIC gl/glad/src/gl.c)
else()
  add_library(breach_glad STATIC gl/glad/src/gl.c gl/glad/src/egl.c)
endif()
target_include_directories(breach_glad SYSTEM PUBLIC gl/glad/include)
target_link_libraries(breach_glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(breach_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# breach_module(<name> [NO_GL] [DEPS <module>...] [LIBS <target>...] [PRIVATE_LIBS <target>...])
#   DEPS          other breach modules; public, because module headers include theirs. This is the module graph.
#   LIBS          third-party targets this module's headers expose to its users.
#   PRIVATE_LIBS  third-party targets only its .cpp files use.
#   NO_GL         promise checked below: nothing on the link line leads to glad, OSMesa, EGL or libGL.
# A module must be declared after its DEPS; that makes a cycle impossible to write.
function(breach_module name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "NO_GL" "" "DEPS;LIBS;PRIVATE_LIBS")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "breach_module(${name}): unexpected arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${name})
    message(FATAL_ERROR "breach_module(${name}): there is no folder src/breach/${name}")
  endif()
  set(dep_targets "")
  foreach(dep IN LISTS arg_DEPS)
    if(NOT TARGET breach_${dep})
      message(FATAL_ERROR "breach_module(${name}): declare module '${dep}' before the modules that depend on it")
    endif()
    list(APPEND dep_targets breach_${dep})
  endforeach()

  # CONFIGURE_DEPENDS: a .cpp added to the folder joins its module at the next build, without a manual re-configure.
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/gl/glad/")
  if(BREACH_EXCLUDED_SOURCES)
    list(FILTER sources EXCLUDE REGEX "${BREACH_EXCLUDED_SOURCES}")
  endif()
  add_library(breach_${name} STATIC ${sources})
  target_include_directories(breach_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/glsl)
  target_compile_options(breach_${name} PRIVATE ${BREACH_WARNINGS})
  target_link_libraries(breach_${name} PUBLIC ${dep_targets} ${arg_LIBS} PRIVATE ${arg_PRIVATE_LIBS})

  set_property(GLOBAL APPEND PROPERTY BREACH_MODULES ${name})
  set_property(GLOBAL PROPERTY BREACH_MODULE_DEPS_${name} ${arg_DEPS})
  if(arg_NO_GL)
    set_property(GLOBAL APPEND PROPERTY BREACH_MODULES_NO_GL ${name})
  endif()
endfunction()

# Sources of another system's backends: OSMesa and EGL are Linux's (the Windows build makes its context with WGL,
# context/wgl.cpp, which builds everywhere: elsewhere it reports that opengl32.dll is missing).
if(WIN32)
  set(BREACH_EXCLUDED_SOURCES "/context/(osmesa|egl)[.]cpp$")
  set(BREACH_OS_LIBS user32 gdi32)
  set(BREACH_OSMESA_TARGET "")
else()
  set(BREACH_EXCLUDED_SOURCES "")
  set(BREACH_OS_LIBS ${CMAKE_DL_LIBS})
  set(BREACH_OSMESA_TARGET PkgConfig::OSMESA)
endif()

# The graph, lowest layer first. Changing a DEPS list changes what the checker allows: say why in
# docs/ARCHITECTURE.md.
breach_module(platform NO_GL LIBS Threads::Threads PRIVATE_LIBS ${BREACH_OS_LIBS})
breach_module(gl LIBS breach_glad)
breach_module(context DEPS gl platform PRIVATE_LIBS ${BREACH_OSMESA_TARGET})
breach_module(image NO_GL PRIVATE_LIBS PkgConfig::STB)
breach_module(scene NO_GL LIBS glm::glm)
# Mip chains are the same bytes on every machine (scene/texture_mips.cpp): no a * b + c fused into an FMA where the
# target has one (MSVC's default /fp:precise does not fuse).
set_source_files_properties(scene/texture_mips.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")
breach_module(vertex NO_GL DEPS scene)
# package: the .breach runtime package (docs/package.md). Below assets, because loadScene (assets/scene_source.h) opens
# packages; it needs only the plain-data scene and platform's file reads and atomic writes.
# strictjson: the SAX pass and message quoting every parser of user JSON shares (lights files, package JSON).
breach_module(strictjson NO_GL LIBS nlohmann_json::nlohmann_json)
breach_module(package NO_GL DEPS scene vertex platform strictjson
  PRIVATE_LIBS nlohmann_json::nlohmann_json ${BREACH_MESHOPTIMIZER_TARGET})
target_compile_definitions(breach_package PRIVATE BREACH_HAVE_MESHOPTIMIZER=${BREACH_HAVE_MESHOPTIMIZER})
breach_module(assets NO_GL DEPS scene platform package strictjson image
  PRIVATE_LIBS TinyGLTF::TinyGLTF ${BREACH_MESHOPTIMIZER_TARGET} PkgConfig::STB nlohmann_json::nlohmann_json
               ${BREACH_DRACO_TARGET} ${BREACH_WEBP_TARGET})
# Optional decoders (cmake/optional_decoders.cmake): 0 compiles the refusal in their place.
target_compile_definitions(breach_assets PRIVATE BREACH_HAVE_DRACO=${BREACH_HAVE_DRACO} BREACH_HAVE_WEBP=${BREACH_HAVE_WEBP})
# EXT_meshopt_compression is decoded with meshoptimizer where the build has it (assets/meshopt_decode.cpp).
target_compile_definitions(breach_assets PRIVATE BREACH_HAVE_MESHOPTIMIZER=${BREACH_HAVE_MESHOPTIMIZER})
breach_module(profile DEPS gl PRIVATE_LIBS nlohmann_json::nlohmann_json)
breach_module(resources DEPS gl scene vertex platform)
breach_module(render DEPS resources profile image gl scene platform)

# Shaders come from the embedded copy below unless $BREACH_GLSL_DIR is set in the environment; the source folder's
# path stays defined for the module that loads shaders, as it was on the old single library.
target_compile_definitions(breach_gl PRIVATE BREACH_GLSL_DIR="${BREACH_GLSL_DIR}")

# Shaders embedded into breach_gl (cmake/embed_glsl.cmake), regenerated whenever a file under glsl/ changes.
file(GLOB_RECURSE BREACH_GLSL_FILES CONFIGURE_DEPENDS ${BREACH_GLSL_DIR}/*)
set(BREACH_EMBEDDED_GLSL ${CMAKE_CURRENT_BINARY_DIR}/embedded_glsl.cpp)
add_custom_command(OUTPUT ${BREACH_EMBEDDED_GLSL}
  COMMAND ${CMAKE_COMMAND} -DGLSL_DIR=${BREACH_GLSL_DIR} -DOUT=${BREACH_EMBEDDED_GLSL} -P ${CMAKE_SOURCE_DIR}/cmake/embed_glsl.cmake
  DEPENDS ${BREACH_GLSL_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_glsl.cmake
  COMMENT "Embedding glsl/")
target_sources(breach_gl PRIVATE ${BREACH_EMBEDDED_GLSL})

# `breach` stays the one name consumers link (headless, tools, bench, tests, fuzz). nlohmann_json and Threads were
# public on the old single library and bench/tests include <nlohmann/json.hpp> through it, so they stay here.
get_property(BREACH_MODULES GLOBAL PROPERTY BREACH_MODULES)
list(TRANSFORM BREACH_MODULES PREPEND breach_ OUTPUT_VARIABLE BREACH_MODULE_TARGETS)
add_library(breach INTERFACE)
target_link_libraries(breach INTERFACE ${BREACH_MODULE_TARGETS} nlohmann_json::nlohmann_json Threads::Threads)

# The graph as data, for cmake/check_modules.cmake here and in CTest (tests/CMakeLists.txt). file(CONFIGURE) leaves
# the file untouched when the graph did not change.
set(graph_text "# Generated from the breach_module() calls in src/breach/CMakeLists.txt; do not edit.\n")
string(APPEND graph_text "set(BREACH_MODULES \"${BREACH_MODULES}\")\n")
foreach(module IN LISTS BREACH_MODULES)
  get_property(deps GLOBAL PROPERTY BREACH_MODULE_DEPS_${module})
  string(APPEND graph_text "set(BREACH_MODULE_DEPS_${module} \"${deps}\")\n")
endforeach()
set(BREACH_MODULE_GRAPH_FILE ${CMAKE_CURRENT_BINARY_DIR}/module_graph.cmake)
file(CONFIGURE OUTPUT ${BREACH_MODULE_GRAPH_FILE} CONTENT "${graph_text}" @ONLY)

# Includes: a function scope keeps the checker's variables out of this directory.
function(breach_check_module_includes)
  set(SOURCE_DIR ${CMAKE_SOURCE_DIR})
  set(GRAPH_FILE ${BREACH_MODULE_GRAPH_FILE})
  include(${CMAKE_SOURCE_DIR}/cmake/check_modules.cmake)
endfunction()
breach_check_module_includes()

# Links: NO_GL modules must not reach glad, OSMesa, EGL or libGL through any transitive link dependency. Walks
# LINK_LIBRARIES and INTERFACE_LINK_LIBRARIES ($<LINK_ONLY:x> is how a static library's PRIVATE deps travel).
function(breach_check_no_gl)
  get_property(no_gl_modules GLOBAL PROPERTY BREACH_MODULES_NO_GL)
  set(gl_targets breach_glad)
  foreach(module IN LISTS BREACH_MODULES)
    if(NOT module IN_LIST no_gl_modules)
      list(APPEND gl_targets breach_${module})
    endif()
  endforeach()
  foreach(module IN LISTS no_gl_modules)
    set(queue breach_${module})
    set(seen "")
    while(queue)
      list(POP_FRONT queue item)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" item "${item}")
      if(item IN_LIST seen)
        continue()
      endif()
      list(APPEND seen "${item}")
      if(item IN_LIST gl_targets OR item MATCHES "OSMesa|OSMESA|EGL|OpenGL|GLX|glad|(^|/)libGL[.]")
        message(FATAL_ERROR "breach_${module} is declared NO_GL but its link dependencies reach ${item}")
      endif()
      if(TARGET "${item}")
        get_target_property(imported "${item}" IMPORTED)
        set(props INTERFACE_LINK_LIBRARIES)
        if(NOT imported)
          list(APPEND props LINK_LIBRARIES)
        endif()
        foreach(prop IN LISTS props)
          get_target_property(libs "${item}" ${prop})
          if(libs)
            list(APPEND queue ${libs})
          endif()
        endforeach()
      endif()
    endwhile()
  endforeach()
endfunction()
breach_check_no_gl()

# For tests/CMakeLists.txt (the checker's CTests) and tests/fuzz (instruments every module).
set(BREACH_MODULE_TARGETS ${BREACH_MODULE_TARGETS} PARENT_SCOPE)
set(BREACH_MODULE_GRAPH_FILE ${BREACH_MODULE_GRAPH_FILE} PARENT_SCOPE)
