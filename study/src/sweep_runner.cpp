#include "bvhsim/study/sweep_runner.h"

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "bvhsim/render/comparison_run.h"
#include "bvhsim/render/output_dir.h"
#include "bvhsim/render/phase_clock.h"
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

// The session of each cell and what a cell leaves once its renders are made: its run directory,
// its record and its line on stdout. Which renders a cell needs and shares is the plan's
// (render/comparison_plan.h).
class CellRunner {
  public:
    CellRunner(const SweepGrid& grid, fs::path out) : m_grid(grid), m_out(std::move(out)) {}

    // The cell's scene (loaded and built once for all its cells) with the cell's view.
    const render::RenderSession& session_for(const SweepCell& cell) {
        if (!cell.error.empty()) throw std::invalid_argument(cell.error);
        if (!m_session || m_scene != cell.scene || m_format != cell.format) {
            m_scene = cell.scene;
            m_format = cell.format;
            const auto threads = static_cast<unsigned>(m_grid.threads);
            const render::PhaseTimer phase(render::Phase::kSceneAndBvh);
            m_session = render::open_render_session(
                traversal::make_backend(m_grid.backend, threads), cell.scene, threads,
                m_grid.base.area_weighted, {}, 16.0f / 9.0f, cell.format,
                traversal::any_reads_coverage(m_grid.policies));
            render::set_timing(*m_session, m_grid.timing, m_grid.density, m_grid.sensitivity,
                               any_policy_adds_cycles(m_grid.policies));
            m_view.reset();
        }
        if (!m_view || m_view->view != cell.view.view || m_view->camera != cell.view.camera) {
            const float aspect =
                static_cast<float>(m_grid.base.width) / static_cast<float>(m_grid.base.height);
            m_session->prepared.view =
                scene::apply_view(m_session->prepared.scene, cell.view, aspect);
            m_view = cell.view;
        }
        return *m_session;
    }

    // The cell's run directory, its record, and its line on stdout.
    void write_cell(const SweepCell& cell, const render::ComparisonRenders& renders) {
        const render::RenderComparison comparison =
            render::comparison_of(*m_session, cell.scene, renders);
        std::optional<render::PhaseTimer> phase(std::in_place, render::Phase::kReports);
        fs::create_directories(m_out / "runs");
        render::StagedDirectory run_dir(m_out / "runs" / cell.name);
        const auto stats = render::write_render_report(comparison, run_dir.path()).stats;
        phase.reset();
        for (const auto& w : stats["warnings"])
            std::fprintf(stderr, "warning (%s): %s\n", cell.name.c_str(),
                         w.get<std::string>().c_str());
        Json record = {{"format", kSweepCellFormat}, {"key", cell.key},
                       {"name", cell.name},          {"backend", comparison.backend},
                       {"shared", Json::object()},   {"row", make_row(stats, "runs/" + cell.name)}};
        if (renders.reference) record["shared"][cell.reference_id] = renders.reference->info.key;
        if (renders.reference_inputs.bias) record["shared"][cell.bias_id] = renders.bias_key;
        // Its line first (checked: a cell whose line could not be printed is not put in
        // place), then the run directory, then the record that marks the cell done.
        print_row(cell.name, record["row"]);
        run_dir.commit();
        write_record_or_undo(record, run_dir.target());
    }

  private:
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
                    row["relative_node_reads"].get<double>(), row["relative_time"].get<double>(),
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
    std::unique_ptr<render::RenderSession> m_session;
    std::string m_scene;
    bvh::NodeFormat m_format;
    std::optional<scene::ViewRequest> m_view;
};

}  // namespace

std::vector<render::ComparisonRequest> cell_requests(const SweepGrid& grid,
                                                     const std::vector<const SweepCell*>& cells) {
    std::vector<render::ComparisonRequest> requests;
    for (const SweepCell* cell : cells) {
        render::ComparisonRequest request;
        request.lod = cell->settings;
        request.exact_shadow_cone = grid.base.shadow_cone;
        request.batch = cell->batch;
        request.group = cell->group;
        const std::string tag =
            cell->scene +
            (grid.spps_given ? " " + std::to_string(cell->settings.spp) + " spp" : "");
        request.labels.exact = tag + " exact";
        request.labels.noise = tag + " noise";
        request.labels.lod = cell->name;
        request.labels.reference = cell->scene + " reference";
        request.labels.bias = cell->scene + " bias";
        requests.push_back(std::move(request));
    }
    return requests;
}

void run_cells(const SweepGrid& grid, const std::vector<const SweepCell*>& cells,
               const fs::path& out, render::Progress& progress) {
    const render::ComparisonPlan plan = render::plan_comparisons(
        cell_requests(grid, cells), grid.reference, render::PlanLayout::kGrid);
    CellRunner runner(grid, out);
    const SweepCell* current = nullptr;
    render::ComparisonCallbacks callbacks;
    callbacks.session_for = [&](size_t i) -> const render::RenderSession& {
        current = cells[i];
        return runner.session_for(*current);
    };
    callbacks.compared = [&](size_t i, const render::ComparisonRenders& renders) {
        runner.write_cell(*cells[i], renders);
    };
    try {
        render::run_comparisons(plan, grid.reference, progress, callbacks);
    } catch (const render::BlackImageError& error) {
        // The cell errors, naming itself; no row and no run directory are written.
        throw render::BlackImageError("cell " + current->name + ": " + error.what());
    }
}

}  // namespace bvhsim::study
