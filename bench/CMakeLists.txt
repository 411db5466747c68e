# breach-bench: the frame-loop benchmark (own statistics, no Google Benchmark), bench/plot, and a CTest smoke run.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(TBB REQUIRED) # oneTBB (libtbb-dev): breach-upload-bench measures it against the library's TaskPool
add_executable(breach-bench ${BENCH_SOURCES})
target_compile_options(breach-bench PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-bench PRIVATE breach)
target_compile_definitions(breach-bench PRIVATE BREACH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The commit goes into every row: bench_commit.h is rewritten at each build, touched only when HEAD moved.
set(BENCH_COMMIT_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/bench_commit.h)
add_custom_target(breach-bench-commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${BENCH_COMMIT_HEADER}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/commit.cmake
  BYPRODUCTS ${BENCH_COMMIT_HEADER}
  COMMENT "breach-bench: commit id")
add_dependencies(breach-bench breach-bench-commit)
target_include_directories(breach-bench PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(breach-bench PRIVATE BREACH_HAVE_COMMIT_HEADER=1)

# breach-load-bench: loadScene timed in-process, glTF against .breach package; bench/load-bench drives it and
# breach-headless (whole-process time, the report's startup). GL-free: it links what breach-condition links.
add_executable(breach-load-bench load/load_main.cpp)
target_compile_options(breach-load-bench PRIVATE ${BREACH_WARNINGS})
target_include_directories(breach-load-bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(breach-load-bench PRIVATE breach_assets breach_package breach_platform breach_vertex
  nlohmann_json::nlohmann_json)

# breach-upload-bench: the fully dynamic frame's CPU work alone (memcpy bandwidth, packTransforms) on the TaskPool and
# on oneTBB, into a persistently mapped buffer (bench/upload/upload_main.cpp; one file per table).
file(GLOB UPLOAD_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/upload/*.cpp)
add_executable(breach-upload-bench ${UPLOAD_BENCH_SOURCES})
target_compile_options(breach-upload-bench PRIVATE ${BREACH_WARNINGS})
target_include_directories(breach-upload-bench PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(breach-upload-bench PRIVATE breach TBB::tbb)

if(BREACH_TESTS)
  enable_testing() # the top level enables testing after add_subdirectory(bench): do it here too
  # Quick sweep at a tiny size: the columns, no error rows, GL calls flat in the object count, image error within
  # the stated bounds (bench/check_quick.py).
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME bench.quick
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_quick.py $<TARGET_FILE:breach-bench>
            ${CMAKE_CURRENT_BINARY_DIR}/quick-test)
  set_tests_properties(bench.quick PROPERTIES TIMEOUT 120 LABELS bench COST 900) # 25-35 s: started early
  # The load benchmark on two small scenes, one run each: it conditions, times both ways, reads every run's startup
  # section and finds the package's frame equal to the glTF's (bench/load-bench exits 1 otherwise).
  add_test(NAME bench.load_quick
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/load-bench --quick
            --headless $<TARGET_FILE:breach-headless> --condition $<TARGET_FILE:breach-condition>
            --compare $<TARGET_FILE:breach-compare> --load-bench $<TARGET_FILE:breach-load-bench>
            --out ${CMAKE_CURRENT_BINARY_DIR}/load-quick-test)
  set_tests_properties(bench.load_quick PROPERTIES TIMEOUT 120 LABELS bench)
endif()
