cmake_minimum_required(VERSION 3.25)
project(reflect VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Vulkan glTF 2.0 renderer with live environment reflections, on a GPU or on none")

option(REFLECT_BUILD_TESTS "Build the test suite (needs GoogleTest)" ON)
option(REFLECT_BUILD_VIEWER "Build the windowed viewer (needs GLFW and Dear ImGui)" ON)
option(REFLECT_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer, stopping at the first report" OFF)
option(REFLECT_FUZZ "Build the loader fuzzer (tests/fuzz, clang's libFuzzer), everything instrumented for it and sanitized" OFF)
if(REFLECT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "REFLECT_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(REFLECT_SANITIZE ON)
endif()
if(REFLECT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # GCC's flow analysis sees the sanitizers' checks as paths that leave
  # values unset, and warns inside the standard library (<regex>).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# A default for single-configuration generators; a build type the user gave
# is kept.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ReflectCompileOptions)

find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(draco CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(OpenImageIO 2.4 CONFIG REQUIRED)
include(OpenImageIOFixup)

# The build tree has the installed layout: programs in bin/, their data (the
# default scene) in share/reflect/, which they find relative to themselves.
set(REFLECT_BUILD_BINDIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(REFLECT_BUILD_DATADIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_DATADIR}/reflect)
file(RELATIVE_PATH REFLECT_DATA_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/reflect)
# The same for the image module (libreflect_oiio), in LIBDIR/reflect/.
set(REFLECT_BUILD_MODULEDIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/reflect)
file(RELATIVE_PATH REFLECT_MODULE_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/reflect)
# Where the Debian packages install, whatever the build's own prefix.
set(REFLECT_PACKAGE_PREFIX /usr)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(scenes)
add_subdirectory(tools)

if(REFLECT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(ReflectPackage)
