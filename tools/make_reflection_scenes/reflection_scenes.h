#pragma once
// The scenes the error table measures reflections on: each a closed room of
// tiled walls, lit by one point light, with what a cube probe gets wrong in
// front of the camera.
//   mirror_room:    a mirror sphere near a corner (parallax);
//   facing_mirrors: two flat mirrors facing each other (mirrors in mirrors);
//   concave_mirror: a concave spherical mirror (self-reflection);
//   rough_spheres:  metal spheres from smooth to rough near a wall (glossy
//                   parallax and the mip levels).

#include <string>
#include <vector>

#include "document_builder.h"

namespace scenegen {

struct ReflectionScene {
    std::string name;
    void (*build)(DocumentBuilder& builder);
};

const std::vector<ReflectionScene>& reflectionScenes();

}  // namespace scenegen
