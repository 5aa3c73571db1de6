# The loader fuzzer (libFuzzer) and the program that writes its seed corpus;
# scripts/fuzz.sh builds and runs them. Only with -DREFLECT_FUZZ=ON, which
# instruments everything for libFuzzer, ASan and UBSan.
add_executable(load_scene_fuzzer load_scene_fuzzer.cpp)
target_link_libraries(load_scene_fuzzer PRIVATE engine_scene)
target_link_options(load_scene_fuzzer PRIVATE -fsanitize=fuzzer)
# Draco documents decode in the module, loaded at run time.
add_dependencies(load_scene_fuzzer draco_module)
reflect_compile_options(load_scene_fuzzer)

add_executable(make_fuzz_seeds make_fuzz_seeds.cpp ${PROJECT_SOURCE_DIR}/tests/support/deformed_documents.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/compressed_documents.cpp)
target_include_directories(make_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/tests/cpu)
target_link_libraries(make_fuzz_seeds PRIVATE gltf_writer glm::glm meshoptimizer::meshoptimizer)
target_compile_definitions(make_fuzz_seeds PRIVATE REFLECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  REFLECT_DRACO_GRID_ENCODER="$<TARGET_FILE:draco_grid_encoder>")
add_dependencies(make_fuzz_seeds draco_grid_encoder)
reflect_compile_options(make_fuzz_seeds)
