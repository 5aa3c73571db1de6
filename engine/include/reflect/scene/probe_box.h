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
// every rigid instance but `owner` as posed now. A side sits at the farthest
// hit along its axis, so that furniture in front of a wall does not pull the
// wall in, or is open (kOpenProbeBoxSide) where most of its rays escape. A
// ray through a doorway or window pushes its side out to what it meets
// beyond: such rooms are better given their node's extras.probeBox.
// nullopt where every side is open.
std::optional<Bounds> fitProbeBox(const Scene& scene, int owner, const glm::vec3& centre);

}  // namespace engine
