// output_file.h: every file a command writes is written whole or not at all, and every failed
// write is an error (docs/conventions.md §5). A file goes to FILE.partial, each write checked
// (a short write retried, ENOSPC, EFBIG and EIO reported), then closed (checked) and renamed
// over FILE; any failure removes FILE.partial. Temporary paths that live longer than one call
// (a staged output folder, a trace being streamed) are registered, and SIGINT or SIGTERM
// removes them before the process ends (install_interrupt_cleanup).
#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace bvhsim::output {

/// A failed write: one line naming what was written, the path and the system's reason.
struct WriteError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Writes `bytes` to `file` through FILE.partial and a rename: `file` is afterwards the old
/// file (or absent) or complete. `what` names the file in the error ("stats", "image").
void write_whole(const std::filesystem::path& file, std::string_view bytes,
                 std::string_view what = "file");

/// A file written in pieces (a trace): FILE.partial until commit() renames it. Destroyed
/// without commit(), or on SIGINT/SIGTERM, the partial file is removed.
class PartialFile {
  public:
    PartialFile(std::filesystem::path file, std::string what);
    ~PartialFile();
    PartialFile(const PartialFile&) = delete;
    PartialFile& operator=(const PartialFile&) = delete;

    void write(const void* data, size_t size);
    /// Closes (checked) and renames the file into place.
    void commit();
    const std::string& partial_path() const { return m_partial; }

  private:
    void fail(const std::string& step, int error);

    std::filesystem::path m_file;
    std::string m_partial, m_what;
    int m_fd = -1;
};

/// Registers a temporary file or folder for removal on SIGINT/SIGTERM while this lives.
class TemporaryPath {
  public:
    explicit TemporaryPath(std::filesystem::path path);
    ~TemporaryPath();
    TemporaryPath(const TemporaryPath&) = delete;
    TemporaryPath& operator=(const TemporaryPath&) = delete;
    /// The path is no longer temporary (renamed into place): an interrupt leaves it.
    void release();

  private:
    std::filesystem::path m_path;
    bool m_registered = true;
};

/// Holds back the interrupt cleanup while a file is written or renamed, so an interrupt never
/// removes a folder halfway through a rename or leaves a file it was creating.
class WriteGuard {
  public:
    WriteGuard();
    ~WriteGuard();
    WriteGuard(const WriteGuard&) = delete;
    WriteGuard& operator=(const WriteGuard&) = delete;
};

/// On SIGINT and SIGTERM: waits for a write in progress, removes every registered temporary
/// path, prints "`prefix`: interrupted by SIGTERM; partial outputs removed" on stderr and
/// ends the process by the signal. Ignores SIGPIPE, so a closed pipe is a checked write error
/// (EPIPE) rather than a death that leaves temporary files. Call once, early in main().
void install_interrupt_cleanup(std::string prefix);

/// Throws WriteError when standard output could not be written (flushes it first).
void check_stdout();

}  // namespace bvhsim::output
