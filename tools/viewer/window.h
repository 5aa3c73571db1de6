#pragma once
// The GLFW window: created without a client API (Vulkan draws into it), its
// Vulkan surface, and the input that arrived since the frame last took it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include "input.h"

struct GLFWwindow;

namespace viewer {

// A window's X11 connection (an Xlib Display*) and window, where GLFW runs
// on X11.
struct X11Window {
    void* display = nullptr;
    unsigned long window = 0;
};

class Window {
public:
    // Initialises GLFW (one window per process); throws engine::Error with
    // GLFW's reason when there is no display.
    Window(uint32_t width, uint32_t height, const std::string& title);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    GLFWwindow* handle() const { return window_; }
    static std::vector<std::string> requiredInstanceExtensions();
    VkSurfaceKHR createSurface(VkInstance instance) const;
    std::optional<X11Window> x11() const;

    bool shouldClose() const;
    void requestClose();
    bool minimised() const;  // iconified, or a zero-size framebuffer
    glm::uvec2 framebufferSize() const;
    void setClientSize(uint32_t width, uint32_t height);
    void setTitle(const std::string& title);

    void pollEvents();
    void waitEvents(double timeoutSeconds);
    // What arrived since the last call; the buffers are kept for reuse.
    WindowInput& input() { return input_; }
    void clearInput();
    bool keyDown(int key) const;
    bool buttonDown(int button) const;

private:
    static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
    static void onCursor(GLFWwindow* w, double x, double y);
    static void onScroll(GLFWwindow* w, double dx, double dy);
    static void onDrop(GLFWwindow* w, int count, const char** paths);

    GLFWwindow* window_ = nullptr;
    WindowInput input_;
    glm::dvec2 cursor_{0.0};
    bool cursorKnown_ = false;
};

}  // namespace viewer
