#include "upload/shared_variants.h"

namespace engine {
namespace {

struct Group {
    MaterialVariant variant;  // textures: filled in at the end, from `keys`
    std::array<std::optional<TextureKey>, gpu::kTextureSlots> keys;
    int32_t unsampled = 0;  // the members' MaterialTextures::unsampled
};

bool sameApartFromTextures(MaterialVariant a, MaterialVariant b) {
    a.textures = b.textures = 0;
    return a == b;
}

// Whether `m` and the group's materials can all bind their textures or
// stand-ins to one pipeline without a second shader key.
bool agrees(const Group& group, const MaterialTextures& m) {
    if (!sameApartFromTextures(group.variant, m.variant)) return false;
    for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot) {
        const bool unsampledHere = (m.unsampled | group.unsampled) & (1 << slot);
        if (unsampledHere && (m.sampled[slot] || group.keys[slot])) return false;
        const std::optional<TextureKey>& mine = m.sampled[slot];
        const std::optional<TextureKey>& theirs = group.keys[slot];
        if (mine && theirs && *mine != *theirs) return false;
        // The side that lacks the texture samples a stand-in of the other's key.
        if (mine.has_value() != theirs.has_value() && !(mine ? *mine : *theirs).likeStandIn()) return false;
    }
    return true;
}

}  // namespace

std::vector<SharedVariant> shareVariants(std::span<const MaterialTextures> materials) {
    std::vector<Group> groups;
    std::vector<size_t> groupOf;
    for (const MaterialTextures& m : materials) {
        size_t g = 0;
        while (g < groups.size() && !agrees(groups[g], m)) ++g;
        if (g == groups.size()) groups.push_back({m.variant, {}, 0});
        groups[g].unsampled |= m.unsampled;
        for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot)
            if (m.sampled[slot]) groups[g].keys[slot] = m.sampled[slot];
        groupOf.push_back(g);
    }

    std::vector<SharedVariant> shared;
    for (size_t i = 0; i < materials.size(); ++i) {
        const Group& group = groups[groupOf[i]];
        SharedVariant s{group.variant, {}};
        s.variant.textures = 0;
        for (uint32_t slot = 0; slot < gpu::kTextureSlots; ++slot) {
            if (!group.keys[slot]) continue;
            s.variant.textures |= 1 << slot;
            if (!materials[i].sampled[slot]) s.standInSamplers[slot] = group.keys[slot]->sampler;
        }
        shared.push_back(s);
    }
    return shared;
}

}  // namespace engine
