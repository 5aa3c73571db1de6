find_package(GTest REQUIRED)
include(GoogleTest)

# What the tests need to find, compiled in. The test support library also
# points the Vulkan loader at lavapipe (unless the environment already names
# a driver), so results do not depend on the machine's GPU.
set(TEST_DEFINITIONS
  REFLECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  REFLECT_TEST_OUTPUT="${CMAKE_BINARY_DIR}/test-output"
  REFLECT_MESA_SHADER_CACHE="${CMAKE_BINARY_DIR}/mesa-shader-cache"
  REFLECT_RENDER_TOOL="$<TARGET_FILE:reflect-render>"
  REFLECT_COMPARE_TOOL="$<TARGET_FILE:reflect-compare>"
  REFLECT_MAKE_SCENE_TOOL="$<TARGET_FILE:make_default_scene>"
  REFLECT_MAKE_WALKER_TOOL="$<TARGET_FILE:make_walker_scene>"
  REFLECT_MAKE_REFLECTION_SCENES_TOOL="$<TARGET_FILE:make_reflection_scenes>"
  REFLECT_DRACO_GRID_ENCODER="$<TARGET_FILE:draco_grid_encoder>"
  REFLECT_NORMALMAP_TOOL="$<TARGET_FILE:reflect-normalmap>"
  REFLECT_FRAME_BENCHMARK_TOOL="$<TARGET_FILE:reflect-frame-benchmark>"
  REFLECT_BINARY_DIR="${CMAKE_BINARY_DIR}"
  REFLECT_CMAKE_COMMAND="${CMAKE_COMMAND}"
  REFLECT_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
  REFLECT_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  REFLECT_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}"
  REFLECT_MODULE_INSTALL_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/reflect"
  REFLECT_MODULE_PACKAGE_DIR="${REFLECT_PACKAGE_PREFIX}/${CMAKE_INSTALL_LIBDIR}/reflect"
  REFLECT_VIEWER_BUILT=$<BOOL:${REFLECT_BUILD_VIEWER}>)

file(GLOB SUPPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(test_support STATIC ${SUPPORT_SOURCES})
target_include_directories(test_support PUBLIC support)
target_link_libraries(test_support PUBLIC engine GTest::gtest gltf_writer PRIVATE meshoptimizer::meshoptimizer)
target_compile_definitions(test_support PUBLIC ${TEST_DEFINITIONS})
reflect_compile_options(test_support)

file(GLOB cpu_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cpu/*.cpp)
# The deformed and compressed documents are plain glTF (gltf_writer), which the
# loader tests share; the levels-of-detail tests simplify a UV sphere.
add_executable(cpu_tests ${cpu_sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/deformed_documents.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/support/compressed_documents.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/uv_sphere.cpp)
# The image codec tests write their fixtures with libpng and libjpeg.
target_link_libraries(cpu_tests PRIVATE engine_scene gltf_writer GTest::gtest_main PNG::PNG JPEG::JPEG)
# The compressed-data tests write their files with the libraries' own
# encoders: meshopt's linked in, Draco's in a program of its own.
target_link_libraries(cpu_tests PRIVATE meshoptimizer::meshoptimizer)
add_executable(draco_grid_encoder encoders/draco_grid_encoder.cpp)
target_include_directories(draco_grid_encoder PRIVATE support)
target_link_libraries(draco_grid_encoder PRIVATE draco::draco_static glm::glm)
reflect_compile_options(draco_grid_encoder)
add_dependencies(cpu_tests draco_grid_encoder)
add_dependencies(test_support draco_grid_encoder)
# Unit tests of the loader's internal pieces (tangent generation) see its sources.
target_include_directories(cpu_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(cpu_tests PRIVATE ${TEST_DEFINITIONS})
reflect_compile_options(cpu_tests)
gtest_discover_tests(cpu_tests PROPERTIES TIMEOUT 120)

foreach(suite render cli)
  file(GLOB suite_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/*.cpp)
  add_executable(${suite}_tests ${suite_sources})
  target_link_libraries(${suite}_tests PRIVATE test_support engine_raytrace GTest::gtest_main TinyGLTF::TinyGLTF)
  reflect_compile_options(${suite}_tests)
  gtest_discover_tests(${suite}_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
# The render tests also test the engine's internals (upload/shared_variants.h).
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(render_tests PRIVATE shaders)
add_dependencies(cli_tests draco_grid_encoder reflect-render reflect-compare make_default_scene make_walker_scene make_reflection_scenes reflect-normalmap reflect-benchmark reflect-frame-benchmark)
# Only the CLI tests write float images (EXR and HDR panoramas). They test
# the tools' sequence options directly too, and decode --video's files with
# FFmpeg's libraries.
target_link_libraries(cli_tests PRIVATE OpenImageIO::OpenImageIO tool_common PkgConfig::LIBAV)
if(REFLECT_BUILD_VIEWER)
  add_dependencies(cli_tests reflect-viewer)
endif()

if(REFLECT_BUILD_VIEWER)
  # The viewer: its command line, cameras and statistics directly (viewer_core),
  # and the program as a user runs it, in a window under Xvfb on lavapipe. The
  # prefix lets `ctest -R viewer` pick these out.
  file(GLOB viewer_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/*.cpp)
  add_executable(viewer_tests ${viewer_test_sources} ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_tool.cpp)
  target_include_directories(viewer_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
  target_link_libraries(viewer_tests PRIVATE viewer_core test_support GTest::gtest_main)
  target_compile_definitions(viewer_tests PRIVATE REFLECT_VIEWER_TOOL="$<TARGET_FILE:reflect-viewer>")
  reflect_compile_options(viewer_tests)
  add_dependencies(viewer_tests reflect-viewer reflect-render)
  gtest_discover_tests(viewer_tests TEST_PREFIX "viewer." TEST_FILTER "-ViewerSoak.*" DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600)
  # The soak (soak_test.cpp), labelled: `ctest -L soak` runs it alone, and
  # with REFLECT_SOAK=long in its long form.
  gtest_discover_tests(viewer_tests TEST_PREFIX "viewer." TEST_FILTER "ViewerSoak.*" DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 1800 LABELS soak)
endif()

# The render farm's scripts and templates (scripts/farm/), run for real.
add_subdirectory(farm)

if(REFLECT_FUZZ)
  add_subdirectory(fuzz)
endif()
