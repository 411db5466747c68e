# Optional decoders of compressed glTF content, compiled in when their library is found:
#   draco   (Debian libdraco-dev)  KHR_draco_mesh_compression   src/breach/assets/gltf_draco.cpp
#   libwebp (Debian libwebp-dev)   EXT_texture_webp             src/breach/assets/gltf_webp.cpp
# Without one, the importer refuses the extension with one line (a required one at extensionsRequired, a WebP image
# as an image it cannot decode), as it did before the decoder existed. The MinGW cross-build has neither: Debian ships
# both only as Linux libraries (no source), as with meshoptimizer (cmake/windows_deps.cmake). BREACH_WITH_DRACO=OFF
# and BREACH_WITH_WEBP=OFF build that configuration on Linux too, to test the refusals.
# Sets BREACH_HAVE_DRACO / BREACH_HAVE_WEBP (0 or 1) and BREACH_DRACO_TARGET / BREACH_WEBP_TARGET (or "").
option(BREACH_WITH_DRACO "Decode KHR_draco_mesh_compression when libdraco is found" ON)
option(BREACH_WITH_WEBP "Decode EXT_texture_webp when libwebp is found" ON)
set(BREACH_HAVE_DRACO 0)
set(BREACH_DRACO_TARGET "")
set(BREACH_HAVE_WEBP 0)
set(BREACH_WEBP_TARGET "")
if(NOT (WIN32 AND CMAKE_CROSSCOMPILING))
  if(BREACH_WITH_DRACO)
    find_package(draco CONFIG QUIET) # Debian's and vcpkg's draco both export draco::draco
    if(TARGET draco::draco)
      set(BREACH_HAVE_DRACO 1)
      set(BREACH_DRACO_TARGET draco::draco)
      # Debian's libdraco.so.7 exports a tinygltf of its own (its glTF transcoder's: 117 tinygltf:: symbols, another
      # version and layout). A binary that lists libdraco.so before libtinygltf.so binds TinyGLTF's functions to
      # draco's copy and crashes freeing memory across the two (measured: a bad-free in ~TinyGLTF under ASan, in a
      # test binary that linked draco itself). CMake orders a library's dependencies after it, so draco is made a
      # dependency of TinyGLTF::TinyGLTF and linking draco means linking TinyGLTF: draco then always comes after it
      # (tests/modules/check_tinygltf_first.cmake checks the binaries). The fuzz build links tinygltf into each
      # executable, whose own definitions win over any shared library's, and links draco itself.
      if(NOT BREACH_FUZZ)
        get_target_property(_breach_tinygltf TinyGLTF::TinyGLTF ALIASED_TARGET)
        if(NOT _breach_tinygltf)
          set(_breach_tinygltf TinyGLTF::TinyGLTF)
        endif()
        set_property(TARGET ${_breach_tinygltf} APPEND PROPERTY INTERFACE_LINK_LIBRARIES draco::draco)
        set(BREACH_DRACO_TARGET TinyGLTF::TinyGLTF)
      endif()
    endif()
  endif()
  if(BREACH_WITH_WEBP)
    if(WIN32)
      find_package(WebP CONFIG QUIET) # vcpkg's libwebp
      if(TARGET WebP::webp)
        set(BREACH_HAVE_WEBP 1)
        set(BREACH_WEBP_TARGET WebP::webp)
      endif()
    else()
      pkg_check_modules(WEBP QUIET IMPORTED_TARGET libwebp)
      if(WEBP_FOUND)
        set(BREACH_HAVE_WEBP 1)
        set(BREACH_WEBP_TARGET PkgConfig::WEBP)
      endif()
    endif()
  endif()
endif()
message(STATUS "glTF decoders: KHR_draco_mesh_compression ${BREACH_HAVE_DRACO}, EXT_texture_webp ${BREACH_HAVE_WEBP} "
               "(1: compiled in; 0: refused with one line; scripts/setup installs libdraco-dev and libwebp-dev)")
