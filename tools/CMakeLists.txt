file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp)
add_executable(render ${RENDER_SOURCES})
target_link_libraries(render PRIVATE engine tool_common tool_io)
target_compile_definitions(render PRIVATE
  REFLECT_VERSION="${PROJECT_VERSION}"
  REFLECT_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/default/default.gltf")

file(GLOB MAKE_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_default_scene/*.cpp)
add_executable(make_default_scene ${MAKE_SCENE_SOURCES})
target_link_libraries(make_default_scene PRIVATE engine TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO)

add_executable(render_benchmark benchmark/main.cpp)

add_executable(normalmap normalmap/main.cpp)
target_link_libraries(normalmap PRIVATE engine_scene)

# What the command-line tools share: option values, the scene and camera
# options render and viewer both take, and how they pick the first view.
file(GLOB TOOL_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/common/*.cpp)
list(REMOVE_ITEM TOOL_COMMON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/common/tool_io.cpp)
add_library(tool_common STATIC ${TOOL_COMMON_SOURCES})
target_include_directories(tool_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tool_common PUBLIC engine_scene)

# tool_io: the output-path checks and scene warnings both tools print. Apart
# from tool_common because it reads the renderer's light limit, and so needs
# the engine (and Vulkan), which the viewer's tested core does without.
add_library(tool_io STATIC common/tool_io.cpp)
target_link_libraries(tool_io PUBLIC tool_common engine)

# viewer_core: the viewer's parts that need neither a window nor a device
# (its command line, keys, cameras, frame statistics), which viewer_tests
# test directly. The key table names GLFW's key codes, from its header alone.
add_library(viewer_core STATIC
  viewer/viewer_options.cpp viewer/controls.cpp viewer/orbit_camera.cpp viewer/camera_rig.cpp viewer/frame_stats.cpp)
target_include_directories(viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
target_include_directories(viewer_core SYSTEM PRIVATE $<TARGET_PROPERTY:glfw,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(viewer_core PUBLIC tool_common engine_scene)

# The windowed viewer. libimgui.a holds the GLFW and Vulkan backends, so glfw
# and Vulkan follow it on the link line.
add_executable(viewer
  viewer/main.cpp viewer/viewer_app.cpp viewer/loaded_scene.cpp viewer/window.cpp
  viewer/swapchain.cpp viewer/presenter.cpp viewer/overlay.cpp)
target_include_directories(viewer SYSTEM PRIVATE ${IMGUI_BACKENDS_DIR})
target_link_libraries(viewer PRIVATE viewer_core tool_io engine PkgConfig::IMGUI glfw Vulkan::Vulkan)
target_compile_definitions(viewer PRIVATE
  REFLECT_VERSION="${PROJECT_VERSION}"
  REFLECT_DEFAULT_SCENE="${PROJECT_SOURCE_DIR}/scenes/default/default.gltf")
