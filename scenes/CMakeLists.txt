# The scenes (the default scene, and the walker for skinning), copied into the
# build tree's data folder (where the programs look for them) and installed
# beside the programs' data.
foreach(scene default walker)
  file(GLOB SCENE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${scene}/*)
  foreach(file IN LISTS SCENE_FILES)
    get_filename_component(name ${file} NAME)
    configure_file(${file} ${REFLECT_BUILD_DATADIR}/scenes/${scene}/${name} COPYONLY)
  endforeach()
  install(FILES ${SCENE_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/reflect/scenes/${scene} COMPONENT runtime)
endforeach()

# The scenes of the reflection error table (scripts/reflection-error-table.sh),
# made at build time by their generator (tools/make_reflection_scenes) rather
# than kept in the repository; not installed.
set(REFLECTION_SCENES_DIR ${REFLECT_BUILD_DATADIR}/scenes/reflections)
set(REFLECTION_SCENE_FILES)
foreach(name mirror_room facing_mirrors concave_mirror rough_spheres)
  list(APPEND REFLECTION_SCENE_FILES ${REFLECTION_SCENES_DIR}/${name}.gltf ${REFLECTION_SCENES_DIR}/${name}.bin)
endforeach()
add_custom_command(OUTPUT ${REFLECTION_SCENE_FILES}
  COMMAND make_reflection_scenes ${REFLECTION_SCENES_DIR}
  DEPENDS make_reflection_scenes
  COMMENT "Generating the reflection error table's scenes")
add_custom_target(reflection_scenes ALL DEPENDS ${REFLECTION_SCENE_FILES})
