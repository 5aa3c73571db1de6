#include "passes/main_pass.h"

#include <algorithm>

#include "passes/pass_uniforms.h"
#include "reflect/passes/live_scene.h"
#include "reflect/passes/render_target.h"
#include "reflect/vulkan/commands.h"

namespace engine {
namespace {

// Earlier reads of the result (readback, blit, the post pass) finish before
// it is written again; the other attachments' contents are not kept between
// frames.
void beginAttachments(VkCommandBuffer cmd, const RenderTarget& target, const GpuImage& result) {
    imageBarrier(cmd, {result.handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT |
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                       VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT});
    if (target.samples() != VK_SAMPLE_COUNT_1_BIT)
        imageBarrier(cmd, {target.multisampled().handle(), VK_IMAGE_LAYOUT_UNDEFINED,
                           VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT});
    imageBarrier(cmd, {target.depth().handle(), VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                       VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                       {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1}});
}

// The scene's material variants, and with reflections on its probe owners'
// as they reflect their probes (or all of them, without probe owners'
// pipelines: RenderSettings::probeOwnerPipelines).
std::vector<MaterialVariant> mainPassVariants(const LiveScene& live, const RenderSettings& settings) {
    std::vector<MaterialVariant> variants = live.gpu().materialVariants();
    const bool reflections = settings.reflections && live.probeCount() > 0;
    if (reflections && !settings.probeOwnerPipelines) {
        for (MaterialVariant& v : variants) v.reflectsProbe = true;
        return variants;
    }
    const Scene& scene = live.scene();
    for (uint32_t probe = 0; reflections && probe < live.probeCount(); ++probe) {
        const MeshInstance& owner = scene.meshInstances[live.probeOwner(probe)];
        for (const Primitive& primitive : scene.meshes[owner.mesh].primitives) {
            MaterialVariant v = live.gpu().materialVariant(primitive.material);
            v.reflectsProbe = true;
            variants.push_back(v);
        }
    }
    std::sort(variants.begin(), variants.end());
    variants.erase(std::unique(variants.begin(), variants.end()), variants.end());
    return variants;
}

}  // namespace

MainPass::MainPass(VkDevice device, VkPipelineLayout layout, VkFormat colorFormat, VkSampleCountFlagBits samples)
    : device_(device), layout_(layout), colorFormat_(colorFormat), samples_(samples) {}

const PassPipelines& MainPass::pipelines(const RenderSettings& settings, const LiveScene& scene) {
    const ShadingVariant variant{int32_t(settings.debugView), int32_t(settings.tonemap),
                                 scene.gpu().deformsInVertexShader(), int32_t(settings.environmentMap)};
    auto found = pipelines_.find(variant);
    if (found == pipelines_.end())
        found = pipelines_.emplace(variant, createPassPipelines(device_, layout_, colorFormat_, samples_, variant)).first;
    addMeshPipelines(found->second, device_, layout_, colorFormat_, samples_, variant,
                     mainPassVariants(scene, settings));
    return found->second;
}

void MainPass::record(VkCommandBuffer cmd, const FrameInputs& frame, const RenderTarget& target, LiveScene& scene,
                      bool probeReflections, const DrawPolicy& policy) {
    const View& view = *frame.view;
    gpu::FrameUniforms uniforms = frameUniforms(scene.scene(), view, view, *frame.settings, frame.environment, false);
    for (uint32_t probe = 0; probe < scene.probeCount(); ++probe) {
        gpu::ProbeBox& box = uniforms.probeBoxes[probe];
        box.centre = scene.probeCentre(probe);
        box.sharpestLevel = float(scene.probeSchedule().coarsestLevel(probe));
        if (const std::optional<Bounds>& room = scene.probeBox(probe)) {
            box.bounded = 1;
            box.boxMin = room->min;
            box.boxMax = room->max;
        }
    }
    scene.uniforms().write(frame.slot, PassUniforms::kMainPass, uniforms);
    const VkExtent2D drawn = target.drawnExtent(frame.settings->resolutionScale);
    DrawPolicy detailed = policy;
    detailed.detail = detailLimit(frame.settings->levelOfDetailPixels, view.projection, drawn.height);
    const DrawList draws = buildDrawList(scene.scene(), view.projection * view.view, view.view, detailed);

    // With a post filter, the main pass draws the scene image for it.
    const bool filtered = target.postFilter() != PostFilter::None;
    const GpuImage& result = filtered ? target.scene() : target.color();
    beginAttachments(cmd, target, result);
    const bool msaa = target.samples() != VK_SAMPLE_COUNT_1_BIT;
    ScenePass pass{};
    pass.pipelines = &pipelines(*frame.settings, scene);
    pass.color = msaa ? target.multisampled().view() : result.view();
    pass.resolve = msaa ? result.view() : VK_NULL_HANDLE;
    pass.depth = target.depth().view();
    pass.width = drawn.width;
    pass.height = drawn.height;
    pass.uniforms = PassUniforms::kMainPass;
    pass.mirrored = false;
    pass.probeReflections = probeReflections;
    recordScenePass(cmd, frame, pass, draws, scene);

    if (filtered)
        imageBarrier(cmd, {result.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    else
        imageBarrier(cmd, {result.handle(), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                           VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                           VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT});
}

}  // namespace engine
