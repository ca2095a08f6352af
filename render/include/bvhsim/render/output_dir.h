// output_dir.h: all-or-nothing output directories. Files are written into a temporary folder
// beside the target (inside its parent) and renamed into place at the end, so a failed run
// never leaves a half-written directory that looks complete.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string_view>

#include "bvhsim/stats/output_file.h"

namespace bvhsim::render {

/// Writes `bytes` to `file` through FILE.partial and a rename, so `file` is either absent, the
/// old file or complete (output::write_whole: every write checked, FILE.partial removed on
/// failure). Throws std::runtime_error with one line (naming `what`) on failure.
void write_file_atomically(const std::filesystem::path& file, std::string_view bytes,
                           std::string_view what = "file");

class StagedDirectory {
  public:
    /// Creates the temporary folder now (the parent is created when missing), so an
    /// unwritable target fails before any work. Throws std::runtime_error with one line.
    /// The folder is removed when this is destroyed uncommitted, and on SIGINT/SIGTERM.
    explicit StagedDirectory(const std::filesystem::path& target);
    ~StagedDirectory();
    StagedDirectory(const StagedDirectory&) = delete;
    StagedDirectory& operator=(const StagedDirectory&) = delete;

    /// Where to write.
    const std::filesystem::path& path() const { return m_staging; }
    const std::filesystem::path& target() const { return m_target; }
    /// Moves the folder into place. An existing target is replaced only when it is empty or
    /// an earlier bvhsim output (it holds stats.json, table.json or visits.json); else
    /// std::runtime_error.
    void commit();

  private:
    std::filesystem::path m_target, m_staging;
    std::unique_ptr<output::TemporaryPath> m_temporary;
    bool m_committed = false;
};

}  // namespace bvhsim::render
