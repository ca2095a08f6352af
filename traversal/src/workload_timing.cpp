#include "bvhsim/traversal/workload_timing.h"

#include <algorithm>
#include <ctime>
#include <future>
#include <span>
#include <utility>
#include <vector>

#include "bvhsim/timing/simulate.h"
#include "bvhsim/traversal/piecewise_trace.h"
#include "bvhsim/traversal/ray_batches.h"
#include "bvhsim/traversal/ray_cone.h"
#include "bvhsim/traversal/timing_streams.h"

namespace bvhsim::traversal {
namespace {

// The CPU time of the calling thread: the model's threads share the cores with the traversal,
// so their cost is CPU time, not wall time.
double thread_cpu_seconds() {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// A machine of the frame and the CPU time spent in it.
struct TimedMachine {
    timing::FrameSimulator simulator;
    double seconds = 0.0;

    template <typename Step>
    auto run(Step&& step) {
        struct Book {  // books the time also when the step throws
            TimedMachine& machine;
            double start = thread_cpu_seconds();
            ~Book() { machine.seconds += thread_cpu_seconds() - start; }
        } book{*this};
        return step(simulator);
    }
};

// The stream of every ray of one traced piece into the open dispatch.
void append_piece(TimedMachine& machine, const TraversalResult& result) {
    machine.run([&](timing::FrameSimulator& simulator) {
        simulator.append(result.stream_offsets, result.stream_pointers);
        return 0;
    });
}

NodeImageView image_view(const bvh::PreparedScene& prepared) {
    return {prepared.build.image.words, prepared.build.image.root_pointer()};
}

// The workload's camera rays (width x height, one per pixel).
size_t camera_ray_count(const Workload& w) {
    return static_cast<size_t>(w.width) * static_cast<size_t>(w.height);
}

// The camera rays of piece k, generated as run_workload generates the whole batch, with the
// workload's cone when one is given (--rays camera: the rays are timed at the workload's angle).
std::vector<BvhTraversalRay> camera_piece(const Workload& w, const bvh::PreparedScene& prepared,
                                          size_t k, const traversal::RayCone* cone) {
    std::vector<BvhTraversalRay> rays = traversal::camera_rays(
        prepared.scene.camera, w.width, w.height, w.camera_key(), true, k * kPieceRays, kPieceRays);
    if (cone) {
        for (auto& ray : rays) {
            ray.lod_tan = cone->tan_theta;
            ray.flags |= cone->lod_enabled() ? BVH_RAY_LOD : 0u;
            if (cone->lod_enabled()) traversal::apply_accept_policy(ray, cone->accept);
        }
    }
    return rays;
}

// One dispatch of camera rays at `angle` on a fresh machine (--rays camera).
timing::TimingReport time_camera_rays(const Workload& w, const bvh::PreparedScene& prepared,
                                      float angle, TimedMachine& machine) {
    const traversal::RayCone cone = traversal::ao_cone(angle, 0.0f, w.accept);
    auto backend = traversal::make_backend(w.backend, w.threads);
    machine.run([&](timing::FrameSimulator& s) {
        s.begin_dispatch(cone.lod_enabled() && camera_ray_count(w) > 0);
        return 0;
    });
    trace_in_pieces(
        *backend, image_view(prepared), piece_count(camera_ray_count(w)),
        [&](size_t k) { return camera_piece(w, prepared, k, &cone); },
        [&](size_t, const auto&, const auto& result) { append_piece(machine, result); });
    return machine.run([](timing::FrameSimulator& s) { return s.end_dispatch(); });
}

// The AO dispatch at `angle` after the camera dispatch `machine` ended with.
timing::TimingReport time_ao_rays(const Workload& w, const bvh::PreparedScene& prepared,
                                  std::span<const traversal::SurfacePoint> points, float angle,
                                  TimedMachine& machine) {
    const traversal::AoSettings settings = w.ao_settings(prepared.size, angle);
    const traversal::RandomKey key = w.ao_key();
    const size_t valid = static_cast<size_t>(
        std::count_if(points.begin(), points.end(), [](const auto& p) { return p.valid; }));
    // ao_rays gives every ray the cone's flag: the dispatch is LOD when it has a ray at all.
    const bool lod = traversal::ao_cone(angle).lod_enabled() && valid > 0;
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
            return traversal::ao_rays(points.subspan(first, count), settings, prepared.size, key,
                                      nullptr, static_cast<uint32_t>(first));
        },
        [&](size_t, const auto&, const auto& result) { append_piece(machine, result); });
    return machine.run([](timing::FrameSimulator& s) { return s.end_dispatch(); });
}

// The camera dispatch, timed once for every variant, and the camera hits' surface points.
std::vector<traversal::SurfacePoint> time_camera_dispatch(const Workload& w,
                                                          const bvh::PreparedScene& prepared,
                                                          TimedMachine& machine) {
    std::vector<traversal::SurfacePoint> points(camera_ray_count(w));
    auto backend = traversal::make_backend(w.backend, w.threads);
    machine.run([](timing::FrameSimulator& s) {
        s.begin_dispatch(false);  // camera rays of an AO workload are exact
        return 0;
    });
    trace_in_pieces(
        *backend, image_view(prepared), piece_count(points.size()),
        [&](size_t k) { return camera_piece(w, prepared, k, nullptr); },
        [&](size_t k, const std::vector<BvhTraversalRay>& rays, const TraversalResult& result) {
            append_piece(machine, result);
            for (size_t i = 0; i < rays.size(); ++i)
                points[k * kPieceRays + i] = traversal::surface_point(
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

std::vector<timing::InstructionStreams> workload_streams(const Workload& workload,
                                                         const bvh::PreparedScene& prepared) {
    std::vector<timing::InstructionStreams> frame;
    TraversalOptions options;
    options.record_streams = true;
    run_workload(workload, prepared, options, [&](const WorkloadBatch& batch) {
        frame.emplace_back();
        append_streams(frame.back(), batch.rays, batch.result.stream_offsets,
                       batch.result.stream_pointers);
    });
    return frame;
}

namespace {

template <typename Vector>
void free_vector(Vector& vector) {
    Vector().swap(vector);
}

// Frees what a timed frame never reads of the scene: the camera rays need only its camera, the
// AO rays' surface points its positions and triangles (traversal::surface_point), and with camera
// rays alone not even those.
void release_unread_scene_data(scene::Scene& scene, bool keep_geometry) {
    free_vector(scene.normals);
    free_vector(scene.uvs);
    free_vector(scene.triangle_materials);
    free_vector(scene.materials);
    free_vector(scene.textures);
    if (keep_geometry) return;
    free_vector(scene.positions);
    free_vector(scene.triangles);
}

// time_workload; with `scene_to_release`, that scene is emptied as soon as the frame needs no
// part of it (the camera excepted until the camera rays are made).
WorkloadTiming time_frame_of(const Workload& w, const bvh::PreparedScene& prepared,
                             const timing::TimingConfig& given, scene::Scene* scene_to_release) {
    // The policy's extra cycles act on LOD box tests only: the exact baseline is unchanged.
    timing::TimingConfig config = given;
    config.lod_extra_latency_cycles += w.accept.extra_test_cycles();
    const size_t camera_count = camera_ray_count(w);
    // The workload's angle first, then the exact instruction as its baseline.
    std::vector<float> angles{w.angle_degrees};
    if (w.angle_degrees > 0.0f) angles.push_back(0.0f);
    std::vector<timing::TimingReport> reports(angles.size());
    std::vector<TimedMachine> machines;
    WorkloadTiming out;
    if (scene_to_release) release_unread_scene_data(*scene_to_release, w.rays != "camera");
    if (w.rays == "camera") {
        for (size_t i = 0; i < angles.size(); ++i)
            machines.push_back(TimedMachine{timing::FrameSimulator(config, camera_count)});
        run_side_by_side(angles.size(), [&](size_t i) {
            reports[i] = time_camera_rays(w, prepared, angles[i], machines[i]);
        });
    } else {
        TimedMachine first{timing::FrameSimulator(config, camera_count)};
        const std::vector<traversal::SurfacePoint> points =
            time_camera_dispatch(w, prepared, first);
        if (scene_to_release) *scene_to_release = scene::Scene{};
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

}  // namespace

WorkloadTiming time_workload(const Workload& w, const bvh::PreparedScene& prepared,
                             const timing::TimingConfig& config) {
    return time_frame_of(w, prepared, config, nullptr);
}

WorkloadTiming time_workload_releasing_scene(const Workload& w, bvh::PreparedScene& prepared,
                                             const timing::TimingConfig& config) {
    return time_frame_of(w, prepared, config, &prepared.scene);
}

}  // namespace bvhsim::traversal
