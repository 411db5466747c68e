# The one library. Modules are folders; each depends only on the ones above it in DESIGN.md's data flow.
file(GLOB BREACH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)

add_library(breach_glad STATIC gl/glad/src/gl.c gl/glad/src/egl.c)
target_include_directories(breach_glad SYSTEM PUBLIC gl/glad/include)
target_link_libraries(breach_glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(breach_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(breach STATIC ${BREACH_SOURCES})
target_include_directories(breach PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/glsl)
target_compile_options(breach PRIVATE ${BREACH_WARNINGS})
# Shaders are read at run time from this folder unless BREACH_GLSL_DIR is set in the environment.
target_compile_definitions(breach PRIVATE BREACH_GLSL_DIR="${BREACH_GLSL_DIR}")
target_link_libraries(breach PUBLIC breach_glad glm::glm nlohmann_json::nlohmann_json
  PRIVATE TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer PkgConfig::OSMESA PkgConfig::STB Threads::Threads)

# Shaders embedded into the library (cmake/embed_glsl.cmake), regenerated whenever a file under glsl/ changes.
file(GLOB_RECURSE BREACH_GLSL_FILES CONFIGURE_DEPENDS ${BREACH_GLSL_DIR}/*)
set(BREACH_EMBEDDED_GLSL ${CMAKE_CURRENT_BINARY_DIR}/embedded_glsl.cpp)
add_custom_command(OUTPUT ${BREACH_EMBEDDED_GLSL}
  COMMAND ${CMAKE_COMMAND} -DGLSL_DIR=${BREACH_GLSL_DIR} -DOUT=${BREACH_EMBEDDED_GLSL} -P ${CMAKE_SOURCE_DIR}/cmake/embed_glsl.cmake
  DEPENDS ${BREACH_GLSL_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_glsl.cmake
  COMMENT "Embedding glsl/")
target_sources(breach PRIVATE ${BREACH_EMBEDDED_GLSL})
