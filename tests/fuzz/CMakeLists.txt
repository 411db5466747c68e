# libFuzzer targets for the glTF importer (clang only). The library code needs coverage instrumentation too.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BREACH_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
# breach is an interface over one static library per module (src/breach/CMakeLists.txt): instrument each.
foreach(module IN LISTS BREACH_MODULE_TARGETS)
  target_compile_options(${module} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
endforeach()
foreach(target fuzz_gltf_text fuzz_glb)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${target} PRIVATE breach)
endforeach()
