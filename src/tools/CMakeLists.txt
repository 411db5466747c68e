add_executable(breach-compare compare_main.cpp)
target_compile_options(breach-compare PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-compare PRIVATE breach)
