#include "options.h"

RenderOptions parseOptions(int argc, char** argv) {
    RenderOptions o;
    cli::SceneOptionParser shared(o.scene);
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc || argv[i + 1][0] == '\0') throw cli::UsageError(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "-h" || arg == "--help") o.help = true;
        else if (arg == "--version") o.version = true;
        else if (arg == "-o" || arg == "--output") o.output = value();
        else if (arg == "--dump-probe") o.dumpProbe = value();
        else if (arg == "--dump-environment") o.dumpEnvironment = value();
        else if (!shared.parse(arg, value)) throw cli::UsageError("unknown option " + arg + " (see --help)");
    }
    shared.finish();
    return o;
}

const std::string& usageText() {
    static const std::string text = std::string(R"(usage: render [SCENE.gltf|SCENE.glb] [-o OUT.png] [options]

Renders a glTF 2.0 scene to an image, without a window. With no scene, renders
the project's default scene.

  -o, --output FILE      image to write (default: the scene's name + .png);
                         the format follows the extension (.png, .jpg, .tif)
  --width N, --height N  output size in pixels (default 1280x720)
)") + cli::sceneOptionsUsage() +
                                    R"(
Looking at what the probes saw:
  --dump-probe FILE      write the first probe's six faces as a labelled cross
                         (the environment's when no probe is live)
  --dump-environment FILE  the static environment's cube map, likewise
  -h, --help             this text
  --version              the version
)";
    return text;
}
