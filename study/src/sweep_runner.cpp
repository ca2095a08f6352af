#include "bvhsim/study/sweep_runner.h"

#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

#include "bvhsim/render/output_dir.h"
#include "bvhsim/render/phase_clock.h"
#include "bvhsim/render/reference_render.h"
#include "bvhsim/render/render_report.h"
#include "bvhsim/render/render_session.h"
#include "bvhsim/study/sweep_table.h"

namespace bvhsim::study {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

// Whether any policy of the grid adds LOD-test cycles, whose cost the band then varies
// (timing::add_policy_cycle_variants; the paper's cells take those variants at nominal).
bool any_policy_adds_cycles(const std::vector<traversal::AcceptPolicy>& policies) {
    for (const auto& policy : policies)
        if (policy.extra_test_cycles() > 0) return true;
    return false;
}

// What the cells of one batch compare against: the exact render at their spp, the noise floor
// and (with --reference-spp) the exact render under the other seeds.
struct BatchRenders {
    std::string batch;
    render::RenderResult exact, noise;
    std::vector<render::RenderResult> exact_more;
    uint32_t noise_seed = 0;
};

// A LOD bias render (its image only) and its cache key.
struct BiasRender {
    render::Image image;
    std::string key;
};

class CellRunner {
  public:
    CellRunner(const SweepGrid& grid, fs::path out, double total, render::Progress& progress)
        : m_grid(grid), m_out(std::move(out)), m_progress(progress), m_total(total) {}

    void run(const SweepCell& cell) {
        if (!cell.error.empty()) throw std::invalid_argument(cell.error);
        try {
            use_view(cell);
            use_group(cell);
            use_batch(cell);
            const BiasRender* bias = use_bias(cell);
            run_lod(cell, bias);
        } catch (const render::BlackImageError& error) {
            // The cell errors, naming itself; no row and no run directory are written.
            throw render::BlackImageError("cell " + cell.name + ": " + error.what());
        }
    }

  private:
    // The cell's scene (loaded and built once for all its cells) with the cell's view.
    void use_view(const SweepCell& cell) {
        if (!m_session || m_scene != cell.scene || m_format != cell.format) {
            m_scene = cell.scene;
            m_format = cell.format;
            const auto threads = static_cast<unsigned>(m_grid.threads);
            const render::PhaseTimer phase(render::Phase::kSceneAndBvh);
            m_session = render::open_render_session(
                traversal::make_backend(m_grid.backend, threads), cell.scene, threads,
                m_grid.base.area_weighted, {}, 16.0f / 9.0f, cell.format,
                traversal::any_reads_coverage(m_grid.policies));
            m_session->timing = m_grid.timing;
            if (m_session->timing) m_session->context.timing = &*m_session->timing;
            m_session->context.density = m_grid.density;
            if (m_session->timing && m_grid.sensitivity) {
                m_session->sensitivity = timing::sensitivity_variants(*m_session->timing);
                if (any_policy_adds_cycles(m_grid.policies))
                    timing::add_policy_cycle_variants(m_session->sensitivity, *m_session->timing);
            }
            m_view.reset();
        }
        if (!m_view || m_view->view != cell.view.view || m_view->camera != cell.view.camera) {
            const float aspect =
                static_cast<float>(m_grid.base.width) / static_cast<float>(m_grid.base.height);
            m_session->prepared.view =
                scene::apply_view(m_session->prepared.scene, cell.view, aspect);
            m_view = cell.view;
        }
    }

    // The group's reference; a new group also forgets the last group's bias renders.
    void use_group(const SweepCell& cell) {
        if (m_group == cell.group) return;
        m_group = cell.group;
        m_reference.reset();
        m_bias_of.clear();
        const render::PhaseTimer phase(render::Phase::kReferences);
        if (m_grid.reference.enabled())
            m_reference = obtain_reference(*m_session, render::exact_settings(cell.settings),
                                           m_grid.reference, m_progress, cell.scene + " reference",
                                           m_done++, m_total);
        if (m_reference) render::require_lit(m_reference->image, "reference");
    }

    // The batch's exact, noise-floor and repeated exact renders.
    void use_batch(const SweepCell& cell) {
        if (m_batch && m_batch->batch == cell.batch) return;
        m_batch.reset();  // one batch's renders in memory at a time
        const render::PhaseTimer phase(render::Phase::kExactRenders);
        auto renders = std::make_unique<BatchRenders>();
        renders->batch = cell.batch;
        // Shared by the batch's angles and shadow cones: T = 0, the grid's --shadow-cone.
        render::RenderSettings exact = render::exact_settings(cell.settings);
        exact.shadow_cone = m_grid.base.shadow_cone;
        render::RenderSettings noise = exact;
        noise.seed = render::noise_floor_seed(cell.settings.seed);
        renders->noise_seed = noise.seed;
        const std::string tag =
            cell.scene + (m_grid.spps_given ? " " + std::to_string(exact.spp) + " spp" : "");
        renders->exact =
            render_with_progress(*m_session, exact, m_progress, tag + " exact", m_done++, m_total);
        render::require_lit(renders->exact.image, "exact");  // before the batch's other renders
        renders->noise = render_with_progress(*m_session, noise, m_progress, tag + " noise",
                                              m_done++, m_total, false);
        if (m_grid.reference.enabled())
            renders->exact_more = render_repetitions(*m_session, exact, m_grid.reference.seeds,
                                                     m_progress, tag + " exact", m_done, m_total);
        m_batch = std::move(renders);
    }

    // The LOD bias render of the cell's angle and cone, made once per group (not per spp).
    const BiasRender* use_bias(const SweepCell& cell) {
        const render::ReferenceOptions& ro = m_grid.reference;
        if (!ro.enabled() || ro.bias_spp <= 0) return nullptr;
        const auto id =
            std::make_tuple(cell.settings.policy.angle_degrees, cell.settings.shadow_cone,
                            cell.settings.policy.accept.name());
        auto it = m_bias_of.find(id);
        if (it == m_bias_of.end()) {
            const render::PhaseTimer phase(render::Phase::kLodBias);
            BiasRender bias;
            bias.image = obtain_lod_bias(*m_session, cell.settings, ro, m_progress,
                                         cell.scene + " bias", m_done++, m_total, bias.key);
            it = m_bias_of.emplace(id, std::move(bias)).first;
        }
        return &it->second;
    }

    // The cell's LOD render (and its repetitions) against the batch: its run directory, its
    // record, and its line on stdout.
    void run_lod(const SweepCell& cell, const BiasRender* bias) {
        const render::ReferenceOptions& ro = m_grid.reference;
        std::optional<render::PhaseTimer> phase(std::in_place, render::Phase::kLodRenders);
        const auto lod = render_with_progress(*m_session, cell.settings, m_progress, cell.name,
                                              m_done++, m_total);
        std::vector<render::RenderResult> lod_more;
        render::ReferenceInputs reference_in;
        if (m_reference) {
            lod_more = render_repetitions(*m_session, cell.settings, ro.seeds, m_progress,
                                          cell.name, m_done, m_total);
            reference_in = reference_inputs(*m_reference, cell.settings.mode, m_batch->exact,
                                            m_batch->exact_more, lod, lod_more,
                                            bias ? &bias->image : nullptr, ro.bias_spp);
        }
        render::RenderComparison comparison{cell.scene,
                                            m_session->prepared.scene.triangle_count(),
                                            m_session->backend->name(),
                                            cell.settings,
                                            m_batch->noise_seed,
                                            &m_batch->exact,
                                            &lod,
                                            &m_batch->noise,
                                            0,
                                            render::view_json(m_session->prepared.view)};
        comparison.bvh_format = bvh::format_name(cell.format);
        if (m_session->context.area_sampler)
            comparison.area_sampler_bytes = m_session->context.area_sampler->memory_bytes();
        if (m_reference) comparison.reference = &reference_in;
        render::count_lights(m_session->prepared.scene, comparison);
        if (!m_session->sensitivity.empty()) comparison.sensitivity = &m_session->sensitivity;
        phase.emplace(render::Phase::kReports);
        fs::create_directories(m_out / "runs");
        render::StagedDirectory run_dir(m_out / "runs" / cell.name);
        const auto stats = render::write_render_report(comparison, run_dir.path());
        phase.reset();
        for (const auto& w : stats["warnings"])
            std::fprintf(stderr, "warning (%s): %s\n", cell.name.c_str(),
                         w.get<std::string>().c_str());
        Json record = {{"format", kSweepCellFormat}, {"key", cell.key},
                       {"name", cell.name},          {"backend", comparison.backend},
                       {"shared", Json::object()},   {"row", make_row(stats, "runs/" + cell.name)}};
        if (m_reference) record["shared"][cell.reference_id] = m_reference->info.key;
        if (bias) record["shared"][cell.bias_id] = bias->key;
        // Its line first (checked: a cell whose line could not be printed is not put in
        // place), then the run directory, then the record that marks the cell done.
        print_row(cell.name, record["row"]);
        run_dir.commit();
        write_record_or_undo(record, run_dir.target());
    }

    // A run directory without its record would look like a finished cell to a later run.
    void write_record_or_undo(const Json& record, const fs::path& run_dir) const {
        try {
            write_cell_record(m_out, record);
        } catch (...) {
            std::error_code error;
            fs::remove_all(run_dir, error);
            throw;
        }
    }

    static void print_row(const std::string& name, const Json& row) {
        std::printf("%-32s rel. fetches %.4f  rel. time %.4f  relmse %.3g  flip %s\n", name.c_str(),
                    row["relative_fetches"].get<double>(), row["relative_time"].get<double>(),
                    row["relmse"].get<double>(), csv_cell(row["flip_mean"]).c_str());
        if (!row["relative_cycles"].is_null()) {
            const std::string band = row["relative_cycles_min"].is_null()
                                         ? std::string()
                                         : " [" + csv_cell(row["relative_cycles_min"]) + ", " +
                                               csv_cell(row["relative_cycles_max"]) + "]";
            std::printf(
                "%-32s rel. cycles %s%s  lod: %s bound, %s waves per slot, total / balanced %s\n",
                "", csv_cell(row["relative_cycles"]).c_str(), band.c_str(),
                csv_cell(row["bound_lod"]).c_str(), csv_cell(row["waves_per_slot_lod"]).c_str(),
                csv_cell(row["total_over_balanced_lod"]).c_str());
        }
        output::check_stdout();  // a failed stdout stops the sweep here, with its reason
    }

    const SweepGrid& m_grid;
    const fs::path m_out;
    render::Progress& m_progress;
    double m_done = 0, m_total;
    std::unique_ptr<render::RenderSession> m_session;
    std::string m_scene;
    bvh::NodeFormat m_format;
    std::optional<scene::ViewRequest> m_view;
    std::string m_group;
    std::optional<render::Reference> m_reference;
    std::map<std::tuple<float, render::ShadowCone, std::string>, BiasRender> m_bias_of;
    std::unique_ptr<BatchRenders> m_batch;
};

// How many renders the cells take, for the progress bar: per group its reference, per batch
// the exact render, the noise floor and the repetitions, per (group, angle, cone) the LOD bias
// render, and per cell its LOD render and repetitions.
double render_count(const SweepGrid& grid, const std::vector<const SweepCell*>& cells) {
    const render::ReferenceOptions& ro = grid.reference;
    const double repeats = ro.enabled() ? ro.seeds : 1;
    double total = 0;
    std::string group, batch;
    std::map<std::tuple<float, render::ShadowCone, std::string>, bool> biased;
    for (const SweepCell* cell : cells) {
        if (cell->group != group) {
            group = cell->group;
            biased.clear();
            total += ro.enabled() ? 1 : 0;
        }
        if (cell->batch != batch) {
            batch = cell->batch;
            total += 1 + repeats;
        }
        const auto id =
            std::make_tuple(cell->settings.policy.angle_degrees, cell->settings.shadow_cone,
                            cell->settings.policy.accept.name());
        if (ro.enabled() && ro.bias_spp > 0 && !biased[id]) {
            biased[id] = true;
            total += 1;
        }
        total += repeats;
    }
    return total;
}

}  // namespace

void run_cells(const SweepGrid& grid, const std::vector<const SweepCell*>& cells,
               const fs::path& out, render::Progress& progress) {
    CellRunner runner(grid, out, render_count(grid, cells), progress);
    for (const SweepCell* cell : cells) runner.run(*cell);
}

}  // namespace bvhsim::study
