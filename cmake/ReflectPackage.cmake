# What `cmake --install` writes beyond the targets (which their own folders
# install): the CMake package that find_package(reflect) reads, and the
# Debian packages `cpack -G DEB` makes from the two install components:
#   reflect      (runtime)      the programs, the default scene and the image module
#   reflect-dev  (development)  the engine's libraries, headers and CMake package
include(CMakePackageConfigHelpers)
set(REFLECT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/reflect)
install(EXPORT reflectTargets NAMESPACE reflect:: DESTINATION ${REFLECT_CMAKE_DIR} COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/reflectConfig.cmake.in
  ${PROJECT_BINARY_DIR}/reflectConfig.cmake INSTALL_DESTINATION ${REFLECT_CMAKE_DIR})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/reflectConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/reflectConfig.cmake ${PROJECT_BINARY_DIR}/reflectConfigVersion.cmake
  DESTINATION ${REFLECT_CMAKE_DIR} COMPONENT development)

set(CPACK_PACKAGE_NAME reflect)
set(CPACK_PACKAGE_VENDOR "reflect developers")
set(CPACK_PACKAGE_CONTACT "reflect developers")
set(CPACK_PACKAGING_INSTALL_PREFIX ${REFLECT_PACKAGE_PREFIX})
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# Library dependencies come from the programs themselves (dpkg-shlibdeps);
# what no program links is named: a Vulkan driver (lavapipe is one).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME reflect)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "mesa-vulkan-drivers | vulkan-icd")
# A description's first line is the package's summary. CPack would put the
# project's description in front of each, unless the summary is CPack's own
# default.
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${CPACK_PACKAGE_NAME} built using CMake")
set(CPACK_DEBIAN_RUNTIME_DESCRIPTION "${PROJECT_DESCRIPTION}
reflect-render renders a glTF 2.0 scene to an image without a window;
reflect-viewer shows it in one; reflect-normalmap turns a height map into
a normal map. Without a GPU, Mesa's lavapipe renders on the CPU.")
# The static libraries' dependencies are the -dev packages of what they link
# and of what the public headers include.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME reflect-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
  "libvulkan-dev (>= 1.3), libglm-dev, libtinygltf-dev, libpng-dev, libjpeg-dev, libmeshoptimizer-dev, libembree-dev, reflect (= ${PROJECT_VERSION})")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_RECOMMENDS "mesa-vulkan-drivers | vulkan-icd")
set(CPACK_DEBIAN_DEVELOPMENT_DESCRIPTION "reflect's renderer as a C++ library (development files)
The reflect engine as static libraries with their headers and a CMake
package: find_package(reflect CONFIG REQUIRED), then link reflect::engine
(or reflect::raytrace, the ray-traced reference).")
include(CPack)
