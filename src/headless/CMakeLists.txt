add_executable(breach-headless main.cpp)
target_compile_options(breach-headless PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach-headless PRIVATE breach)
