find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: no GL context needed.
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(breach-unit-tests ${UNIT_SOURCES})
target_compile_options(breach-unit-tests PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-unit-tests PRIVATE breach GTest::gtest_main TinyGLTF::TinyGLTF)
target_compile_definitions(breach-unit-tests PRIVATE
  BREACH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BREACH_BINARY_DIR="${CMAKE_BINARY_DIR}")
gtest_discover_tests(breach-unit-tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# GL tests: headless on llvmpipe, once through OSMesa and once through EGL (each test in its own process).
file(GLOB GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp)
add_executable(breach-gl-tests ${GL_SOURCES})
target_compile_options(breach-gl-tests PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-gl-tests PRIVATE breach GTest::gtest_main)
target_compile_definitions(breach-gl-tests PRIVATE
  BREACH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" BREACH_BINARY_DIR="${CMAKE_BINARY_DIR}"
  BREACH_HEADLESS_EXE="$<TARGET_FILE:breach-headless>" BREACH_COMPARE_EXE="$<TARGET_FILE:breach-compare>")
add_dependencies(breach-gl-tests breach-headless breach-compare)
foreach(backend osmesa egl)
  gtest_discover_tests(breach-gl-tests TEST_SUFFIX .${backend} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "BREACH_TEST_BACKEND=${backend};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")
endforeach()
