add_executable(breach-compare compare_main.cpp)
target_compile_options(breach-compare PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-compare PRIVATE breach)

# breach-condition: GL-free on purpose (assets, package, platform, scene and vertex only; never `breach`, which brings GL).
# tests/CMakeLists.txt (modules.condition_links) checks the linked binary with ldd and nm.
if(NOT BREACH_HAVE_MESHOPTIMIZER)
  message(STATUS "breach-condition not built: it orders and simplifies meshes with meshoptimizer, which this build "
                 "does not have")
  return()
endif()
add_executable(breach-condition condition_main.cpp)
target_compile_options(breach-condition PRIVATE ${BREACH_WARNINGS})
target_include_directories(breach-condition PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(breach-condition PRIVATE breach_assets breach_package breach_platform breach_vertex
  nlohmann_json::nlohmann_json)
