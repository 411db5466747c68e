# Third-party code on Windows, under the target names find_package/pkg_check_modules give on Linux.
#
# The MinGW-w64 cross-build (preset `windows`, cmake/mingw-w64.cmake), from the same Debian packages as Linux:
#   GLM, nlohmann-json, stb and tinygltf's header are header-only there and staged here one by one (symbolic links
#   into <build>/windows-deps/include; stb's folder holds only stb), so the cross compiler never sees the Linux system
#   headers beside them. stb's and tinygltf's implementations, which Debian ships only as Linux shared libraries, are
#   compiled from those headers (cmake/windows/*_impl.cpp).
#   meshoptimizer: Debian ships only its Linux library (no source), so this build has no geometry conditioning
#   (package/condition_geometry: vertex-cache order, LOD chains): BREACH_HAVE_MESHOPTIMIZER is 0, the options that
#   need it are refused saying so, and breach-condition is not built.
# A native Windows build (MSVC or MinGW on Windows, with vcpkg and vcpkg.json: README "Windows"): vcpkg's packages
#   of the same libraries, meshoptimizer included. Written from vcpkg's documented package names; no native Windows
#   machine has built it yet (the cross-build is what CI builds and runs).
# OSMesa and EGL are Linux context backends; Windows makes its context with WGL (context/wgl.cpp).

# M_PI and friends: glibc defines them under g++'s default _GNU_SOURCE, MinGW's and MSVC's <cmath> only with this.
add_compile_definitions(_USE_MATH_DEFINES)

# breach_stage_headers(<folder> <item>...): symbolic links <folder>/<item> -> /usr/include/<item> for the items that
# exist there, so a cross compiler sees those headers and nothing else of the Linux /usr/include.
function(breach_stage_headers folder)
  file(MAKE_DIRECTORY ${folder})
  foreach(item IN LISTS ARGN)
    if(EXISTS /usr/include/${item} AND NOT EXISTS ${folder}/${item})
      file(CREATE_LINK /usr/include/${item} ${folder}/${item} SYMBOLIC)
    endif()
  endforeach()
endfunction()

if(CMAKE_CROSSCOMPILING)
  set(_stage ${CMAKE_BINARY_DIR}/windows-deps/include)
  foreach(item IN ITEMS glm nlohmann tiny_gltf.h stb/stb_image.h)
    if(NOT EXISTS /usr/include/${item})
      message(FATAL_ERROR "Windows build: /usr/include/${item} is missing (scripts/setup installs the Debian packages "
                          "libglm-dev, nlohmann-json3-dev, libtinygltf-dev, libstb-dev)")
    endif()
  endforeach()
  breach_stage_headers(${_stage} glm nlohmann tiny_gltf.h)
  set(_header_dirs ${_stage})
  set(_stb_dirs /usr/include/stb) # as Debian's pkg-config stb says
  add_library(breach_windows_headers INTERFACE)
  target_include_directories(breach_windows_headers SYSTEM INTERFACE ${_header_dirs})
  add_library(glm::glm ALIAS breach_windows_headers)
  add_library(nlohmann_json::nlohmann_json ALIAS breach_windows_headers)
  set(BREACH_HAVE_MESHOPTIMIZER 0)
  set(BREACH_MESHOPTIMIZER_TARGET "")
else()
  find_package(glm CONFIG REQUIRED)
  find_package(nlohmann_json CONFIG REQUIRED)
  find_package(meshoptimizer CONFIG REQUIRED)
  find_path(BREACH_TINYGLTF_INCLUDE tiny_gltf.h REQUIRED)
  find_path(BREACH_STB_INCLUDE stb_image.h REQUIRED)
  set(_header_dirs ${BREACH_TINYGLTF_INCLUDE})
  set(_stb_dirs ${BREACH_STB_INCLUDE})
  set(BREACH_HAVE_MESHOPTIMIZER 1)
  set(BREACH_MESHOPTIMIZER_TARGET meshoptimizer::meshoptimizer)
endif()

# stb and tinygltf, each with its implementation compiled once.
add_library(breach_windows_stb STATIC ${CMAKE_SOURCE_DIR}/cmake/windows/stb_impl.cpp)
target_include_directories(breach_windows_stb SYSTEM PUBLIC ${_stb_dirs})
add_library(PkgConfig::STB ALIAS breach_windows_stb)
add_library(breach_windows_tinygltf STATIC ${CMAKE_SOURCE_DIR}/cmake/windows/tinygltf_impl.cpp)
target_include_directories(breach_windows_tinygltf SYSTEM PUBLIC ${_header_dirs})
target_link_libraries(breach_windows_tinygltf PUBLIC breach_windows_stb nlohmann_json::nlohmann_json)
add_library(TinyGLTF::TinyGLTF ALIAS breach_windows_tinygltf)
