#pragma once
// reflect-render --reference: the image just written, compared with a
// reference image (as F3D's --reference does).

#include <filesystem>

#include "options.h"
#include "reflect/image/image_io.h"

// Throws, before any work, cli::UsageError when --reference names the
// output itself, engine::Error when it names no file.
void requireReadableReference(const RenderOptions& options, const std::filesystem::path& output);

// Without --reference, 0. With it, prints the difference on one line; above
// --reference-threshold it writes the heat map beside the output
// (OUT.diff.png) and returns 1, else 0.
int checkAgainstReference(const RenderOptions& options, const engine::Pixels& pixels,
                          const std::filesystem::path& output);
