#include "options.h"

#include <algorithm>
#include <cstdlib>

namespace {

// REFLECT_SHARED_ASSETS, else ../shared/assets beside the source tree, where
// the tests look too. The program is a developer's tool, not installed, so
// the source folder it was built from is where it looks.
std::filesystem::path defaultAssets() {
    if (const char* assets = std::getenv("REFLECT_SHARED_ASSETS"); assets && *assets) return assets;
    return (std::filesystem::path(REFLECT_SOURCE_DIR) / ".." / "shared" / "assets").lexically_normal();
}

std::vector<std::string> parseSceneList(const std::string& option, const std::string& text) {
    std::vector<std::string> wanted;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t comma = std::min(text.find(',', start), text.size());
        const std::string name = text.substr(start, comma - start);
        const auto& known = sceneNames();
        if (std::find(known.begin(), known.end(), name) == known.end()) {
            std::string names;
            for (const std::string& k : known) names += (names.empty() ? "" : ", ") + k;
            throw cli::UsageError(option + " expects scenes among " + names + ", not '" + name + "'");
        }
        wanted.push_back(name);
        start = comma + 1;
    }
    // The fixed order, each scene once, whatever order the list gave.
    std::vector<std::string> ordered;
    for (const std::string& name : sceneNames())
        if (std::find(wanted.begin(), wanted.end(), name) != wanted.end()) ordered.push_back(name);
    return ordered;
}

}  // namespace

const std::vector<std::string>& sceneNames() {
    static const std::vector<std::string> names = {"default", "helmet", "mesh100k", "probes16", "walker", "walker150k"};
    return names;
}

BenchmarkOptions parseOptions(int argc, char** argv) {
    BenchmarkOptions o;
    o.scenes = sceneNames();
    o.assets = defaultAssets();
    cli::forEachArgument(argc, argv, [&](const std::string& arg, const std::function<std::string()>& value) {
        if (arg == "-h" || arg == "--help") o.help = true;
        else if (arg == "--width") o.width = uint32_t(cli::parseInt(arg, value(), 16, 8192));
        else if (arg == "--height") o.height = uint32_t(cli::parseInt(arg, value(), 16, 8192));
        else if (arg == "--frames") o.frames = uint32_t(cli::parseInt(arg, value(), 1, 100000));
        else if (arg == "--aa") {
            const std::string name = value();
            const auto& names = cli::antiAliasingNames();
            const auto found = std::find_if(names.begin(), names.end(), [&](const auto& n) { return n.first == name; });
            if (found == names.end()) throw cli::UsageError("--aa: unknown mode '" + name + "' (see --help)");
            o.antiAliasing = found->second;
        }
        else if (arg == "--scenes") o.scenes = parseSceneList(arg, value());
        else if (arg == "--deformation")
            o.deformation = cli::parseChoice(
                arg, value(),
                std::map<std::string, engine::DeformationStage>{{"compute", engine::DeformationStage::ComputePass},
                                                                {"vertex", engine::DeformationStage::VertexShader}});
        else if (arg == "--detail-pixels") {
            o.detailPixels = cli::parseFloat(arg, value());
            if (!(o.detailPixels >= 0.0f && o.detailPixels <= 100.0f))
                throw cli::UsageError("--detail-pixels: must be 0 to 100");
        }
        else if (arg == "--json") o.json = value();
        else if (arg == "--images") o.images = value();
        else if (arg == "--assets") o.assets = value();
        else if (arg == "--validate") o.validate = true;
        else return false;
        return true;
    });
    return o;
}

const std::string& usageText() {
    static const std::string text = R"(usage: reflect-frame-benchmark [--scenes a,b] [--frames N] [--width N --height N] [--json FILE]

Renders each scene's frames in this one process, as reflect-render records
them, and prints the median GPU time of each phase, the CPU time to record a
frame, the frame from submission to fence, the time to the first frame and
the memory, each beside a minimal reference drawn in the same run from the
same draw lists (a constant colour; a naive shader with naive probe captures).

  --scenes LIST          among default, helmet, mesh100k, probes16, walker and
                         walker150k (default: all; the helmet is skipped when
                         the shared assets are absent). The walkers walk: the
                         committed scene, and its character eight times as
                         finely tessellated
  --deformation WHERE    where skins are posed, as reflect-render's option:
                         compute (default) or vertex (the reference then draws
                         the rest pose)
  --frames N             frames measured per scene (default 30)
  --width N, --height N  frame size in pixels (default 1280x720)
  --aa MODE              the renderer's anti-aliasing, as --aa of reflect-render
                         (default fxaa, the viewer's; the reference draws one
                         sample and no post pass)
  --detail-pixels PX     give the scenes' meshes levels of detail, and draw the
                         coarsest that strays at most PX pixels, as the
                         viewer's main pass does while it draws at a reduced
                         scale (default 0: the full meshes; the reference
                         always draws the full meshes)
  --json FILE            also write every figure to FILE as JSON
  --images DIR           write each scene's last frame and its naive reference
                         frame to DIR as PNG
  --assets DIR           the shared assets folder (default: $REFLECT_SHARED_ASSETS,
                         else ../shared/assets beside the source tree)
  --validate             Vulkan validation on; exit 3 if it reported anything
  -h, --help             this text
)";
    return text;
}
