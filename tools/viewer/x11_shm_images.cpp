#include "x11_shm_images.h"

#include <sys/ipc.h>
#include <sys/shm.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "reflect/base/error.h"
#include "reflect/output/readback.h"
#include "reflect/passes/frames_in_flight.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/resources.h"
#include "x11_pixels.h"

// Last: Xlib's macros (None, Always, ...) would clash with names above.
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>

namespace viewer {
namespace {

Display* displayOf(const X11Window& window) { return static_cast<Display*>(window.display); }


// X errors of the requests between the constructor and wait(), recorded
// instead of ending the process (Xlib's default): an attach to a server on
// another machine fails so.
class ErrorTrap {
public:
    explicit ErrorTrap(Display* display) : display_(display) {
        XSync(display_, False);  // errors of earlier requests are not ours
        error_ = 0;
        previous_ = XSetErrorHandler(&ErrorTrap::record);
    }
    ~ErrorTrap() { XSetErrorHandler(previous_); }
    // The first error code since the trap was set (0: none).
    int wait() {
        XSync(display_, False);
        return error_;
    }

private:
    static int record(Display*, XErrorEvent* event) {
        if (error_ == 0) error_ = event->error_code;
        return 0;
    }
    static inline int error_ = 0;
    Display* display_;
    int (*previous_)(Display*, XErrorEvent*);
};

// A System V segment the X server has attached, and the XImage over it
// (which points at `info_`: neither may move). The segment is marked for
// removal at once, so that it goes when both sides have let go of it, even
// if the viewer is killed.
class Segment {
public:
    Segment(Display* display, const XWindowAttributes& window, uint32_t width, uint32_t height) : display_(display) {
        image_ =
            XShmCreateImage(display, window.visual, unsigned(window.depth), ZPixmap, nullptr, &info_, width, height);
        if (!image_) throw engine::Error("cannot make a shared-memory image for the window (XShmCreateImage)");
        const size_t bytes = size_t(image_->bytes_per_line) * height;
        info_.shmid = shmget(IPC_PRIVATE, bytes, IPC_CREAT | 0600);
        if (info_.shmid < 0) {
            const int error = errno;
            XDestroyImage(image_);
            throw engine::Error("cannot share " + std::to_string(bytes >> 10) +
                                " KiB with the X server (shmget: " + std::strerror(error) + ")");
        }
        info_.shmaddr = image_->data = static_cast<char*>(shmat(info_.shmid, nullptr, 0));
        const bool mapped = info_.shmaddr != reinterpret_cast<char*>(-1);
        const int mapError = mapped ? 0 : errno;
        bool attached = false;
        if (mapped) {
            info_.readOnly = True;
            ErrorTrap trap(display);
            XShmAttach(display, &info_);
            attached = trap.wait() == 0;
            if (!attached) shmdt(info_.shmaddr);
        }
        shmctl(info_.shmid, IPC_RMID, nullptr);
        if (!attached) {
            XDestroyImage(image_);  // the image's struct only: libXext leaves its data alone
            throw engine::Error(mapped
                                    ? std::string("the X server cannot attach the viewer's shared memory (XShmAttach)")
                                    : std::string("cannot map shared memory (shmat: ") + std::strerror(mapError) + ")");
        }
    }
    ~Segment() {
        XShmDetach(display_, &info_);
        XSync(display_, False);
        shmdt(info_.shmaddr);
        XDestroyImage(image_);
    }
    Segment(const Segment&) = delete;
    Segment& operator=(const Segment&) = delete;

    XImage* image() const { return image_; }

private:
    Display* display_;
    XShmSegmentInfo info_{};
    XImage* image_ = nullptr;
};

}  // namespace

struct X11ShmImages::Image {
    engine::GpuImage target;
    engine::Readback host;
    Segment segment;
};

std::optional<std::string> X11ShmImages::unsuitable(const X11Window& window) {
    Display* display = displayOf(window);
    if (!XShmQueryExtension(display)) return "the X server offers no MIT-SHM";
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(display, window.window, &attributes)) return "the window's attributes cannot be read";
    const Visual* v = attributes.visual;
    if (attributes.depth < 24 || v->red_mask != 0xff0000 || v->green_mask != 0xff00 || v->blue_mask != 0xff ||
        ImageByteOrder(display) != LSBFirst)
        return "the window's visual is not 24-bit BGRX";
    // One attach tells a server on this machine from one elsewhere.
    try {
        const Segment probe(display, attributes, 1, 1);
        if (probe.image()->bits_per_pixel != 32) return "the window's pixels are not 32 bits";
    } catch (const engine::Error& e) {
        return e.what();
    }
    return std::nullopt;
}

bool X11ShmImages::serverLacksDri3(const X11Window& window) {
    int opcode, event, error;
    return !XQueryExtension(displayOf(window), "DRI3", &opcode, &event, &error);
}

X11ShmImages::X11ShmImages(const engine::Context& context, const X11Window& window)
    : context_(context), window_(window) {
    gc_ = XCreateGC(displayOf(window_), window_.window, 0, nullptr);
}

X11ShmImages::~X11ShmImages() {
    image_.reset();
    XFreeGC(displayOf(window_), static_cast<GC>(gc_));
}

bool X11ShmImages::recreate(glm::uvec2 size) {
    Display* display = displayOf(window_);
    image_.reset();
    extent_ = {0, 0};
    if (size.x == 0 || size.y == 0) return false;
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(display, window_.window, &attributes))
        throw engine::Error("the window was lost (its X attributes cannot be read)");
    engine::ImageDesc desc;
    desc.format = format();
    desc.width = size.x;
    desc.height = size.y;
    desc.usage =
        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    image_.reset(new Image{engine::GpuImage(context_, desc), engine::Readback(context_, size.x, size.y),
                           Segment(display, attributes, size.x, size.y)});
    extent_ = {size.x, size.y};
    return true;
}

VkImage X11ShmImages::image(uint32_t) const { return image_->target.handle(); }
VkImageView X11ShmImages::view(uint32_t) const { return image_->target.view(); }

SwapStatus X11ShmImages::acquire(VkSemaphore, uint32_t& imageIndex) {
    imageIndex = 0;
    return SwapStatus::Ok;
}

SwapStatus X11ShmImages::finish(engine::FramesInFlight& frames, uint32_t, ImageUse use, VkSemaphore, VkSemaphore) {
    Image& image = *image_;
    VkCommandBuffer cmd = frames.commandBuffer();
    engine::imageBarrier(cmd, {image.target.handle(), use.layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, use.stage,
                               use.access, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
    image.host.record(cmd, image.target.handle());
    frames.submit();
    frames.waitForLast();

    XImage* x = image.segment.image();
    const uint32_t pixels = std::min(extent_.width, uint32_t(x->bytes_per_line) / 4);
    for (uint32_t y = 0; y < extent_.height; ++y)
        rgbaToBgra(image.host.row(y), x->data + size_t(y) * size_t(x->bytes_per_line), pixels);
    Display* display = displayOf(window_);
    XShmPutImage(display, window_.window, static_cast<GC>(gc_), x, 0, 0, 0, 0, extent_.width, extent_.height, False);
    XSync(display, False);  // the server has read the segment: it may be written again
    return SwapStatus::Ok;
}

}  // namespace viewer
