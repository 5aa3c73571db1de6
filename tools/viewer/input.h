#pragma once
// Input as the window collects it between frames: plain data, so that the
// key table and the camera can be tested without a window.

#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace viewer {

struct KeyPress {
    int key;   // GLFW_KEY_*
    int mods;  // GLFW_MOD_*
};

struct WindowInput {
    std::vector<KeyPress> keys;       // presses and repeats, in order
    glm::vec2 cursorDelta{0.0f};      // pixels, y down
    float wheel = 0.0f;               // steps, positive away from the user
    std::vector<std::string> drops;   // paths of files dropped on the window
};

}  // namespace viewer
