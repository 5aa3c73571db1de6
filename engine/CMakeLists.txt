# Each folder of src/ (and of include/reflect/) is one step of a frame's data
# flow; see the README's layout section.
# engine_scene: the CPU steps, glTF -> Scene (load/), what is worked out from
# the scene each frame (scene/), environment maps (environment/), image files
# and mip chains (image/), and errors and memory helpers (base/); no Vulkan in it.
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS
  src/load/*.cpp src/scene/*.cpp src/environment/*.cpp src/image/*.cpp src/base/*.cpp)
add_library(engine_scene STATIC ${SCENE_SOURCES})
target_include_directories(engine_scene
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE src)
target_compile_definitions(engine_scene PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
# The public headers are C++20 (defaulted comparisons), and so is every user.
target_compile_features(engine_scene PUBLIC cxx_std_20)
target_link_libraries(engine_scene PUBLIC glm::glm PRIVATE TinyGLTF::TinyGLTF PNG::PNG JPEG::JPEG
  meshoptimizer::meshoptimizer ${CMAKE_DL_LIBS})
# Where base/module_loader.cpp looks for the modules: relative to the program
# (installed, and in the build tree, which has the installed layout), then
# where `cmake --install` and the Debian package put it (for a user's
# programs that link the engine).
target_compile_definitions(engine_scene PRIVATE
  REFLECT_MODULE_FROM_BINDIR="${REFLECT_MODULE_FROM_BINDIR}"
  REFLECT_MODULE_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/reflect"
  REFLECT_MODULE_PACKAGE_DIR="${REFLECT_PACKAGE_PREFIX}/${CMAKE_INSTALL_LIBDIR}/reflect")
reflect_compile_options(engine_scene)

# libreflect_oiio: the image formats without a codec of their own, through
# OpenImageIO, loaded with dlopen at first use (see its interface header).
add_library(image_module MODULE src/image/oiio_module/oiio_module.cpp)
target_include_directories(image_module PRIVATE src)
target_link_libraries(image_module PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(image_module PROPERTIES OUTPUT_NAME reflect_oiio
  LIBRARY_OUTPUT_DIRECTORY $<1:${REFLECT_BUILD_MODULEDIR}> CXX_VISIBILITY_PRESET hidden)
reflect_compile_options(image_module)

# libreflect_draco: KHR_draco_mesh_compression through libdraco, loaded with
# dlopen at the first Draco primitive (see its interface header for why).
# libdraco is linked in statically and none of its symbols is exported.
add_library(draco_module MODULE src/load/draco_module/draco_module.cpp)
target_include_directories(draco_module PRIVATE src)
target_link_libraries(draco_module PRIVATE draco::draco_static)
target_link_options(draco_module PRIVATE LINKER:--exclude-libs,ALL)
set_target_properties(draco_module PROPERTIES OUTPUT_NAME reflect_draco
  LIBRARY_OUTPUT_DIRECTORY $<1:${REFLECT_BUILD_MODULEDIR}> CXX_VISIBILITY_PRESET hidden)
reflect_compile_options(draco_module)

# Whatever links the engine can read every format once it is built.
add_dependencies(engine_scene image_module draco_module)
install(TARGETS image_module draco_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/reflect COMPONENT runtime)

# engine: the Vulkan steps both tools drive: the device (vulkan/), Scene ->
# GpuScene (upload/), the frame's passes (passes/) and reading results back
# (output/).
file(GLOB GPU_SOURCES CONFIGURE_DEPENDS src/vulkan/*.cpp src/upload/*.cpp src/passes/*.cpp src/output/*.cpp)
add_library(engine STATIC ${GPU_SOURCES})
target_include_directories(engine PRIVATE src)
# The embedded SPIR-V is compiled in: nothing of it is installed.
target_link_libraries(engine PUBLIC engine_scene Vulkan::Vulkan PRIVATE $<BUILD_INTERFACE:shaders>)
reflect_compile_options(engine)

# engine_raytrace: the ray-traced reference (raytrace/), on the CPU with
# Embree; it shades with the engine's own material and light packing.
file(GLOB RAYTRACE_SOURCES CONFIGURE_DEPENDS src/raytrace/*.cpp)
add_library(engine_raytrace STATIC ${RAYTRACE_SOURCES})
target_include_directories(engine_raytrace PRIVATE src)
target_link_libraries(engine_raytrace PUBLIC engine PRIVATE embree $<BUILD_INTERFACE:shaders>)
reflect_compile_options(engine_raytrace)

# Position-independent, so that a user may link them into a shared library.
set_target_properties(engine_scene engine engine_raytrace PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Installed as libreflect_scene.a, libreflect_engine.a and
# libreflect_raytrace.a, imported as reflect::scene, reflect::engine and
# reflect::raytrace, headers as <reflect/STEP/...>.
set_target_properties(engine_scene PROPERTIES OUTPUT_NAME reflect_scene EXPORT_NAME scene)
set_target_properties(engine PROPERTIES OUTPUT_NAME reflect_engine EXPORT_NAME engine)
set_target_properties(engine_raytrace PROPERTIES OUTPUT_NAME reflect_raytrace EXPORT_NAME raytrace)
install(TARGETS engine_scene engine engine_raytrace EXPORT reflectTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY include/reflect DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
