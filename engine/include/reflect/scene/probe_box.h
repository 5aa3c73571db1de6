#pragma once
// The room around a probe: the box its reflections are projected onto, so
// that a surface shows what its own reflected ray meets rather than what the
// same ray from the probe's centre would (parallax correction, as in
// box-projected probes).

#include <optional>

#include <glm/glm.hpp>

#include "reflect/scene/scene.h"

namespace engine {

// A side with no wall sits this far out: rays toward it read the capture as
// if from the probe's centre, as they would with no box.
constexpr float kOpenProbeBoxSide = 1e30f;

// The walls around `centre` as seen from it, in world space. Along each of
// the six axis directions, rays spread over that cube face are cast against
// every rigid instance but `owner` as posed now. A side sits at the 80th
// percentile of the hits' distances along its axis, so that furniture in
// front of a wall does not pull the wall in and a doorway does not push it
// out, or is open (kOpenProbeBoxSide) where most of its rays escape.
// nullopt where every side is open.
std::optional<Bounds> fitProbeBox(const Scene& scene, int owner, const glm::vec3& centre);

}  // namespace engine
