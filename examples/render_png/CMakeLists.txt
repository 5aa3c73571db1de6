# A program of its own that uses an installed reflect engine: load a glTF
# scene, render it to a PNG.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/reflect/is/installed
#   cmake --build build && build/render_png scene.gltf scene.png
cmake_minimum_required(VERSION 3.25)
project(render_png LANGUAGES CXX)

find_package(reflect CONFIG REQUIRED)

add_executable(render_png main.cpp)
target_link_libraries(render_png PRIVATE reflect::engine)
