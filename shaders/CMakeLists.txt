# Every shader compiles to a header holding its SPIR-V as a C array, so the
# binaries need no shader files at run time. The depfile makes an edited
# include rebuild the shaders that use it.
file(GLOB SHADER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag ${CMAKE_CURRENT_SOURCE_DIR}/*.comp)
set(SHADER_HEADERS)
foreach(src IN LISTS SHADER_SOURCES)
  get_filename_component(name ${src} NAME)
  string(REPLACE "." "_" var ${name})
  set(header ${CMAKE_CURRENT_BINARY_DIR}/spirv/${var}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND Vulkan::glslangValidator -V --target-env vulkan1.3 --quiet
            -I${CMAKE_CURRENT_SOURCE_DIR}/include --vn spirv_${var}
            --depfile ${header}.d -o ${header} ${src}
    MAIN_DEPENDENCY ${src}
    DEPFILE ${header}.d
    COMMENT "glslang ${name}")
  list(APPEND SHADER_HEADERS ${header})
endforeach()
add_custom_target(shader_headers DEPENDS ${SHADER_HEADERS})
add_library(shaders INTERFACE)
target_include_directories(shaders INTERFACE ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(shaders shader_headers)
