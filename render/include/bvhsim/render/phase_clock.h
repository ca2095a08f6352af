// phase_clock.h: the wall time of each phase of a run (scene and BVH, references, the exact
// and LOD renders, the timing model and its sensitivity band, FLIP), summed over the process,
// so that the study's report can say where its time goes (scripts/study, make_report.py).
// Wall times are not reproducible and never enter a result.
#pragma once

#include <chrono>

#include <nlohmann/json.hpp>

namespace bvhsim::render {

enum class Phase {
    kSceneAndBvh,   ///< loading or generating the scene, building and encoding its BVH
    kReferences,    ///< the converged references (rendered or read from the cache)
    kExactRenders,  ///< the exact renders, the noise floor and their repetitions
    kLodBias,       ///< the LOD bias renders
    kLodRenders,    ///< the LOD renders and their repetitions
    kReports,       ///< the run directories: errors, images, stats.json (FLIP included)
    kTimingModel,   ///< the timing model on the streams (inside the renders)
    kSensitivity,   ///< the sensitivity band's variants of the model (inside the renders)
    kFlip,          ///< FLIP (inside the references and the reports)
    kCount
};

/// The phase's key in phases.json ("scene_and_bvh", ...).
const char* phase_key(Phase phase);

void add_phase_seconds(Phase phase, double seconds);
double phase_seconds(Phase phase);

/// {"scene_and_bvh": seconds, ...} in the order of Phase.
nlohmann::ordered_json phases_json();

/// Adds the wall time of its scope to a phase.
class PhaseTimer {
  public:
    explicit PhaseTimer(Phase phase) : m_phase(phase), m_start(std::chrono::steady_clock::now()) {}
    ~PhaseTimer() {
        add_phase_seconds(
            m_phase,
            std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count());
    }
    PhaseTimer(const PhaseTimer&) = delete;
    PhaseTimer& operator=(const PhaseTimer&) = delete;

  private:
    Phase m_phase;
    std::chrono::steady_clock::time_point m_start;
};

}  // namespace bvhsim::render
