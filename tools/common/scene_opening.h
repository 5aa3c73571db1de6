#pragma once
// How render and viewer open a scene, the same way: the file the command line
// names or the default scene; loaded, with its warnings said; uploaded, with
// its probes chosen (and said when some objects get none); and what a run
// with --validate that saw validation messages exits with.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "common/scene_options.h"
#include "reflect/passes/live_scene.h"
#include "reflect/scene/probe_sites.h"
#include "reflect/scene/scene.h"

namespace engine {
class Context;
}  // namespace engine

namespace cli {

// The scene the options name, else the project's default scene.
std::filesystem::path scenePath(const SceneOptions& options);

// Loads a scene (the file's scene `sceneIndex`, or its default; external
// files only from its folder where `confineFiles`); its warnings go to
// stderr, one "warning: ..." line each.
engine::Scene readScene(const std::filesystem::path& path, std::optional<int> sceneIndex = std::nullopt,
                        bool confineFiles = false);

// The animation --animation names in a loaded scene: engine::kAllAnimations
// for "all", else the index of the animation with that index or name. Throws
// engine::Error, naming the file and its animations, when there is none.
int chooseAnimation(const engine::Scene& scene, const std::filesystem::path& path, const std::string& which);

// A name from a file, for a one-line message: quoted, control characters
// replaced, long names cut short.
std::string quotedName(const std::string& name);

// Gives the scene's primitives the materials of the variant `name` (empty:
// none). Throws engine::Error, naming the file's variants, when it has none
// of that name or index.
void applyVariant(engine::Scene& scene, const std::filesystem::path& path, const std::string& name);

// Uploads a loaded scene and chooses its probes; when more objects want one
// than there can be, says so on stderr. Warming up is the caller's.
std::unique_ptr<engine::LiveScene> uploadScene(const engine::Context& context, engine::Scene scene,
                                               const engine::GpuSceneOptions& upload,
                                               const engine::ProbeOptions& probes);

// 3, after one line on stderr, when validation was asked for and saw
// warnings or errors; else 0.
int validationExitStatus(const engine::Context& context, bool validate, const char* program);

}  // namespace cli
