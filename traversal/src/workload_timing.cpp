#include "bvhsim/traversal/workload_timing.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <future>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "bvhsim/timing/simulate.h"
#include "bvhsim/traversal/density_tiles.h"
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

// Wall seconds since `start` (a phase's time in the report: how long the user waited).
double wall_seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A machine of the frame and the CPU time spent in it; the warm-up lines of the pieces since
// its last timed piece (timing::concatenate: a warm-up traced in pieces warms as one).
struct TimedMachine {
    explicit TimedMachine(timing::FrameSimulator machine) : simulator(std::move(machine)) {}

    timing::FrameSimulator simulator;
    double seconds = 0.0;
    std::optional<timing::WarmLines> pending_warm;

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

NodeImageView image_view(const bvh::PreparedScene& prepared) {
    return {prepared.build.image.words, prepared.build.image.root_pointer()};
}

// A piece of the timed frame: `count` pixels from frame pixel `frame_first` (local pixel
// `local_first` of the plan), all warm-up pixels or all timed ones, at most kPieceRays.
struct Piece {
    size_t local_first = 0, frame_first = 0, count = 0;
    bool warm = false;
};

// The plan's pixels in local order, cut into pieces that never span a warm and a timed part.
std::vector<Piece> plan_pieces(const DensityPlan& plan, size_t pixels_per_piece) {
    std::vector<Piece> pieces;
    size_t local = 0;
    auto add = [&](size_t frame_first, size_t count, bool warm) {
        for (size_t done = 0; done < count; done += pixels_per_piece) {
            const size_t n = std::min(pixels_per_piece, count - done);
            pieces.push_back({local + done, frame_first + done, n, warm});
        }
        local += count;
    };
    for (const DensityBand& band : plan.bands) {
        add(band.first - band.warm_count, band.warm_count, true);
        add(band.first, band.count, false);
    }
    return pieces;
}

// The pending warm-up lines into the open dispatch.
void flush_warm(TimedMachine& machine, timing::FrameSimulator& simulator) {
    if (!machine.pending_warm) return;
    simulator.warm(std::make_shared<const timing::WarmLines>(std::move(*machine.pending_warm)));
    machine.pending_warm.reset();
}

// The piece's rays into the open dispatch: timed, or (warm-up rows) through the caches only,
// before the next timed piece.
void take_piece(TimedMachine& machine, const Piece& piece, const TraversalResult& result) {
    machine.run([&](timing::FrameSimulator& simulator) {
        if (piece.warm) {
            timing::WarmLines lines =
                timing::warm_lines(result.stream_offsets, result.stream_pointers);
            machine.pending_warm = machine.pending_warm
                                       ? timing::concatenate(*machine.pending_warm, lines)
                                       : std::move(lines);
        } else {
            flush_warm(machine, simulator);
            simulator.append(result.stream_offsets, result.stream_pointers);
        }
        return 0;
    });
}

timing::TimingReport end_dispatch(TimedMachine& machine) {
    return machine.run([&](timing::FrameSimulator& simulator) {
        flush_warm(machine, simulator);
        return simulator.end_dispatch();
    });
}

// The camera rays of a piece of the plan's frame, as run_workload generates them for a frame
// of that size, with the workload's cone when one is given (--rays camera: the rays are timed
// at the workload's angle).
std::vector<BvhTraversalRay> camera_piece(const Workload& w, const DensityPlan& plan,
                                          const bvh::PreparedScene& prepared, const Piece& piece,
                                          const traversal::RayCone* cone) {
    std::vector<BvhTraversalRay> rays =
        traversal::camera_rays(prepared.scene.camera, plan.frame_width, plan.frame_height,
                               w.camera_key(), true, piece.frame_first, piece.count);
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
timing::TimingReport time_camera_rays(const Workload& w, const DensityPlan& plan,
                                      const bvh::PreparedScene& prepared, float angle,
                                      TimedMachine& machine) {
    const traversal::RayCone cone = traversal::ao_cone(angle, 0.0f, w.accept);
    auto backend = traversal::make_backend(w.backend, w.threads);
    machine.run([&](timing::FrameSimulator& s) {
        s.begin_dispatch(cone.lod_enabled() && plan.timed_pixels() > 0);
        return 0;
    });
    const std::vector<Piece> pieces = plan_pieces(plan, kPieceRays);
    trace_in_pieces(
        *backend, image_view(prepared), pieces.size(),
        [&](size_t k) { return camera_piece(w, plan, prepared, pieces[k], &cone); },
        [&](size_t k, const auto&, const auto& result) { take_piece(machine, pieces[k], result); });
    return end_dispatch(machine);
}

// The AO dispatch at `angle` after the camera dispatch `machine` ended with; `points` are the
// plan's local pixels' camera hits.
timing::TimingReport time_ao_rays(const Workload& w, const DensityPlan& plan,
                                  const bvh::PreparedScene& prepared,
                                  std::span<const traversal::SurfacePoint> points, float angle,
                                  TimedMachine& machine) {
    const traversal::AoSettings settings = w.ao_settings(prepared.size, angle);
    const traversal::RandomKey key = w.ao_key();
    const std::vector<Piece> pieces = plan_pieces(
        plan, std::max<size_t>(1, kPieceRays / static_cast<size_t>(settings.rays_per_hit)));
    bool any_timed = false;  // ao_rays gives every ray the cone's flag: LOD when any is timed
    for (const Piece& piece : pieces)
        for (size_t i = 0; i < piece.count && !piece.warm && !any_timed; ++i)
            any_timed = points[piece.local_first + i].valid;
    const bool lod = traversal::ao_cone(angle).lod_enabled() && any_timed;
    auto backend = traversal::make_backend(w.backend, w.threads);
    machine.run([&](timing::FrameSimulator& s) {
        s.begin_dispatch(lod);
        return 0;
    });
    trace_in_pieces(
        *backend, image_view(prepared), pieces.size(),
        [&](size_t k) {
            const Piece& piece = pieces[k];
            return traversal::ao_rays(points.subspan(piece.local_first, piece.count), settings,
                                      prepared.size, key, nullptr,
                                      static_cast<uint32_t>(piece.frame_first));
        },
        [&](size_t k, const auto&, const auto& result) { take_piece(machine, pieces[k], result); });
    return end_dispatch(machine);
}

// The camera dispatch, timed once for every variant, and the camera hits' surface points (of
// the plan's local pixels).
std::vector<traversal::SurfacePoint> time_camera_dispatch(const Workload& w,
                                                          const DensityPlan& plan,
                                                          const bvh::PreparedScene& prepared,
                                                          TimedMachine& machine) {
    std::vector<traversal::SurfacePoint> points(plan.local_pixels());
    auto backend = traversal::make_backend(w.backend, w.threads);
    machine.run([](timing::FrameSimulator& s) {
        s.begin_dispatch(false);  // camera rays of an AO workload are exact
        return 0;
    });
    const std::vector<Piece> pieces = plan_pieces(plan, kPieceRays);
    trace_in_pieces(
        *backend, image_view(prepared), pieces.size(),
        [&](size_t k) { return camera_piece(w, plan, prepared, pieces[k], nullptr); },
        [&](size_t k, const std::vector<BvhTraversalRay>& rays, const TraversalResult& result) {
            take_piece(machine, pieces[k], result);
            for (size_t i = 0; i < rays.size(); ++i)
                points[pieces[k].local_first + i] = traversal::surface_point(
                    prepared.scene, prepared.build.image, rays[i], result.hits[i]);
        });
    end_dispatch(machine);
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

// The workload's camera rays (width x height, one per pixel).
size_t camera_ray_count(const Workload& w) {
    return static_cast<size_t>(w.width) * static_cast<size_t>(w.height);
}

// The pixels the workload times: its own (kRun), or the density rule's bands of its frame at
// 1080p density (kFrame; docs: isa_model/timing/README.md, "Ray density").
DensityPlan workload_plan(const Workload& w, TimingDensity density) {
    return density == TimingDensity::kFrame
               ? density_plan(w.width, w.height, w.rays == "ao" ? w.ao_rays : 1)
               : own_plan(w.width, w.height);
}

// gpu.scale "auto" of a tile frame: its bands' share of their frame (the run's own pixels keep
// "auto", sized by the camera rays).
timing::TimingConfig plan_config(const timing::TimingConfig& config, const DensityPlan& plan,
                                 bool tiles) {
    timing::TimingConfig out = config;
    if (tiles && config.gpu_scale == timing::kGpuScaleAuto) out.gpu_scale = plan.gpu_scale();
    return out;
}

// time_workload; with `scene_to_release`, that scene is emptied as soon as the frame needs no
// part of it (the camera excepted until the camera rays are made).
WorkloadTiming time_frame_of(const Workload& workload, const bvh::PreparedScene& prepared,
                             const timing::TimingConfig& nominal, const DensityPlan& plan,
                             scene::Scene* scene_to_release) {
    // The tiles trace one AO ray per hit: the workload's AO rays per hit are tile pixels.
    Workload w = workload;
    const bool tiles = plan.frame_width != w.width || plan.frame_height != w.height;
    if (tiles) w.ao_rays = 1;
    timing::TimingConfig config = plan_config(nominal, plan, tiles);
    // The policy's extra cycles act on LOD box tests only: the exact baseline is unchanged.
    config.lod_extra_latency_cycles += w.accept.extra_test_cycles();
    const size_t camera_count = camera_ray_count(w);
    // The workload's angle first, then the exact instruction as its baseline.
    std::vector<float> angles{w.angle_degrees};
    if (w.angle_degrees > 0.0f) angles.push_back(0.0f);
    std::vector<timing::TimingReport> reports(angles.size());
    std::vector<TimedMachine> machines;
    WorkloadTiming out;
    if (scene_to_release) release_unread_scene_data(*scene_to_release, w.rays != "camera");
    const auto camera_start = std::chrono::steady_clock::now();
    if (w.rays == "camera") {
        for (size_t i = 0; i < angles.size(); ++i)
            machines.push_back(TimedMachine{timing::FrameSimulator(config, camera_count)});
        run_side_by_side(angles.size(), [&](size_t i) {
            reports[i] = time_camera_rays(w, plan, prepared, angles[i], machines[i]);
        });
        out.camera_seconds = wall_seconds_since(camera_start);
    } else {
        TimedMachine first{timing::FrameSimulator(config, camera_count)};
        const std::vector<traversal::SurfacePoint> points =
            time_camera_dispatch(w, plan, prepared, first);
        out.camera_seconds = wall_seconds_since(camera_start);
        const auto ao_start = std::chrono::steady_clock::now();
        if (scene_to_release) *scene_to_release = scene::Scene{};
        out.model_lane_instructions += first.simulator.frame().lane_instructions;
        out.model_seconds += first.seconds;
        std::vector<timing::FrameSimulator> copies;
        for (size_t i = 1; i < angles.size(); ++i) copies.push_back(first.simulator.copy());
        machines.push_back(TimedMachine{std::move(first.simulator)});
        for (auto& copy : copies) machines.push_back(TimedMachine{std::move(copy)});
        run_side_by_side(angles.size(), [&](size_t i) {
            reports[i] = time_ao_rays(w, plan, prepared, points, angles[i], machines[i]);
        });
        out.ao_seconds = wall_seconds_since(ao_start);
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
                             const timing::TimingConfig& config, TimingDensity density) {
    return time_frame_of(w, prepared, config, workload_plan(w, density), nullptr);
}

WorkloadTiming time_workload_on_plan(const Workload& w, const bvh::PreparedScene& prepared,
                                     const timing::TimingConfig& config, const DensityPlan& plan) {
    return time_frame_of(w, prepared, config, plan, nullptr);
}

WorkloadTiming time_workload_releasing_scene(const Workload& w, bvh::PreparedScene& prepared,
                                             const timing::TimingConfig& config,
                                             TimingDensity density) {
    return time_frame_of(w, prepared, config, workload_plan(w, density), &prepared.scene);
}

}  // namespace bvhsim::traversal
