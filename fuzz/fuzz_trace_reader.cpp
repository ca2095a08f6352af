// libFuzzer target: the trace reader on arbitrary bytes (traces/FORMAT.md). Every input must
// either read completely or fail with a TraceError; nothing else.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

#include "bvhsim/traces/trace_reader.h"

// libFuzzer's entry point keeps its own name.
extern "C" int LLVMFuzzerTestOneInput(  // NOLINT(readability-identifier-naming)
    const uint8_t* data, size_t size) {
    // TMPDIR decides where (the CTest replay points it into the build tree); the file is
    // removed after each input so that no run leaves it behind.
    static const std::string path = (std::filesystem::temp_directory_path() /
                                     ("bvhsim_fuzz_trace_" + std::to_string(getpid()) + ".trace"))
                                        .string();
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return 0;
    std::fwrite(data, 1, size, file);
    std::fclose(file);
    try {
        bvhsim::traces::TraceReader reader(path);
        bvhsim::traces::TraceBlock block;
        while (reader.next(block)) {
        }
    } catch (const bvhsim::traces::TraceError&) {
    }
    std::remove(path.c_str());
    return 0;
}
