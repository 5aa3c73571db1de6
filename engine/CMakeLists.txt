# engine_scene: CPU only (glTF loading, image files, camera maths); no Vulkan in it.
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS src/scene/*.cpp src/io/*.cpp src/view/*.cpp src/util/*.cpp)
add_library(engine_scene STATIC ${SCENE_SOURCES})
target_include_directories(engine_scene PUBLIC include PRIVATE src)
target_compile_definitions(engine_scene PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_link_libraries(engine_scene PUBLIC glm::glm PRIVATE TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO)

# engine: the Vulkan renderer both tools drive.
file(GLOB GPU_SOURCES CONFIGURE_DEPENDS src/gpu/*.cpp)
add_library(engine STATIC ${GPU_SOURCES})
target_include_directories(engine PUBLIC include PRIVATE src)
target_link_libraries(engine PUBLIC engine_scene Vulkan::Vulkan PRIVATE shaders)
