#include "timing_setup.h"

#include <cmath>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bvhsim/timing/simulate.h"

namespace bvhsim::cli {

void add_timing_options(OptionParser& options, bool allow_off) {
    options.value("timing-config", "F",
                  "timing model configuration (JSON; default: RDNA2-like, "
                  "isa_model/timing/rdna2_default.json)");
    options.value("gpu-scale", "auto|F",
                  "fraction of the GPU modeled: auto (default) sizes it so that a dispatch fills "
                  "it as a 1920x1080 frame fills the full GPU; 1 = the full GPU");
    if (allow_off) {
        options.flag("no-timing", "skip the timing model (no modeled cycles)");
        options.flag("sensitivity",
                     "also time exact and LOD with each assumed timing parameter at the ends of "
                     "its range (the band of relative cycles)");
    }
}

double parse_gpu_scale(const std::string& text) {
    if (text == "auto") return timing::kGpuScaleAuto;
    size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || !std::isfinite(value) || !(value > 0.0) || value > 64.0)
        throw UsageError("--gpu-scale must be auto or a number in (0, 64], got '" + text + "'");
    return value;
}

timing::TimingConfig load_timing_config(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw UsageError("--timing-config: cannot open '" + path + "'");
    try {
        return timing::TimingConfig::from_json(nlohmann::json::parse(in));
    } catch (const nlohmann::json::exception& error) {
        throw UsageError("--timing-config " + path + ": not valid JSON (" + error.what() + ")");
    } catch (const std::invalid_argument& error) {
        throw UsageError("--timing-config " + path + ": " + error.what());
    }
}

std::optional<timing::TimingConfig> timing_from(const OptionParser& options) {
    if (options.declares("no-timing") && options.flag_set("no-timing")) return std::nullopt;
    timing::TimingConfig config;
    if (options.has("timing-config")) config = load_timing_config(options.get("timing-config"));
    // --gpu-scale wins over the file's gpu.scale; without either it is "auto".
    if (options.has("gpu-scale")) config.gpu_scale = parse_gpu_scale(options.get("gpu-scale"));
    return config;
}

void append_block_streams(timing::InstructionStreams& streams, const traces::TraceBlock& block) {
    if (streams.offsets.empty()) streams.offsets.push_back(0);
    size_t next_read = 0;
    for (size_t i = 0; i + 1 < block.stream_offsets.size(); ++i) {
        streams.node_pointers.insert(
            streams.node_pointers.end(),
            block.stream_pointers.begin() + static_cast<ptrdiff_t>(block.stream_offsets[i]),
            block.stream_pointers.begin() + static_cast<ptrdiff_t>(block.stream_offsets[i + 1]));
        if (next_read < block.range_reads.size() && block.range_reads[next_read].ray == i)
            streams.node_pointers.push_back(block.range_reads[next_read++].pointer);
        streams.offsets.push_back(streams.node_pointers.size());
    }
    for (const auto& ray : block.rays) streams.lod = streams.lod || (ray.flags & BVH_RAY_LOD) != 0;
}

void TraceFrameBuilder::add(const traces::TraceBlock& block) {
    if (m_ray_type != "all" && block.ray_type != m_ray_type) return;
    if (!m_have_dispatch || block.dispatch != m_dispatch) m_frame.emplace_back();
    m_have_dispatch = true;
    m_dispatch = block.dispatch;
    append_block_streams(m_frame.back(), block);
}

std::vector<timing::InstructionStreams> trace_frame(const std::string& path,
                                                    const std::string& ray_type) {
    traces::TraceReader reader(path);
    traces::TraceBlock block;
    TraceFrameBuilder builder(ray_type);
    while (reader.next(block)) builder.add(block);
    if (builder.frame().empty())
        throw UsageError("the trace '" + path + "' holds no '" + ray_type + "' rays");
    return std::move(builder.frame());
}

timing::TimingReport time_frame(const std::vector<timing::InstructionStreams>& frame,
                                const timing::TimingConfig& config) {
    timing::FrameSimulator simulator(config, timing::ray_count(frame.front()));
    for (const auto& streams : frame) {
        timing::validate_streams(streams);
        simulator.begin_dispatch(streams.lod, streams.base_address);
        simulator.append(streams);
        simulator.end_dispatch();
    }
    return simulator.frame();
}

void append_streams(timing::InstructionStreams& streams, std::span<const BvhTraversalRay> rays,
                    std::span<const uint64_t> offsets, std::span<const uint32_t> pointers) {
    if (streams.offsets.empty()) streams.offsets.push_back(0);
    const uint64_t base = streams.offsets.back();
    for (size_t i = 0; i + 1 < offsets.size(); ++i)
        streams.offsets.push_back(base + offsets[i + 1]);
    streams.node_pointers.insert(streams.node_pointers.end(), pointers.begin(), pointers.end());
    for (const auto& ray : rays) streams.lod = streams.lod || (ray.flags & BVH_RAY_LOD) != 0;
}

}  // namespace bvhsim::cli
