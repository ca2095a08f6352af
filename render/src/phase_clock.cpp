#include "bvhsim/render/phase_clock.h"

#include <array>
#include <mutex>

namespace bvhsim::render {
namespace {

constexpr auto kPhases = static_cast<size_t>(Phase::kCount);

struct Clock {
    std::mutex mutex;
    std::array<double, kPhases> seconds{};
};

Clock& clock() {
    static Clock instance;
    return instance;
}

}  // namespace

const char* phase_key(Phase phase) {
    static constexpr const char* kKeys[kPhases] = {"scene_and_bvh", "references",  "exact_renders",
                                                   "lod_bias",      "lod_renders", "reports",
                                                   "timing_model",  "sensitivity", "flip"};
    return kKeys[static_cast<size_t>(phase)];
}

void add_phase_seconds(Phase phase, double seconds) {
    std::lock_guard lock(clock().mutex);
    clock().seconds[static_cast<size_t>(phase)] += seconds;
}

double phase_seconds(Phase phase) {
    std::lock_guard lock(clock().mutex);
    return clock().seconds[static_cast<size_t>(phase)];
}

nlohmann::ordered_json phases_json() {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    for (size_t i = 0; i < kPhases; ++i)
        out[phase_key(static_cast<Phase>(i))] = phase_seconds(static_cast<Phase>(i));
    return out;
}

}  // namespace bvhsim::render
