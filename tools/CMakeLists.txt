# The programs are built into bin/, beside the share/ folder their data is in
# (a generator expression keeps multi-configuration generators from adding
# a folder per configuration).
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY $<1:${REFLECT_BUILD_BINDIR}>)

# What the command-line tools share: option values, the scene and camera
# options render and viewer both take, how they pick the first view, where
# their data is, what they say about their files and scenes, and how a
# sequence's frames and file names are given. CPU only, so that the viewer's
# tested core does without Vulkan.
add_library(tool_common STATIC
  common/anti_aliasing.cpp common/cli_values.cpp common/scene_options.cpp common/scene_view.cpp common/data_files.cpp
  common/tool_io.cpp common/image_report.cpp common/interrupts.cpp common/frame_list.cpp common/output_pattern.cpp)
target_include_directories(tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tool_common PUBLIC engine_scene)
target_compile_definitions(tool_common PRIVATE REFLECT_DATA_FROM_BINDIR="${REFLECT_DATA_FROM_BINDIR}")
reflect_compile_options(tool_common)

# How both tools open a scene: loaded, warned about, uploaded, given its probes.
add_library(tool_scene_opening STATIC common/scene_opening.cpp)
target_link_libraries(tool_scene_opening PUBLIC tool_common engine)
reflect_compile_options(tool_scene_opening)

# The installed programs carry the project's name, so that none collides
# with another program on a user's PATH.
file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_executable(reflect-render ${RENDER_SOURCES})
# --video encodes through FFmpeg's libraries (Debian's libav*-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libavutil libswscale)
target_link_libraries(reflect-render PRIVATE engine engine_raytrace tool_scene_opening PkgConfig::LIBAV)
target_compile_definitions(reflect-render PRIVATE REFLECT_VERSION="${PROJECT_VERSION}")
reflect_compile_options(reflect-render)

# An image against its reference: error measures, a heat map, an exit status.
file(GLOB COMPARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/compare/*.cpp)
add_executable(reflect-compare ${COMPARE_SOURCES})
target_link_libraries(reflect-compare PRIVATE tool_common)
reflect_compile_options(reflect-compare)

add_executable(reflect-benchmark benchmark/main.cpp)
reflect_compile_options(reflect-benchmark)

# The frame in one process, beside a minimal reference drawn in the same run.
# A developer's tool, not installed: it looks for the shared assets beside
# the source tree it was built from.
file(GLOB FRAME_BENCHMARK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/frame_benchmark/*.cpp)
add_executable(reflect-frame-benchmark ${FRAME_BENCHMARK_SOURCES})
target_link_libraries(reflect-frame-benchmark PRIVATE engine tool_scene_opening walker_scene)
target_compile_definitions(reflect-frame-benchmark PRIVATE REFLECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
reflect_compile_options(reflect-frame-benchmark)

add_executable(reflect-normalmap normalmap/main.cpp)
target_link_libraries(reflect-normalmap PRIVATE engine_scene)
reflect_compile_options(reflect-normalmap)

install(TARGETS reflect-render reflect-compare reflect-benchmark reflect-normalmap
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# gltf_writer: glTF documents from JSON fragments, the one writer of glTF in
# the project: the default scene's generator and the tests write with it.
add_library(gltf_writer STATIC gltf_writer/gltf_writer.cpp)
target_include_directories(gltf_writer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gltf_writer)
reflect_compile_options(gltf_writer)

# What the scene generators share: procedural meshes, a glTF document
# builder, and a check that what they wrote reads back.
file(GLOB SCENE_GENERATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scene_generation/*.cpp)
add_library(scene_generation STATIC ${SCENE_GENERATION_SOURCES})
target_include_directories(scene_generation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene_generation)
target_link_libraries(scene_generation PUBLIC gltf_writer glm::glm PRIVATE TinyGLTF::TinyGLTF)
reflect_compile_options(scene_generation)

# The default scene's generator, a tool of the project's own (not installed).
file(GLOB MAKE_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_default_scene/*.cpp)
add_executable(make_default_scene ${MAKE_SCENE_SOURCES})
target_link_libraries(make_default_scene PRIVATE engine scene_generation TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO)
reflect_compile_options(make_default_scene)

# The generator of scenes/reflections, the error table's scenes, likewise.
file(GLOB MAKE_REFLECTION_SCENES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_reflection_scenes/*.cpp)
add_executable(make_reflection_scenes ${MAKE_REFLECTION_SCENES_SOURCES})
target_link_libraries(make_reflection_scenes PRIVATE scene_generation)
reflect_compile_options(make_reflection_scenes)

# The walker scene's generator (scenes/walker), likewise; the frame
# benchmark builds a denser walker with the same code.
add_library(walker_scene STATIC make_walker_scene/walker.cpp)
target_include_directories(walker_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/make_walker_scene)
target_link_libraries(walker_scene PUBLIC gltf_writer glm::glm)
reflect_compile_options(walker_scene)
add_executable(make_walker_scene make_walker_scene/main.cpp)
target_link_libraries(make_walker_scene PRIVATE walker_scene)
reflect_compile_options(make_walker_scene)

if(REFLECT_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
