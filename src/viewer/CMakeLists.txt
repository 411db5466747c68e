# breach-viewer: GLFW + Dear ImGui on the library's frame loop. The input/camera mapping is a GL-free library of
# its own so unit tests drive it without a window.
add_library(breach_viewer_input STATIC camera_control.cpp)
target_include_directories(breach_viewer_input PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(breach_viewer_input PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach_viewer_input PUBLIC breach_render)

if(BREACH_HAVE_VIEWER_DEPS)
  add_executable(breach-viewer main.cpp viewer_ui.cpp)
  target_compile_options(breach-viewer PRIVATE ${BREACH_WARNINGS})
  target_link_libraries(breach-viewer PRIVATE breach breach_viewer_input PkgConfig::GLFW PkgConfig::IMGUI)
endif()
