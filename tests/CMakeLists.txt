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
