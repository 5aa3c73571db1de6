file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_executable(render ${RENDER_SOURCES})
target_link_libraries(render PRIVATE engine)
target_compile_definitions(render PRIVATE
  REFLECT_VERSION="${PROJECT_VERSION}"
  REFLECT_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/default/default.gltf")

file(GLOB MAKE_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_default_scene/*.cpp)
add_executable(make_default_scene ${MAKE_SCENE_SOURCES})
target_link_libraries(make_default_scene PRIVATE engine TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO)

add_executable(render_benchmark benchmark/main.cpp)

add_executable(normalmap normalmap/main.cpp)
target_link_libraries(normalmap PRIVATE engine_scene)
