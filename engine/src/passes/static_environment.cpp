#include "passes/static_environment.h"

#include <algorithm>

#include "reflect/vulkan/context.h"

namespace engine {

StaticEnvironment::StaticEnvironment(const Context& context, uint32_t framesInFlight)
    : context_(context), framesInFlight_(framesInFlight), layout_(createEnvironmentSetLayout(context.device())) {}

void StaticEnvironment::setPanorama(const RadianceImage& panorama, uint32_t cubeSize) {
    panorama_ = std::make_unique<CubeFaces>(cubeFromPanorama(panorama, cubeSize));
    use(std::make_unique<GpuEnvironment>(context_, *panorama_, filter_));
}

void StaticEnvironment::prepare(const RenderSettings& settings) {
    // The gradient's cube map is remade only when its colours change; its
    // intensity scales the environment as the shaders sample it.
    SkyGradient colours = settings.sky;
    colours.intensity = 1.0f;
    const bool refilter = settings.environmentFilter != filter_ || settings.environmentMap != map_;
    filter_ = settings.environmentFilter;
    map_ = settings.environmentMap;
    if (panorama_) {
        if (refilter) use(std::make_unique<GpuEnvironment>(context_, *panorama_, filter_));
    } else if (!current_.environment || !(sky_ == colours) || refilter) {
        use(std::make_unique<GpuEnvironment>(context_, cubeFromSky(colours, 64), filter_));
        sky_ = colours;
    }
    scale_ = settings.environment ? settings.sky.intensity : 0.0f;
}

void StaticEnvironment::recordResample(VkCommandBuffer cmd, const ResamplePass& resample, const glm::mat4& frame) {
    if (!current_.atlas || (current_.resampled && !current_.atlas->followsCamera())) return;
    resample.record(cmd, *current_.atlas, frame);
    current_.resampled = true;
}

void StaticEnvironment::releaseUnused(uint32_t slot) {
    for (Bound& bound : retired_) bound.slotsToRecord &= ~(1u << slot);
    std::erase_if(retired_, [](const Bound& bound) { return bound.slotsToRecord == 0; });
}

void StaticEnvironment::use(std::unique_ptr<GpuEnvironment> environment) {
    Bound bound;
    if (map_ != EnvironmentMap::Cube)
        bound.atlas = std::make_unique<EnvironmentAtlas>(context_, map_, environment->image(), environment->sampler());
    bound.binding = std::make_unique<EnvironmentBinding>(context_, layout_.get());
    bound.binding->bind(context_.device(), environment->image(), bound.atlas.get(), environment->sampler());
    bound.environment = std::move(environment);
    ++generation_;
    // The frames in flight may read the old one until each of their slots
    // has been recorded again.
    if (current_.environment) {
        current_.slotsToRecord = (1u << framesInFlight_) - 1;
        retired_.push_back(std::move(current_));
    }
    current_ = std::move(bound);
}

}  // namespace engine
