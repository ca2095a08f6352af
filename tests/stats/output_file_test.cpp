// bvhsim/stats/output_file.h: a file is complete or absent, a failed write is an error with
// nothing left behind, and SIGTERM removes the registered temporary paths. The faults run in a
// child process (a file-size limit, a signal), so this process is left as it was.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "bvhsim/stats/output_file.h"

namespace {

namespace fs = std::filesystem;
using bvhsim::output::PartialFile;
using bvhsim::output::TemporaryPath;
using bvhsim::output::WriteError;

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::path(BVHSIM_BINARY_DIR) / "test_tmp" / "output_file" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// Runs `body` in a child process; its wait status.
int in_child(const std::function<int()>& body) {
    const pid_t pid = fork();
    if (pid == 0) _exit(body());
    int status = 0;
    waitpid(pid, &status, 0);
    return status;
}

// Files may grow to `bytes` (SIGXFSZ ignored: a write past it fails with EFBIG).
void limit_file_size(rlim_t bytes) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{bytes, bytes};
    setrlimit(RLIMIT_FSIZE, &limit);
}

TEST(OutputFile, WriteWholeReplacesTheFileOnlyWhenComplete) {
    const fs::path dir = scratch("whole");
    bvhsim::output::write_whole(dir / "a.txt", "previous\n");
    bvhsim::output::write_whole(dir / "a.txt", "second\n");
    EXPECT_EQ(read_text(dir / "a.txt"), "second\n");
    // Past a file-size limit: an error naming the file, the old file kept, no partial file.
    const int status = in_child([&] {
        limit_file_size(4);
        try {
            bvhsim::output::write_whole(dir / "a.txt", "longer than four bytes\n", "stats");
        } catch (const WriteError& error) {
            const std::string what = error.what();
            return what.find("cannot write the stats") != std::string::npos &&
                           what.find("File too large") != std::string::npos
                       ? 0
                       : 3;
        }
        return 4;
    });
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
    EXPECT_EQ(read_text(dir / "a.txt"), "second\n");
    EXPECT_FALSE(fs::exists(dir / "a.txt.partial"));
    EXPECT_THROW(bvhsim::output::write_whole(dir / "no" / "such" / "b.txt", "x"), WriteError);
}

TEST(OutputFile, APartialFileIsRemovedUnlessCommitted) {
    const fs::path dir = scratch("partial");
    {
        PartialFile file(dir / "t.bin", "trace");
        file.write("abc", 3);
        EXPECT_TRUE(fs::exists(dir / "t.bin.partial"));
    }
    EXPECT_FALSE(fs::exists(dir / "t.bin.partial"));
    EXPECT_FALSE(fs::exists(dir / "t.bin"));
    PartialFile file(dir / "t.bin", "trace");
    file.write("abc", 3);
    file.commit();
    EXPECT_EQ(read_text(dir / "t.bin"), "abc");
    EXPECT_FALSE(fs::exists(dir / "t.bin.partial"));
    // A write that fails removes the partial file at once.
    const int status = in_child([&] {
        limit_file_size(2);
        PartialFile big(dir / "u.bin", "trace");
        try {
            big.write("abcdef", 6);
        } catch (const WriteError&) {
            return fs::exists(dir / "u.bin.partial") ? 5 : 0;
        }
        return 6;
    });
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(OutputFile, SigtermRemovesTheTemporaryPathsAndEndsByTheSignal) {
    const fs::path dir = scratch("sigterm");
    const int status = in_child([&] {
        bvhsim::output::install_interrupt_cleanup("output_file_test");
        fs::create_directories(dir / ".staged" / "inner");
        std::ofstream(dir / ".staged" / "inner" / "x.png") << "png";
        const TemporaryPath staged(dir / ".staged");
        PartialFile trace(dir / "t.trace", "trace");
        trace.write("abc", 3);
        kill(getpid(), SIGTERM);
        for (int i = 0; i < 500; ++i) usleep(10000);  // the cleanup thread ends the process
        return 7;
    });
    ASSERT_TRUE(WIFSIGNALED(status)) << status;
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_FALSE(fs::exists(dir / ".staged"));
    EXPECT_FALSE(fs::exists(dir / "t.trace.partial"));
}

}  // namespace
