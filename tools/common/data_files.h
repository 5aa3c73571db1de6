#pragma once
// Where the programs find their data: the folder REFLECT_DATA_DIR names, else
// share/reflect beside the folder the program is in (bin/), in the build tree
// as in an installed one. No path of the machine that built them is compiled in.

#include <filesystem>

namespace cli {

std::filesystem::path dataDirectory();

// The project's default scene; throws engine::Error, saying where it looked,
// when it is not there.
std::filesystem::path defaultScenePath();

}  // namespace cli
