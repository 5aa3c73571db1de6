# The default scene, copied into the build tree's data folder (where the
# programs look for it) and installed beside the programs' data.
file(GLOB DEFAULT_SCENE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/default/*)
foreach(file IN LISTS DEFAULT_SCENE_FILES)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${REFLECT_BUILD_DATADIR}/scenes/default/${name} COPYONLY)
endforeach()
install(FILES ${DEFAULT_SCENE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/reflect/scenes/default COMPONENT runtime)
