#include "bvhsim/workload_timing.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <span>
#include <utility>
#include <vector>

#include "bvhsim/piecewise_trace.h"
#include "bvhsim/timing/simulate.h"
#include "lod/ray_cone.h"
#include "rays/ray_batches.h"

namespace bvhsim::cli {
namespace {

// A machine of the frame and the wall time spent in it.
struct TimedMachine {
    timing::FrameSimulator simulator;
    double seconds = 0.0;

    template <typename Step>
    auto run(Step&& step) {
        const auto start = std::chrono::steady_clock::now();
        struct Book {  // books the time also when the step throws
            TimedMachine& machine;
            std::chrono::steady_clock::time_point start;
            ~Book() {
                machine.seconds +=
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }
        } book{*this, start};
        return step(simulator);
    }
};

// The stream of every ray of one traced piece into the open dispatch.
void append_piece(TimedMachine& machine, const traversal::TraversalResult& result) {
    machine.run([&](timing::FrameSimulator& simulator) {
        simulator.append(result.stream_offsets, result.stream_pointers);
        return 0;
    });
}

traversal::NodeImageView image_view(const PreparedScene& prepared) {
    return {prepared.build.image.words, prepared.build.image.root_pointer()};
}

// The camera rays of piece k with the workload's cone (--rays camera: the rays are timed at
// the workload's angle), as run_workload sets it.
std::vector<BvhTraversalRay> camera_piece(const std::vector<BvhTraversalRay>& camera, size_t k,
                                          const lod::RayCone* cone) {
    const size_t first = k * kPieceRays;
    std::vector<BvhTraversalRay> rays(
        camera.begin() + static_cast<ptrdiff_t>(first),
        camera.begin() + static_cast<ptrdiff_t>(std::min(camera.size(), first + kPieceRays)));
    if (cone) {
        for (auto& ray : rays) {
            ray.lod_tan = cone->tan_theta;
            ray.flags |= cone->lod_enabled() ? BVH_RAY_LOD : 0u;
        }
    }
    return rays;
}

// One dispatch of camera rays at `angle` on a fresh machine (--rays camera).
timing::TimingReport time_camera_rays(const Workload& w, const PreparedScene& prepared,
                                      const std::vector<BvhTraversalRay>& camera, float angle,
                                      TimedMachine& machine) {
    const lod::RayCone cone = lod::ao_cone(angle);
    auto backend = traversal::make_backend(w.backend, w.threads);
    machine.run([&](timing::FrameSimulator& s) {
        s.begin_dispatch(cone.lod_enabled() && !camera.empty());
        return 0;
    });
    trace_in_pieces(
        *backend, image_view(prepared), piece_count(camera.size()),
        [&](size_t k) { return camera_piece(camera, k, &cone); },
        [&](size_t, const auto&, const auto& result) { append_piece(machine, result); });
    return machine.run([](timing::FrameSimulator& s) { return s.end_dispatch(); });
}

// The AO dispatch at `angle` after the camera dispatch `machine` ended with.
timing::TimingReport time_ao_rays(const Workload& w, const PreparedScene& prepared,
                                  std::span<const rays::SurfacePoint> points, float angle,
                                  TimedMachine& machine) {
    rays::AoSettings settings;
    settings.rays_per_hit = w.ao_rays;
    settings.length = w.ao_length.value_or(0.1f * prepared.size);
    settings.angle_degrees = angle;
    const rays::RandomKey key{w.seed + 1, 0, 0, 1};
    const size_t valid = static_cast<size_t>(
        std::count_if(points.begin(), points.end(), [](const auto& p) { return p.valid; }));
    // ao_rays gives every ray the cone's flag: the dispatch is LOD when it has a ray at all.
    const bool lod = lod::ao_cone(angle).lod_enabled() && valid > 0;
    const size_t points_per_piece =
        std::max<size_t>(1, kPieceRays / static_cast<size_t>(settings.rays_per_hit));
    auto backend = traversal::make_backend(w.backend, w.threads);
    machine.run([&](timing::FrameSimulator& s) {
        s.begin_dispatch(lod);
        return 0;
    });
    trace_in_pieces(
        *backend, image_view(prepared), piece_count(points.size(), points_per_piece),
        [&](size_t k) {
            const size_t first = k * points_per_piece;
            const size_t count = std::min(points_per_piece, points.size() - first);
            return rays::ao_rays(points.subspan(first, count), settings, prepared.size, key,
                                 nullptr, static_cast<uint32_t>(first));
        },
        [&](size_t, const auto&, const auto& result) { append_piece(machine, result); });
    return machine.run([](timing::FrameSimulator& s) { return s.end_dispatch(); });
}

// The camera dispatch, timed once for every variant, and the camera hits' surface points.
std::vector<rays::SurfacePoint> time_camera_dispatch(const Workload& w,
                                                     const PreparedScene& prepared,
                                                     const std::vector<BvhTraversalRay>& camera,
                                                     TimedMachine& machine) {
    std::vector<rays::SurfacePoint> points(camera.size());
    auto backend = traversal::make_backend(w.backend, w.threads);
    machine.run([](timing::FrameSimulator& s) {
        s.begin_dispatch(false);  // camera rays of an AO workload are exact
        return 0;
    });
    trace_in_pieces(
        *backend, image_view(prepared), piece_count(camera.size()),
        [&](size_t k) { return camera_piece(camera, k, nullptr); },
        [&](size_t k, const std::vector<BvhTraversalRay>& rays,
            const traversal::TraversalResult& result) {
            append_piece(machine, result);
            for (size_t i = 0; i < rays.size(); ++i)
                points[k * kPieceRays + i] = rays::surface_point(
                    prepared.scene, prepared.build.image, rays[i], result.hits[i]);
        });
    machine.run([](timing::FrameSimulator& s) { return s.end_dispatch(); });
    return points;
}

// Runs `time_variant(i)` for every variant, the first on this thread, the others on their own.
template <typename TimeVariant>
void run_side_by_side(size_t variants, const TimeVariant& time_variant) {
    std::vector<std::future<void>> others;
    for (size_t i = 1; i < variants; ++i)
        others.push_back(std::async(std::launch::async, time_variant, i));
    std::exception_ptr failure;
    try {
        time_variant(size_t{0});
    } catch (...) {
        failure = std::current_exception();
    }
    for (auto& other : others) {
        try {
            other.get();
        } catch (...) {
            if (!failure) failure = std::current_exception();
        }
    }
    if (failure) std::rethrow_exception(failure);
}

}  // namespace

WorkloadTiming time_workload(const Workload& w, const PreparedScene& prepared,
                             const timing::TimingConfig& config) {
    std::vector<BvhTraversalRay> camera =
        rays::camera_rays(prepared.scene.camera, w.width, w.height, {w.seed, 0, 0, 0});
    // The workload's angle first, then the exact instruction as its baseline.
    std::vector<float> angles{w.angle_degrees};
    if (w.angle_degrees > 0.0f) angles.push_back(0.0f);
    std::vector<timing::TimingReport> reports(angles.size());
    std::vector<TimedMachine> machines;
    WorkloadTiming out;
    if (w.rays == "camera") {
        for (size_t i = 0; i < angles.size(); ++i)
            machines.push_back(TimedMachine{timing::FrameSimulator(config, camera.size())});
        run_side_by_side(angles.size(), [&](size_t i) {
            reports[i] = time_camera_rays(w, prepared, camera, angles[i], machines[i]);
        });
    } else {
        TimedMachine first{timing::FrameSimulator(config, camera.size())};
        const std::vector<rays::SurfacePoint> points =
            time_camera_dispatch(w, prepared, camera, first);
        std::vector<BvhTraversalRay>().swap(camera);  // the AO rays need only the points
        out.model_lane_instructions += first.simulator.frame().lane_instructions;
        out.model_seconds += first.seconds;
        std::vector<timing::FrameSimulator> copies;
        for (size_t i = 1; i < angles.size(); ++i) copies.push_back(first.simulator.copy());
        machines.push_back(TimedMachine{std::move(first.simulator)});
        for (auto& copy : copies) machines.push_back(TimedMachine{std::move(copy)});
        run_side_by_side(angles.size(), [&](size_t i) {
            reports[i] = time_ao_rays(w, prepared, points, angles[i], machines[i]);
        });
    }
    for (size_t i = 0; i < angles.size(); ++i) {
        out.model_seconds += machines[i].seconds;
        out.model_lane_instructions += reports[i].lane_instructions;
    }
    out.measured = reports[0];
    if (angles.size() > 1) out.baseline = reports[1];
    return out;
}

}  // namespace bvhsim::cli
