// reflect-benchmark: runs the render tool several times as a user would
// (start to image on disk) and prints the median of each phase and of the
// wall-clock time; with --baseline, runs that command as often, interleaved,
// and prints the ratio, so that both see the same machine load.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace {

// One shell word, whatever it contains.
std::string shellQuoted(const std::string& word) {
    std::string quoted = "'";
    for (char c : word) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

void printUsage(FILE* to) {
    std::fprintf(to,
                 "usage: reflect-benchmark [--runs N] [--baseline 'COMMAND'] -- RENDER [ARGS...]\n"
                 "Runs RENDER ARGS... N times (default 5) and prints medians; with --baseline,\n"
                 "runs COMMAND as often, interleaved, and prints the ratio of the wall times.\n");
}

struct Run {
    double wallMs = 0.0;
    std::map<std::string, double> phasesMs;
};

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// Runs a shell command, returning its wall time and what it printed.
Run runCommand(const std::string& command, bool parsePhases) {
    Run run;
    auto start = std::chrono::steady_clock::now();
    FILE* pipe = popen((command + " 2>&1").c_str(), "r");
    if (!pipe) {
        std::fprintf(stderr, "reflect-benchmark: cannot run %s\n", command.c_str());
        std::exit(1);
    }
    std::string output;
    char buffer[4096];
    while (size_t n = std::fread(buffer, 1, sizeof(buffer), pipe)) output.append(buffer, n);
    int status = pclose(pipe);
    run.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::fprintf(stderr, "reflect-benchmark: '%s' failed:\n%s", command.c_str(), output.c_str());
        std::exit(1);
    }
    if (parsePhases) {
        // The render tool's timing line: "... | load 12 ms, upload 3 ms, ...".
        static const std::regex phase(R"(([a-z]+) ([0-9.]+) ms)");
        for (std::sregex_iterator it(output.begin(), output.end(), phase), end; it != end; ++it)
            run.phasesMs[(*it)[1]] = std::stod((*it)[2]);
    }
    return run;
}

}  // namespace

int main(int argc, char** argv) {
    int runs = 5;
    std::string baseline;
    std::string renderCommand;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        if (arg == "-h" || arg == "--help") {
            printUsage(stdout);
            return 0;
        } else if (arg == "--runs" && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
        else if (arg == "--baseline" && i + 1 < argc) baseline = argv[++i];
        else if (arg == "--") {
            for (++i; i < argc; ++i) renderCommand += (renderCommand.empty() ? "" : " ") + shellQuoted(argv[i]);
        } else {
            printUsage(stderr);
            return 2;
        }
    }
    if (renderCommand.empty()) {
        std::fprintf(stderr, "reflect-benchmark: no render command given (see --help)\n");
        return 2;
    }

    std::vector<Run> renders, baselines;
    runCommand(renderCommand, true);  // warms the file cache and Mesa's shader cache
    if (!baseline.empty()) runCommand(baseline, false);
    for (int i = 0; i < runs; ++i) {
        renders.push_back(runCommand(renderCommand, true));
        if (!baseline.empty()) baselines.push_back(runCommand(baseline, false));
    }

    std::map<std::string, std::vector<double>> phases;
    std::vector<double> wall, baselineWall;
    for (const Run& r : renders) {
        wall.push_back(r.wallMs);
        for (const auto& [name, ms] : r.phasesMs) phases[name].push_back(ms);
    }
    for (const Run& r : baselines) baselineWall.push_back(r.wallMs);

    std::printf("render, median of %d runs:", runs);
    for (const auto& [name, values] : phases) std::printf(" %s %.0f ms,", name.c_str(), median(values));
    std::printf(" wall %.0f ms (min %.0f, max %.0f)\n", median(wall), *std::min_element(wall.begin(), wall.end()),
                *std::max_element(wall.begin(), wall.end()));
    if (!baseline.empty())
        std::printf("baseline, median of %d runs: wall %.0f ms; baseline / render = %.2f\n", runs, median(baselineWall),
                    median(baselineWall) / median(wall));
    return 0;
}
