# libFuzzer targets for the glTF importer and the scene-lights parser (clang only). The library code needs coverage
# instrumentation too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BREACH_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
set(BREACH_FUZZ_INSTRUMENT -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)

# The parsing the importer guards happens in tinygltf (JSON through nlohmann::json, base64, GLB) and stb_image,
# which Debian ships as shared libraries: uninstrumented, unsanitised, invisible to libFuzzer. In this build they are
# compiled from the same packages' headers (thirdparty_impl.cpp) with the fuzzer's flags, and that static library
# replaces TinyGLTF::TinyGLTF and PkgConfig::STB in every module's link dependencies below, so the modules and the
# fuzz targets link it and neither libtinygltf.so nor libstb.so (checked after each link). Only this build changes:
# src/breach/CMakeLists.txt keeps its declarations.
add_library(breach_fuzz_thirdparty STATIC thirdparty_impl.cpp)
target_compile_options(breach_fuzz_thirdparty PRIVATE ${BREACH_FUZZ_INSTRUMENT} -w) # third-party code: no warnings
target_link_libraries(breach_fuzz_thirdparty PRIVATE nlohmann_json::nlohmann_json)
# What PkgConfig::STB gave the modules at compile time: <stb_image.h> from /usr/include/stb (src/breach/image).
target_include_directories(breach_fuzz_thirdparty SYSTEM INTERFACE ${STB_INCLUDE_DIRS})

# breach is an interface over one static library per module (src/breach/CMakeLists.txt): instrument each, and swap
# the shared third-party libraries for the instrumented copy in its LINK_LIBRARIES (what it is built and linked
# with) and INTERFACE_LINK_LIBRARIES (where a static library's private dependencies travel as $<LINK_ONLY:...>).
set(replaced "")
foreach(module IN LISTS BREACH_MODULE_TARGETS)
  target_compile_options(${module} PRIVATE ${BREACH_FUZZ_INSTRUMENT})
  foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libs ${module} ${prop})
    if(libs)
      set(before "${libs}")
      list(TRANSFORM libs REPLACE "^(TinyGLTF::TinyGLTF|PkgConfig::STB)$" "breach_fuzz_thirdparty")
      list(TRANSFORM libs REPLACE "^\\$<LINK_ONLY:(TinyGLTF::TinyGLTF|PkgConfig::STB)>$" "$<LINK_ONLY:breach_fuzz_thirdparty>")
      list(REMOVE_DUPLICATES libs)
      if(NOT libs STREQUAL before)
        set_property(TARGET ${module} PROPERTY ${prop} "${libs}")
        list(APPEND replaced ${module})
      endif()
      # Anything else naming the shared libraries (a full path, -ltinygltf) would bring the .so back: refuse it.
      if(libs MATCHES "TinyGLTF|tinygltf|PkgConfig::STB|(^|[;/])(lib)?stb([.]|;|$)|-lstb")
        message(FATAL_ERROR "fuzz build: ${module} ${prop} still names the shared tinygltf/stb: ${libs}")
      endif()
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES replaced)
if(NOT "breach_assets" IN_LIST replaced)
  message(FATAL_ERROR "fuzz build: breach_assets no longer links TinyGLTF::TinyGLTF; update tests/fuzz/CMakeLists.txt")
endif()
message(STATUS "fuzz build: instrumented tinygltf/stb replace the Debian .so in: ${replaced}")

# fuzz_lights_json: the scene-lights parser (docs/lights.md), nlohmann::json compiled into the target itself.
foreach(target fuzz_gltf_text fuzz_glb fuzz_lights_json)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  # The importers only (assets and what it depends on), not `breach`: the fuzz build then compiles no GL module.
  target_link_libraries(${target} PRIVATE breach_assets)
  # The proof, at every link: the binary must not load the Debian libraries, and must define tinygltf itself.
  add_custom_command(TARGET ${target} POST_BUILD VERBATIM
    COMMAND sh -c "if ldd \"$1\" | grep -E 'lib(tinygltf|stb)[.]so'; then echo \"$1 loads the shared tinygltf/stb\" >&2; exit 1; fi; \
nm -C \"$1\" | grep -q ' T tinygltf::TinyGLTF::LoadASCIIFromString' || { echo \"$1 lacks tinygltf\" >&2; exit 1; }" sh $<TARGET_FILE:${target}>)
endforeach()

# fuzz_package: the .breach package loader (docs/package.md), which is instrumented above like every module; seeds:
# tests/corpus/package/ (a valid small package and the damaged ones). It links the package module only, so it holds
# no tinygltf: the proof at link is that it loads no Debian tinygltf/stb either.
add_executable(fuzz_package fuzz_package.cpp)
target_compile_options(fuzz_package PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(fuzz_package PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_package PRIVATE breach_package)
add_custom_command(TARGET fuzz_package POST_BUILD VERBATIM
  COMMAND sh -c "if ldd \"$1\" | grep -E 'lib(tinygltf|stb|OSMesa|EGL|GL)[.]so'; then echo \"$1 loads a shared library it must not\" >&2; exit 1; fi" sh $<TARGET_FILE:fuzz_package>)

# fuzz_meshopt: one EXT_meshopt_compression stream decode (assets/meshopt_decode.cpp: the layout rules, then
# meshoptimizer's decoders and filters). Debian's libmeshoptimizer is not instrumented, so libFuzzer's coverage stops
# at its entry points; ASan still sees every read and write of the stream and output buffers, which the target
# allocates to their exact sizes. Seeds: tests/fuzz/seeds-meshopt (tests/corpus/meshopt/make_meshopt_corpus.cpp).
add_executable(fuzz_meshopt fuzz_meshopt.cpp)
target_compile_options(fuzz_meshopt PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(fuzz_meshopt PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_meshopt PRIVATE breach_assets)

# fuzz_draco, fuzz_webp: the optional decoders (cmake/optional_decoders.cmake), built where their library is.
# fuzz_draco drives the draco primitive decode directly with accessors made to match the stream; fuzz_webp an image
# through the whole importer. libdraco and libwebp stay Debian's shared libraries (uninstrumented: see each file).
set(optional_fuzzers "")
if(BREACH_HAVE_DRACO)
  list(APPEND optional_fuzzers fuzz_draco)
endif()
if(BREACH_HAVE_WEBP)
  list(APPEND optional_fuzzers fuzz_webp)
endif()
foreach(target IN LISTS optional_fuzzers)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE breach_assets)
  add_custom_command(TARGET ${target} POST_BUILD VERBATIM
    COMMAND sh -c "if ldd \"$1\" | grep -E 'lib(tinygltf|stb)[.]so'; then echo \"$1 loads the shared tinygltf/stb\" >&2; exit 1; fi" sh $<TARGET_FILE:${target}>)
endforeach()
if(BREACH_HAVE_DRACO)
  target_link_libraries(fuzz_draco PRIVATE ${BREACH_DRACO_TARGET}) # it decodes once itself, to describe the stream
  # The importer's own include: its detail headers name tinygltf's types (the instrumented copy's headers).
  target_link_libraries(fuzz_draco PRIVATE breach_fuzz_thirdparty)
endif()

# Every fuzz target this configuration has (the optional decoders' where their library was found): what the fuzz
# build preset builds and tests/fuzz/run-fuzzers runs.
add_custom_target(fuzzers DEPENDS fuzz_gltf_text fuzz_glb fuzz_lights_json fuzz_package fuzz_meshopt ${optional_fuzzers})
