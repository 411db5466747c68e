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
  # GL debug output (a debug context, KHR_debug messages in the panel's log, exit 3 on GL errors) is on by default
  # in Debug and sanitizer builds and off otherwise; --gl-debug on|off overrides it (main.cpp).
  target_compile_definitions(breach-viewer PRIVATE
    $<$<CONFIG:Debug>:BREACH_VIEWER_DEBUG_BUILD=1> $<$<BOOL:${BREACH_SANITIZE}>:BREACH_VIEWER_SANITIZE_BUILD=1>)
endif()
