#pragma once
// What render and viewer both say about their files: whether an image can
// be written where asked, before any work is done; and what was not quite
// right in a scene just loaded.

#include <filesystem>

#include "reflect/scene/scene.h"

namespace cli {

// Throws engine::Error (one line, naming `path`) where writeImage could not
// write it (engine::imageTargetProblem), before any work is done.
void requireWritableImage(const std::filesystem::path& path);
// Likewise for a file of any other kind (engine::fileTargetProblem).
void requireWritableFile(const std::filesystem::path& path);

// The loader's warnings, and the lights beyond those the renderer shades,
// one "warning: ..." line each on stderr.
void printSceneWarnings(const engine::Scene& scene);

}  // namespace cli
