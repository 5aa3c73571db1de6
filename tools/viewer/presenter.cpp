#include "presenter.h"

#include <utility>

#include "reflect/base/error.h"
#include "reflect/vulkan/commands.h"
#include "reflect/vulkan/context.h"
#include "reflect/vulkan/object_creation.h"
#include "reflect/vulkan/vk_check.h"
#include "swapchain.h"
#include "x11_shm_images.h"

namespace viewer {
namespace {

bool hasFeature(const engine::Context& context, VkFormat format, VkFormatFeatureFlags feature) {
    VkFormatProperties properties;
    vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &properties);
    return (properties.optimalTilingFeatures & feature) == feature;
}

// Auto: X shared memory for a CPU device on an X server without DRI3, where
// Mesa's presentation would send every frame through the socket; else a
// swapchain. Sets `path` to the one chosen.
std::unique_ptr<WindowImages> makeWindowImages(const engine::Context& context, Window& window, PresentMode mode,
                                               PresentPath& path) {
    const std::optional<X11Window> x11 = window.x11();
    std::optional<std::string> unsuitable;  // why X shared memory cannot serve the window
    if (path != PresentPath::Swapchain)
        unsuitable =
            x11 ? X11ShmImages::unsuitable(*x11) : std::optional<std::string>("the window is not an X11 window");
    if (path == PresentPath::Auto)
        path = !unsuitable && context.properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU &&
                       X11ShmImages::serverLacksDri3(*x11)
                   ? PresentPath::X11Shm
                   : PresentPath::Swapchain;
    if (path == PresentPath::Swapchain)
        return std::make_unique<Swapchain>(context, window.createSurface(context.instance()), mode);
    if (unsuitable) throw engine::Error("--present-via x11-shm: " + *unsuitable);
    return std::make_unique<X11ShmImages>(context, *x11);
}

}  // namespace

Presenter::Presenter(const engine::Context& context, Window& window, PresentMode mode, PresentPath path,
                     VkSampleCountFlagBits samples, engine::PostFilter filter)
    : context_(context),
      window_(window),
      samples_(samples),
      filter_(filter),
      path_(path),
      images_(makeWindowImages(context, window, mode, path_)),
      frames_(context, kFramesInFlight) {
    if (images_->format() != engine::kColorFormat &&
        !(hasFeature(context, engine::kColorFormat, VK_FORMAT_FEATURE_BLIT_SRC_BIT) &&
          hasFeature(context, images_->format(), VK_FORMAT_FEATURE_BLIT_DST_BIT)))
        throw engine::Error("the device cannot blit the rendered image to the window's image format");
    createRenderPass();
    for (Slot& slot : slots_) slot.acquired = engine::createSemaphore(context.device());
}

Presenter::~Presenter() {
    // Unwinding after an error must not free what the device still uses.
    vkDeviceWaitIdle(context_.device());
}

void Presenter::createRenderPass() {
    // The overlay draws over the blitted image: load it, keep it, no layout
    // change inside the pass (the barriers around it say where it is).
    VkAttachmentDescription attachment{};
    attachment.format = images_->format();
    attachment.samples = VK_SAMPLE_COUNT_1_BIT;
    attachment.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachment.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachment.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachment.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    attachment.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkAttachmentReference reference{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &reference;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &attachment;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    VkRenderPass pass;
    VK_CHECK(vkCreateRenderPass(context_.device(), &info, nullptr, &pass));
    renderPass_ = RenderPass(context_.device(), pass);
}

void Presenter::waitIdle() {
    VK_CHECK(vkDeviceWaitIdle(context_.device()));
    // Oldest submission first: the slot recorded next is the one submitted longest ago.
    for (uint32_t i = 0; i < kFramesInFlight; ++i) collectReadback(slots_[(frames_.slot() + i) % kFramesInFlight]);
}

void Presenter::collectReadback(Slot& slot) {
    if (!slot.readback) return;
    engine::Pixels pixels = slot.readback->pixels();
    if (images_->readable() && images_->format() == VK_FORMAT_B8G8R8A8_SRGB)
        for (size_t i = 0; i < pixels.rgba.size(); i += 4) std::swap(pixels.rgba[i], pixels.rgba[i + 2]);
    readbacks_.push_back(std::move(pixels));
    slot.readback.reset();
}

std::deque<engine::Pixels>& Presenter::finishedReadbacks() { return readbacks_; }

bool Presenter::recreate() {
    if (window_.minimised()) return false;
    waitIdle();
    framebuffers_.clear();
    for (Slot& slot : slots_) slot.target.reset();  // before the new ones: not both sets at once
    sizeAtRecreation_ = window_.framebufferSize();
    if (!images_->recreate(sizeAtRecreation_)) return false;

    const VkExtent2D extent = images_->extent();
    VkDevice device = context_.device();
    for (uint32_t i = 0; i < images_->imageCount(); ++i) {
        VkImageView view = images_->view(i);
        VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        info.renderPass = renderPass_.get();
        info.attachmentCount = 1;
        info.pAttachments = &view;
        info.width = extent.width;
        info.height = extent.height;
        info.layers = 1;
        VkFramebuffer framebuffer;
        VK_CHECK(vkCreateFramebuffer(device, &info, nullptr, &framebuffer));
        framebuffers_.emplace_back(device, framebuffer);
    }
    // After waiting for the device, no present still waits on these.
    while (rendered_.size() < images_->imageCount()) rendered_.push_back(engine::createSemaphore(device));
    makeTargets();
    stale_ = false;
    ++recreations_;
    return true;
}

void Presenter::makeTargets() {
    const VkExtent2D extent = images_->extent();
    for (Slot& slot : slots_)
        slot.target = std::make_unique<engine::RenderTarget>(context_, extent.width, extent.height, samples_, filter_);
}

void Presenter::setPostFilter(engine::PostFilter filter) {
    if (filter == filter_) return;
    filter_ = filter;
    if (stale_) return;  // the next window images' targets will have it
    waitIdle();
    for (Slot& slot : slots_) slot.target.reset();  // before the new ones: not both sets at once
    makeTargets();
}

std::optional<Presenter::Frame> Presenter::begin() {
    if (stale_ && !recreate()) return std::nullopt;
    frames_.wait();
    Slot& slot = slots_[frames_.slot()];
    collectReadback(slot);

    const SwapStatus status = images_->acquire(slot.acquired.get(), imageIndex_);
    if (status == SwapStatus::OutOfDate) {
        // Nothing was acquired and the semaphore stays unsignalled.
        stale_ = true;
        return std::nullopt;
    }
    // Suboptimal: this image can still be presented; a new swapchain follows.
    if (status == SwapStatus::Suboptimal) stale_ = true;

    return Frame{frames_.begin(), frames_.slot(), *slot.target};
}

void Presenter::end(const std::function<void(VkCommandBuffer)>& overlay, bool readBack) {
    Slot& slot = slots_[frames_.slot()];
    VkCommandBuffer cmd = frames_.commandBuffer();
    const VkImage image = images_->image(imageIndex_);
    const VkExtent2D extent = images_->extent();
    const engine::RenderTarget& target = *slot.target;

    // A swapchain's acquire semaphore is waited on at the transfer stage,
    // which this barrier's first scope names: the chain orders the layout
    // change after the presentation engine's last read. (X shared memory's
    // image was last read by a submission already waited for.)
    engine::imageBarrier(cmd, {image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                               VK_ACCESS_2_TRANSFER_WRITE_BIT});
    const VkImageSubresourceLayers layers{VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    if (images_->format() == target.color().desc().format) {
        VkImageCopy region{layers, {0, 0, 0}, layers, {0, 0, 0}, {extent.width, extent.height, 1}};
        vkCmdCopyImage(cmd, target.color().handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    } else {
        // Same size, other channel order: a nearest-filtered blit swizzles
        // and leaves the sRGB bytes as they are.
        const VkOffset3D corner{int32_t(extent.width), int32_t(extent.height), 1};
        VkImageBlit region{layers, {{0, 0, 0}, corner}, layers, {{0, 0, 0}, corner}};
        vkCmdBlitImage(cmd, target.color().handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image,
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region, VK_FILTER_NEAREST);
    }
    VkImageLayout layout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT;
    VkAccessFlags2 access = VK_ACCESS_2_TRANSFER_WRITE_BIT;

    if (overlay) {
        engine::imageBarrier(cmd, {image, layout, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, stage, access,
                                   VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                                   VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
        VkRenderPassBeginInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
        pass.renderPass = renderPass_.get();
        pass.framebuffer = framebuffers_[imageIndex_].get();
        pass.renderArea = {{0, 0}, extent};
        vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
        overlay(cmd);
        vkCmdEndRenderPass(cmd);
        layout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
        access = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
    }

    if (readBack) {
        slot.readback = std::make_unique<engine::Readback>(context_, extent.width, extent.height);
        if (images_->readable()) {
            engine::imageBarrier(cmd, {image, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, stage, access,
                                       VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
            slot.readback->record(cmd, image);
            layout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
            stage = VK_PIPELINE_STAGE_2_COPY_BIT;
            access = VK_ACCESS_2_NONE;  // a read leaves nothing to make available
        } else {
            slot.readback->record(cmd, target.color().handle());  // still a transfer source
        }
    }

    const SwapStatus status = images_->finish(frames_, imageIndex_, {layout, stage, access}, slot.acquired.get(),
                                              rendered_[imageIndex_].get());
    // A new window size is noticed here too: not every platform reports it
    // as out of date. (Against the size the swapchain was made for, not its
    // extent, which the surface may fix at something else.)
    if (status != SwapStatus::Ok || window_.framebufferSize() != sizeAtRecreation_) stale_ = true;
}

}  // namespace viewer
