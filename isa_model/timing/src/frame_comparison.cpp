#include "bvhsim/timing/frame_comparison.h"

#include <chrono>

#include "bvhsim/timing/sensitivity.h"
#include "bvhsim/timing/simulate.h"

namespace bvhsim::timing {

TimingReport time_measured(const std::vector<InstructionStreams>& frame, const TimingConfig& config,
                           const MeasuredPart& part, ModelCost& cost) {
    const auto start = std::chrono::steady_clock::now();
    FrameSimulator simulator(config, part.reference_rays);
    TimingReport measured;
    for (int repeat = 0; repeat < part.repeats; ++repeat)
        for (size_t d = 0; d < frame.size(); ++d) {
            const auto& streams = frame[d];
            validate_streams(streams);
            simulator.begin_dispatch(streams.lod, streams.base_address);
            simulator.append(streams);
            const TimingReport report = simulator.end_dispatch();
            if (d == 0 || !part.whole_frame)
                measured = report;
            else
                measured.add(report);
        }
    if (part.whole_frame && part.repeats == 1) measured = simulator.frame();  // its unique lines
    cost.add(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
             simulator.frame().lane_instructions);
    return measured;
}

nlohmann::json comparison_json(const TimingReport& lod, const TimingReport* baseline) {
    nlohmann::json out = lod.to_json();
    if (baseline) {
        const nlohmann::json both = compare_reports(*baseline, lod);
        out["baseline"] = both["baseline"];
        out["exact"] = both["exact"];
        out["relative"] = both["relative"];
    }
    return out;
}

nlohmann::json compare_frames(const std::vector<InstructionStreams>& frame,
                              const std::vector<InstructionStreams>* baseline,
                              const TimingConfig& config, bool whole_frame, ModelCost& cost) {
    const MeasuredPart part{ray_count((baseline ? *baseline : frame).front()), whole_frame};
    const TimingReport lod = time_measured(frame, config, part, cost);
    if (!baseline) return comparison_json(lod, nullptr);
    const TimingReport base = time_measured(*baseline, config, part, cost);
    return comparison_json(lod, &base);
}

nlohmann::json frame_sensitivity(const std::vector<InstructionStreams>& frame,
                                 const std::vector<InstructionStreams>& baseline,
                                 const TimingConfig& config, bool whole_frame,
                                 const nlohmann::json& nominal, ModelCost& cost) {
    const uint64_t reference = ray_count(baseline.front());
    const auto cycles = [&](const std::vector<InstructionStreams>& streams,
                            const TimingConfig& variant, int repeats = 1) {
        return time_measured(streams, variant, {reference, whole_frame, repeats}, cost)
            .total_cycles;
    };
    std::vector<SensitivityResult> results;
    for (const auto& variant : sensitivity_variants(config))
        results.push_back({variant.parameter, variant.end, variant.value,
                           cycles(baseline, variant.config), cycles(frame, variant.config)});
    results.push_back(
        {"caches", "high", "\"steady\"", cycles(baseline, config, 2), cycles(frame, config, 2)});
    return sensitivity_json(nominal["baseline"]["cycles"]["total"].get<uint64_t>(),
                            nominal["cycles"]["total"].get<uint64_t>(), results);
}

}  // namespace bvhsim::timing
