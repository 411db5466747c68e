# breach-viewer: GLFW + Dear ImGui on the library's frame loop. The input/camera mapping is a GL-free library of
# its own so unit tests drive it without a window.
add_library(breach_viewer_input STATIC camera_control.cpp)
target_include_directories(breach_viewer_input PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(breach_viewer_input PRIVATE ${BREACH_WARNINGS})
target_link_libraries(breach_viewer_input PUBLIC breach_render)

# The program: main.cpp, the app (viewer_app.cpp: start and end, viewer_frame.cpp: the frame loop) and its parts.
set(BREACH_VIEWER_SOURCES main.cpp viewer_app.cpp viewer_frame.cpp viewer_args.cpp viewer_ui.cpp scene_loader.cpp
  screenshot.cpp shader_watch.cpp stop_signal.cpp window_input.cpp)

if(BREACH_HAVE_VIEWER_DEPS)
  add_executable(breach-viewer ${BREACH_VIEWER_SOURCES})
  target_compile_options(breach-viewer PRIVATE ${BREACH_WARNINGS})
  target_link_libraries(breach-viewer PRIVATE breach breach_viewer_input ${BREACH_VIEWER_LIBS})
  # GL debug output (a debug context, KHR_debug messages in the panel's log, exit 3 on GL errors) is on by default
  # in Debug and sanitizer builds and off otherwise; --gl-debug on|off overrides it (viewer_args.cpp).
  target_compile_definitions(breach-viewer PRIVATE
    $<$<CONFIG:Debug>:BREACH_VIEWER_DEBUG_BUILD=1> $<$<BOOL:${BREACH_SANITIZE}>:BREACH_VIEWER_SANITIZE_BUILD=1>)
endif()

# The MinGW cross-build has no Windows GLFW or Dear ImGui to link (Debian ships them for Linux only), so the viewer's
# own code is compiled there against Debian's headers of the same versions, staged one by one like the other
# header-only packages (cmake/windows_deps.cmake): it proves the viewer builds for Windows; linking it takes the
# vcpkg build (README, vcpkg.json).
if(WIN32 AND CMAKE_CROSSCOMPILING AND NOT BREACH_HAVE_VIEWER_DEPS)
  set(stage ${CMAKE_BINARY_DIR}/windows-deps/viewer-include)
  breach_stage_headers(${stage} GLFW imgui)
  if(EXISTS ${stage}/GLFW/glfw3.h AND EXISTS ${stage}/imgui/imgui.h)
    add_library(breach_viewer_windows_compile OBJECT ${BREACH_VIEWER_SOURCES})
    target_include_directories(breach_viewer_windows_compile SYSTEM PRIVATE ${stage} ${stage}/imgui)
    target_compile_options(breach_viewer_windows_compile PRIVATE ${BREACH_WARNINGS})
    target_link_libraries(breach_viewer_windows_compile PRIVATE breach breach_viewer_input)
  else()
    message(STATUS "breach-viewer's sources not compiled for Windows: no GLFW/imgui headers (libglfw3-dev, libimgui-dev)")
  endif()
endif()
