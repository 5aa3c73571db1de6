#include "window.h"

#include <algorithm>

#define GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

// GLFW's native access for X11, as glfw3native.h declares it (Display* and
// Window are struct _XDisplay* and an XID); that header would also include
// Xrandr.h (libxrandr-dev), which nothing else needs.
struct _XDisplay;
extern "C" {
_XDisplay* glfwGetX11Display(void);
unsigned long glfwGetX11Window(GLFWwindow* window);
}

#include "lost_display.h"
#include "reflect/base/error.h"
#include "reflect/vulkan/vk_check.h"

namespace viewer {
namespace {

std::string lastGlfwError;

void onGlfwError(int, const char* description) { lastGlfwError = description ? description : "unknown GLFW error"; }

Window* owner(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Window::Window(uint32_t width, uint32_t height, const std::string& title) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit())
        throw engine::Error("cannot open a window (" + lastGlfwError + "); without a display, run under xvfb-run -a");
    endQuietlyOnLostDisplay();
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw engine::Error("GLFW finds no Vulkan loader with window-system support (libvulkan1)");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw engine::Error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                            " window (" + lastGlfwError + ")");
    }
    glfwSetWindowUserPointer(window_, this);
    // Installed before the overlay's, which chains to these.
    glfwSetKeyCallback(window_, onKey);
    glfwSetCursorPosCallback(window_, onCursor);
    glfwSetScrollCallback(window_, onScroll);
    glfwSetDropCallback(window_, onDrop);
}

Window::~Window() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<std::string> Window::requiredInstanceExtensions() {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (!names) throw engine::Error("GLFW knows no Vulkan surface extension for this window system (" + lastGlfwError + ")");
    return std::vector<std::string>(names, names + count);
}

VkSurfaceKHR Window::createSurface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

std::optional<X11Window> Window::x11() const {
    _XDisplay* display = glfwGetX11Display();
    if (!display) return std::nullopt;
    return X11Window{display, glfwGetX11Window(window_)};
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

bool Window::minimised() const {
    const glm::uvec2 size = framebufferSize();
    return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) || size.x == 0 || size.y == 0;
}

glm::uvec2 Window::framebufferSize() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {uint32_t(std::max(w, 0)), uint32_t(std::max(h, 0))};
}

void Window::setClientSize(uint32_t width, uint32_t height) { glfwSetWindowSize(window_, int(width), int(height)); }
void Window::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

void Window::pollEvents() { glfwPollEvents(); }
void Window::waitEvents(double timeoutSeconds) { glfwWaitEventsTimeout(timeoutSeconds); }

void Window::clearInput() {
    input_.keys.clear();
    input_.cursorDelta = glm::vec2(0.0f);
    input_.wheel = 0.0f;
    input_.drops.clear();
}

bool Window::keyDown(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }
bool Window::buttonDown(int button) const { return glfwGetMouseButton(window_, button) == GLFW_PRESS; }

void Window::onKey(GLFWwindow* w, int key, int, int action, int mods) {
    if (action != GLFW_RELEASE) owner(w)->input_.keys.push_back({key, mods});
}

void Window::onCursor(GLFWwindow* w, double x, double y) {
    Window* self = owner(w);
    // The first position has nothing to move from.
    if (self->cursorKnown_) self->input_.cursorDelta += glm::vec2(glm::dvec2(x, y) - self->cursor_);
    self->cursor_ = {x, y};
    self->cursorKnown_ = true;
}

void Window::onScroll(GLFWwindow* w, double, double dy) { owner(w)->input_.wheel += float(dy); }

void Window::onDrop(GLFWwindow* w, int count, const char** paths) {
    for (int i = 0; i < count; ++i) owner(w)->input_.drops.emplace_back(paths[i]);
}

}  // namespace viewer
