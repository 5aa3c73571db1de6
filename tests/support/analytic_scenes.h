#pragma once
// Scenes and images whose rendered colours follow from geometry: a panorama
// painted with each direction's own colour, finely tessellated spheres, and
// the ray through a pixel.

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reflect/scene/camera.h"
#include "reflect/scene/scene.h"

namespace test {

// The direction a panorama texel looks along, by the documented convention
// (centre toward -Z, +X a quarter turn right, top row up).
glm::vec3 panoramaDirection(float u, float v);

// Every direction painted as its own colour, d * 0.5 + 0.5, in linear light.
glm::vec3 directionColour(const glm::vec3& d);
// An equirectangular panorama of directionColour (sRGB bytes), width x width/2.
engine::Image directionPanorama(uint32_t width);

// The world direction through pixel (x, y) of a square view of `size` pixels.
glm::vec3 pixelRay(const engine::View& view, uint32_t x, uint32_t y, uint32_t size);

// A unit sphere with smooth normals and tangents along its parallels;
// indices count from its first vertex.
std::vector<engine::Vertex> sphereVertices(int rings, int segments, std::vector<uint32_t>& indices);

}  // namespace test
