#include "bvhsim/render/output_dir.h"

#include <stdexcept>
#include <string>
#include <system_error>

#include <unistd.h>

#include "bvhsim/stats/output_file.h"

namespace bvhsim::render {
namespace fs = std::filesystem;
namespace {

bool replaceable(const fs::path& dir) {
    std::error_code error;
    return fs::is_empty(dir, error) || fs::exists(dir / "stats.json") ||
           fs::exists(dir / "table.json") || fs::exists(dir / "visits.json");
}

}  // namespace

void write_file_atomically(const fs::path& file, std::string_view bytes, std::string_view what) {
    output::write_whole(file, bytes, what);
}

StagedDirectory::StagedDirectory(const fs::path& target) {
    m_target = fs::absolute(target).lexically_normal();
    if (m_target.filename().empty()) m_target = m_target.parent_path();
    std::error_code error;
    if (fs::exists(m_target, error) && !fs::is_directory(m_target, error))
        throw std::runtime_error("cannot write " + target.string() + ": it is not a directory");
    const fs::path parent = m_target.parent_path();
    if (!fs::exists(parent, error)) fs::create_directories(parent, error);
    if (error)
        throw std::runtime_error("cannot create " + parent.string() + ": " + error.message());
    m_staging = parent / ("." + m_target.filename().string() + ".partial-" +
                          std::to_string(static_cast<long>(::getpid())));
    m_temporary = std::make_unique<output::TemporaryPath>(m_staging);
    fs::remove_all(m_staging, error);
    if (!fs::create_directory(m_staging, error) || error)
        throw std::runtime_error("cannot write into " + parent.string() + ": " +
                                 (error ? error.message() : std::string("not created")));
}

StagedDirectory::~StagedDirectory() {
    if (m_committed) return;
    const output::WriteGuard guard;
    std::error_code error;
    fs::remove_all(m_staging, error);
}

void StagedDirectory::commit() {
    const output::WriteGuard guard;  // an interrupt waits: never half a swap
    std::error_code error;
    fs::path old;
    if (fs::exists(m_target, error)) {
        if (!replaceable(m_target))
            throw std::runtime_error(m_target.string() +
                                     " exists and is not a bvhsim output; not replacing it");
        old = m_staging;
        old += ".old";
        fs::rename(m_target, old, error);
        if (error)
            throw std::runtime_error("cannot replace " + m_target.string() + ": " +
                                     error.message());
    }
    fs::rename(m_staging, m_target, error);
    if (error)
        throw std::runtime_error("cannot create " + m_target.string() + ": " + error.message());
    m_committed = true;
    m_temporary->release();
    if (!old.empty()) fs::remove_all(old, error);
}

}  // namespace bvhsim::render
