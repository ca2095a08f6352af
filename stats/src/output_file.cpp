#include "bvhsim/stats/output_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <mutex>
#include <shared_mutex>
#include <system_error>
#include <thread>

namespace bvhsim::output {
namespace fs = std::filesystem;
namespace {

// Writers hold it shared; the interrupt cleanup holds it exclusively from the moment it starts
// until the process ends, so no write is cut in two and none starts after the cleanup.
std::shared_mutex& write_lock() {
    static std::shared_mutex lock;
    return lock;
}

struct Registry {
    std::mutex lock;
    std::map<const void*, fs::path> paths;  // by the TemporaryPath or PartialFile holding them
};

Registry& registry() {
    static Registry r;
    return r;
}

void register_path(const void* owner, const fs::path& path) {
    std::lock_guard<std::mutex> hold(registry().lock);
    registry().paths[owner] = path;
}

void unregister_path(const void* owner) {
    std::lock_guard<std::mutex> hold(registry().lock);
    registry().paths.erase(owner);
}

std::string reason(int error) {
    return std::strerror(error);
}

// Writes all of `bytes` to `fd`, retrying short writes and EINTR; 0 or the errno.
int write_all(int fd, const char* bytes, size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, bytes, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return n < 0 ? errno : EIO;
        bytes += n;
        size -= static_cast<size_t>(n);
    }
    return 0;
}

int open_partial(const std::string& partial) {
    int fd;
    do {
        fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    } while (fd < 0 && errno == EINTR);
    return fd;
}

// The interrupt: the handler only writes the signal's number to a pipe (async-signal-safe);
// this thread does the cleanup with ordinary code.
int g_signal_pipe[2] = {-1, -1};

void on_signal(int signal_number) {
    const unsigned char byte = static_cast<unsigned char>(signal_number);
    const int saved = errno;
    [[maybe_unused]] const ssize_t n = ::write(g_signal_pipe[1], &byte, 1);
    errno = saved;
}

// Removes `path` (a file or a folder); retried briefly, as a child process (the FLIP or plot
// script) may still be creating a file inside a folder being removed.
void remove_path(const fs::path& path) {
    for (int attempt = 0; attempt < 50; ++attempt) {
        std::error_code error;
        fs::remove_all(path, error);
        if (!fs::exists(fs::symlink_status(path, error))) return;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

[[noreturn]] void clean_up_and_die(int signal_number, const std::string& prefix) {
    write_lock().lock();  // never released: the process ends below
    {
        std::lock_guard<std::mutex> hold(registry().lock);
        for (const auto& [owner, path] : registry().paths) remove_path(path);
    }
    const char* name = signal_number == SIGINT ? "SIGINT" : "SIGTERM";
    std::fprintf(stderr, "%s: interrupted by %s; partial outputs removed\n", prefix.c_str(), name);
    std::fflush(stderr);
    std::signal(signal_number, SIG_DFL);
    std::raise(signal_number);  // ends the process as the signal would have
    std::_Exit(128 + signal_number);
}

void cleanup_thread(std::string prefix) {
    for (;;) {
        unsigned char byte = 0;
        const ssize_t n = ::read(g_signal_pipe[0], &byte, 1);
        if (n == 1) clean_up_and_die(byte, prefix);
        if (n < 0 && errno == EINTR) continue;
        return;
    }
}

}  // namespace

void write_whole(const fs::path& file, std::string_view bytes, std::string_view what) {
    const std::string partial = file.string() + ".partial";
    const std::string label(what);
    std::shared_lock<std::shared_mutex> hold(write_lock());
    const int fd = open_partial(partial);
    if (fd < 0)
        throw WriteError("cannot write the " + label + " " + partial + ": " + reason(errno));
    int error = write_all(fd, bytes.data(), bytes.size());
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error == 0 && ::rename(partial.c_str(), file.c_str()) != 0) error = errno;
    if (error != 0) {
        ::unlink(partial.c_str());
        throw WriteError("cannot write the " + label + " " + file.string() + ": " + reason(error));
    }
}

PartialFile::PartialFile(fs::path file, std::string what)
    : m_file(std::move(file)), m_partial(m_file.string() + ".partial"), m_what(std::move(what)) {
    std::shared_lock<std::shared_mutex> hold(write_lock());
    m_fd = open_partial(m_partial);
    if (m_fd < 0)
        throw WriteError("cannot write the " + m_what + " " + m_partial + ": " + reason(errno));
    register_path(this, m_partial);
}

PartialFile::~PartialFile() {
    if (m_fd < 0) return;
    std::shared_lock<std::shared_mutex> hold(write_lock());
    ::close(m_fd);
    ::unlink(m_partial.c_str());
    unregister_path(this);
}

void PartialFile::fail(const std::string& step, int error) {
    if (m_fd >= 0) ::close(m_fd);
    m_fd = -1;
    ::unlink(m_partial.c_str());
    unregister_path(this);
    throw WriteError(step + " the " + m_what + " " + m_file.string() + " failed: " + reason(error));
}

void PartialFile::write(const void* data, size_t size) {
    std::shared_lock<std::shared_mutex> hold(write_lock());
    if (m_fd < 0) throw WriteError("writing the " + m_what + " after it was finished");
    if (const int error = write_all(m_fd, static_cast<const char*>(data), size))
        fail("writing", error);
}

void PartialFile::commit() {
    std::shared_lock<std::shared_mutex> hold(write_lock());
    const int fd = m_fd;
    m_fd = -1;
    if (::close(fd) != 0) fail("closing", errno);
    if (::rename(m_partial.c_str(), m_file.c_str()) != 0) fail("moving into place", errno);
    unregister_path(this);
}

TemporaryPath::TemporaryPath(fs::path path) : m_path(std::move(path)) {
    register_path(this, m_path);
}

TemporaryPath::~TemporaryPath() {
    release();
}

void TemporaryPath::release() {
    if (m_registered) unregister_path(this);
    m_registered = false;
}

WriteGuard::WriteGuard() {
    write_lock().lock_shared();
}

WriteGuard::~WriteGuard() {
    write_lock().unlock_shared();
}

void install_interrupt_cleanup(std::string prefix) {
    std::signal(SIGPIPE, SIG_IGN);
    if (g_signal_pipe[0] >= 0 || ::pipe2(g_signal_pipe, O_CLOEXEC) != 0) return;
    std::thread(cleanup_thread, std::move(prefix)).detach();
    struct sigaction action = {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

void check_stdout() {
    // std::cout shares stdout's buffer (synced with stdio): its flush may be the write that
    // fails, so errno is kept from whichever fails first.
    errno = 0;
    std::cout.flush();
    int error = errno;
    const bool flushed = std::fflush(stdout) == 0;
    if (error == 0) error = errno;
    if (flushed && !std::ferror(stdout) && std::cout.good()) return;
    throw WriteError("cannot write standard output: " +
                     (error != 0 ? reason(error) : std::string("write error")));
}

}  // namespace bvhsim::output
