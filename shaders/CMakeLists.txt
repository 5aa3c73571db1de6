# Every shader compiles to a header holding its SPIR-V as a C array, so the
# binaries need no shader files at run time. The depfile makes an edited
# include rebuild the shaders that use it.
file(GLOB SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
# Ninja makes an output's folder; Makefiles do not.
set(SPIRV_DIR ${CMAKE_CURRENT_BINARY_DIR}/spirv)
file(MAKE_DIRECTORY ${SPIRV_DIR})
set(SHADER_HEADERS)
foreach(src IN LISTS SHADER_SOURCES)
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" var ${name})
  set(header ${SPIRV_DIR}/${var}.h)
  # glslangValidator exits 0 when it cannot write its output, so the step
  # removes the old header first and fails unless a new one is there.
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E rm -f ${header}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.3 --quiet
            -I${CMAKE_CURRENT_SOURCE_DIR}/include --vn spirv_${var}
            --depfile ${header}.d -o ${header} ${src}
    COMMAND ${CMAKE_COMMAND} -E compare_files ${header} ${header}
    MAIN_DEPENDENCY ${src}
    DEPFILE ${header}.d
    COMMENT "glslang ${name}")
  list(APPEND SHADER_HEADERS ${header})
endforeach()
add_custom_target(shader_headers DEPENDS ${SHADER_HEADERS})
add_library(shaders INTERFACE)
# The engine compiles the shader interface (include/shader_interface.h) too.
target_include_directories(shaders INTERFACE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/include)
add_dependencies(shaders shader_headers)
