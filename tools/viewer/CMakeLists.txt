# The viewer's window and overlay. Debian's libimgui-dev has no CMake config,
# only a pkg-config file; its libimgui.a already holds the GLFW and Vulkan
# backends, whose headers live in backends/.
find_package(glfw3 3.3 REQUIRED)
# Xlib, for what the viewer does when the X server goes away (lost_display.h),
# and its MIT-SHM extension (libXext), through which frames of a CPU device
# reach an X server without DRI3 (x11_shm_images.h).
find_package(X11 REQUIRED COMPONENTS Xext)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(IMGUI_BACKENDS_DIR imgui_impl_vulkan.h PATHS ${IMGUI_INCLUDE_DIRS} PATH_SUFFIXES backends NO_DEFAULT_PATH REQUIRED)

# viewer_core: the viewer's parts that need neither a window nor a device
# (its command line, keys, cameras, frame statistics, pixel orders), which
# viewer_tests test directly. The key table names GLFW's key codes, from its
# header alone.
add_library(viewer_core STATIC
  viewer_options.cpp controls.cpp orbit_camera.cpp camera_rig.cpp frame_stats.cpp dynamic_resolution.cpp
  x11_pixels.cpp)
target_include_directories(viewer_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(viewer_core SYSTEM PRIVATE $<TARGET_PROPERTY:glfw,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(viewer_core PUBLIC tool_common engine_scene)
reflect_compile_options(viewer_core)

# The windowed viewer. libimgui.a holds the GLFW and Vulkan backends, so glfw
# and Vulkan follow it on the link line.
add_executable(reflect-viewer
  main.cpp viewer_app.cpp loaded_scene.cpp window.cpp lost_display.cpp swapchain.cpp x11_shm_images.cpp presenter.cpp
  overlay.cpp)
target_include_directories(reflect-viewer SYSTEM PRIVATE ${IMGUI_BACKENDS_DIR})
target_link_libraries(reflect-viewer PRIVATE viewer_core tool_scene_opening engine PkgConfig::IMGUI glfw X11::X11 X11::Xext Vulkan::Vulkan)
target_compile_definitions(reflect-viewer PRIVATE REFLECT_VERSION="${PROJECT_VERSION}")
reflect_compile_options(reflect-viewer)

install(TARGETS reflect-viewer RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
