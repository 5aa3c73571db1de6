#include "report.h"

#include <fstream>
#include <optional>

#include "reflect/base/error.h"

namespace {

std::string formatted(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof(text), format, value);
    return text;
}

std::string ratioText(std::optional<double> r) { return r ? formatted("%.2f", *r) : std::string("-"); }

// Without probes there is no capture to compare, only timer noise.
std::optional<double> captureRatio(const SceneFigures& f) {
    return f.probes > 0 ? ratio(f.gpuProbesMs, f.referenceCaptureMs) : std::nullopt;
}

// One row: what, ours, the reference's, which reference, the ratio.
void row(FILE* to, const char* what, double ours, double reference, const char* which, std::optional<double> r) {
    std::fprintf(to, "  %-28s %10.2f %12.2f  %-17s %8s\n", what, ours, reference, which, ratioText(r).c_str());
}

std::string jsonNumber(double value) { return formatted("%.3f", value); }
std::string jsonNumber(std::optional<double> value) { return value ? jsonNumber(*value) : std::string("null"); }

// A string as JSON writes it; the names here are plain, but a reason for a
// skip may hold a path.
std::string jsonString(const std::string& text) {
    std::string quoted = "\"";
    for (char c : text) {
        if (c == '"' || c == '\\') quoted += '\\';
        if (static_cast<unsigned char>(c) < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof(escaped), "\\u%04x", static_cast<unsigned char>(c));
            quoted += escaped;
            continue;
        }
        quoted += c;
    }
    return quoted + "\"";
}

std::string members(const std::vector<std::pair<std::string, std::string>>& fields, const std::string& indent) {
    std::string text = "{\n";
    for (size_t i = 0; i < fields.size(); ++i)
        text += indent + "  " + jsonString(fields[i].first) + ": " + fields[i].second + (i + 1 < fields.size() ? ",\n" : "\n");
    return text + indent + "}";
}

std::string sceneJson(const SceneFigures& f, const std::string& indent) {
    const std::string inner = indent + "  ";
    const std::string reference = members({{"constant_main_ms", jsonNumber(f.referenceConstantMs)},
                                           {"naive_main_ms", jsonNumber(f.referenceNaiveMs)},
                                           {"naive_capture_ms", jsonNumber(f.referenceCaptureMs)},
                                           {"naive_frame_ms", jsonNumber(f.referenceFrameMs)},
                                           {"naive_frame_gpu_ms", jsonNumber(f.referenceFrameGpuMs)}},
                                          inner);
    const std::string ratios =
        members({{"main_to_naive_main", jsonNumber(ratio(f.gpuMainMs, f.referenceNaiveMs))},
                 {"main_to_constant_main", jsonNumber(ratio(f.gpuMainMs, f.referenceConstantMs))},
                 {"probes_to_naive_capture", jsonNumber(captureRatio(f))},
                 {"frame_to_naive_frame", jsonNumber(ratio(f.frameMs, f.referenceFrameMs))},
                 {"gpu_frame_to_naive_frame_gpu", jsonNumber(ratio(f.gpuFrameMs, f.referenceFrameGpuMs))}},
                inner);
    const std::string firstFrame = members({{"total_ms", jsonNumber(f.firstFrameMs)},
                                            {"load_ms", jsonNumber(f.loadMs)},
                                            {"renderer_ms", jsonNumber(f.rendererMs)},
                                            {"upload_ms", jsonNumber(f.uploadMs)},
                                            {"warm_ms", jsonNumber(f.warmMs)},
                                            {"render_ms", jsonNumber(f.renderMs)}},
                                           inner);
    const std::string memory = members({{"peak_resident_mb", jsonNumber(f.peakResidentMb)},
                                        {"peak_since_run_start", f.peakSinceStart ? "true" : "false"},
                                        {"resident_growth_mb", jsonNumber(f.residentGrowthMb)}},
                                       inner);
    return members({{"triangles", std::to_string(f.triangles)},
                    {"probes", std::to_string(f.probes)},
                    {"probe_size", std::to_string(f.probeSize)},
                    {"cpu_record_ms", jsonNumber(f.cpuRecordMs)},
                    {"frame_ms", jsonNumber(f.frameMs)},
                    {"gpu_frame_ms", jsonNumber(f.gpuFrameMs)},
                    {"gpu_deform_ms", jsonNumber(f.gpuDeformMs)},
                    {"gpu_probes_ms", jsonNumber(f.gpuProbesMs)},
                    {"gpu_main_ms", jsonNumber(f.gpuMainMs)},
                    {"gpu_post_ms", jsonNumber(f.gpuPostMs)},
                    {"gpu_other_ms", jsonNumber(f.gpuOtherMs)},
                    {"readback_ms", jsonNumber(f.readbackMs)},
                    {"gpu_readback_ms", jsonNumber(f.gpuReadbackMs)},
                    {"first_frame", firstFrame},
                    {"reference", reference},
                    {"ratios", ratios},
                    {"memory", memory}},
                   indent);
}

}  // namespace

void printScene(FILE* to, const SceneFigures& f) {
    std::fprintf(to, "\n%s: %zu triangles, %u probe(s) of %u; first frame %.0f ms (load %.0f, renderer %.0f, upload %.0f, "
                     "warm-up %.0f, frame and readback %.0f)\n",
                 f.name.c_str(), f.triangles, f.probes, f.probeSize, f.firstFrameMs, f.loadMs, f.rendererMs, f.uploadMs,
                 f.warmMs, f.renderMs);
    std::fprintf(to, "  %-28s %10s %12s  %-17s %8s\n", "median", "ours ms", "reference ms", "reference", "ratio");
    std::fprintf(to, "  %-28s %10.2f\n", "deformation pass (GPU)", f.gpuDeformMs);
    row(to, "probe captures (GPU)", f.gpuProbesMs, f.referenceCaptureMs, "naive captures", captureRatio(f));
    row(to, "main pass (GPU)", f.gpuMainMs, f.referenceNaiveMs, "naive shading", ratio(f.gpuMainMs, f.referenceNaiveMs));
    row(to, "", f.gpuMainMs, f.referenceConstantMs, "constant colour", ratio(f.gpuMainMs, f.referenceConstantMs));
    std::fprintf(to, "  %-28s %10.2f\n", "post pass (GPU)", f.gpuPostMs);
    std::fprintf(to, "  %-28s %10.2f\n", "rest of the frame (GPU)", f.gpuOtherMs);
    row(to, "frame (GPU)", f.gpuFrameMs, f.referenceFrameGpuMs, "naive frame",
        ratio(f.gpuFrameMs, f.referenceFrameGpuMs));
    row(to, "frame (submit to fence)", f.frameMs, f.referenceFrameMs, "naive frame", ratio(f.frameMs, f.referenceFrameMs));
    std::fprintf(to, "  %-28s %10.2f\n", "CPU record", f.cpuRecordMs);
    std::fprintf(to, "  %-28s %10.2f  (GPU %.2f)\n", "readback (submit to fence)", f.readbackMs, f.gpuReadbackMs);
    if (f.peakResidentMb)
        std::fprintf(to, "  memory: peak %.0f MB resident%s, %+.0f MB more resident after the frames than before the load\n",
                     *f.peakResidentMb, f.peakSinceStart ? " (since the run began)" : "",
                     f.residentGrowthMb.value_or(0.0));
}

void printSummary(FILE* to, const std::vector<SceneFigures>& scenes) {
    std::fprintf(to, "\n%-10s %9s %9s %6s   %9s %9s %6s %9s %6s   %9s %9s %6s   %9s %8s\n", "scene", "frame", "naive", "ratio",
                 "main", "naive", "ratio", "constant", "ratio", "probes", "naive", "ratio", "1st frame", "peak MB");
    for (const SceneFigures& f : scenes)
        std::fprintf(to, "%-10s %9.1f %9.1f %6s   %9.1f %9.1f %6s %9.1f %6s   %9.1f %9.1f %6s   %9.0f %8.0f\n",
                     f.name.c_str(), f.frameMs, f.referenceFrameMs, ratioText(ratio(f.frameMs, f.referenceFrameMs)).c_str(),
                     f.gpuMainMs, f.referenceNaiveMs, ratioText(ratio(f.gpuMainMs, f.referenceNaiveMs)).c_str(),
                     f.referenceConstantMs, ratioText(ratio(f.gpuMainMs, f.referenceConstantMs)).c_str(), f.gpuProbesMs,
                     f.referenceCaptureMs, ratioText(captureRatio(f)).c_str(), f.firstFrameMs,
                     f.peakResidentMb.value_or(0.0));
}

void writeJson(const std::filesystem::path& path, const RunInfo& run, const std::vector<SceneFigures>& scenes,
               const SkippedScenes& skipped) {
    std::vector<std::pair<std::string, std::string>> sceneMembers, skippedMembers;
    for (const SceneFigures& f : scenes) sceneMembers.push_back({f.name, sceneJson(f, "    ")});
    for (const auto& [name, why] : skipped) skippedMembers.push_back({name, jsonString(why)});
    const std::string document = members({{"device", jsonString(run.device)},
                                          {"width", std::to_string(run.width)},
                                          {"height", std::to_string(run.height)},
                                          {"frames", std::to_string(run.frames)},
                                          {"samples", std::to_string(run.samples)},
                                          {"anti_aliasing", jsonString(run.antiAliasing)},
                                          {"scenes", members(sceneMembers, "  ")},
                                          {"skipped", members(skippedMembers, "  ")}},
                                         "");
    std::ofstream file(path);
    file << document << "\n";
    file.close();
    if (!file) throw engine::Error("cannot write " + path.string());
}
