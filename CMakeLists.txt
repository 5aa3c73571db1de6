cmake_minimum_required(VERSION 3.25)
project(reflect VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenImageIO 2.4 CONFIG REQUIRED)
find_package(GTest REQUIRED)
# The viewer's window and overlay. Debian's libimgui-dev has no CMake config,
# only a pkg-config file; its libimgui.a already holds the GLFW and Vulkan
# backends, whose headers live in backends/.
find_package(glfw3 3.3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_path(IMGUI_BACKENDS_DIR imgui_impl_vulkan.h PATHS ${IMGUI_INCLUDE_DIRS} PATH_SUFFIXES backends NO_DEFAULT_PATH REQUIRED)

# Debian's OpenImageIO config names /usr/include/opencv4, which exists only
# when libopencv-dev is installed: drop include paths that are not there.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_existing)
foreach(_dir IN LISTS _oiio_includes)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_existing "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")

# -Wmissing-field-initializers fires on every `VkFoo info{sType}`; GCC 12's
# -Wrestrict reports std::string concatenation falsely (GCC bug 105329).
add_compile_options(-Wall -Wextra -Wno-missing-field-initializers -Wno-restrict)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(tools)

enable_testing()
add_subdirectory(tests)
