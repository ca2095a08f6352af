// codec_loader.cpp: finds and loads the codec module (see image_codecs.h).
#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <system_error>

#include "codec_module.h"

namespace bvhsim::image_codecs {
namespace {

constexpr const char* kModulePath = "lib/bvhsim/libbvhsim_openimageio.so";

std::optional<std::filesystem::path> find_module() {
    if (const char* path = std::getenv("BVHSIM_IMAGE_CODECS"); path && *path) return path;
    std::error_code error;
    // Linux: the running executable, whatever the working directory or argv[0].
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) return std::nullopt;
    for (std::filesystem::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
        const std::filesystem::path candidate = dir / kModulePath;
        if (std::filesystem::is_regular_file(candidate, error)) return candidate;
        if (dir == dir.parent_path()) break;  // the root
    }
    return std::nullopt;
}

const ImageCodecs& load_module() {
    const std::optional<std::filesystem::path> path = find_module();
    if (!path)
        throw std::runtime_error(std::string("image codecs not found: no ") + kModulePath +
                                 " beside the executable or above it (set BVHSIM_IMAGE_CODECS)");
    // Never unloaded: the codecs serve until the process exits.
    void* module = dlopen(path->c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module)
        throw std::runtime_error("cannot load the image codecs " + path->string() + ": " +
                                 dlerror());
    using Entry = const ImageCodecs* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(module, BVHSIM_IMAGE_CODECS_ENTRY_NAME));
    if (!entry)
        throw std::runtime_error("cannot load the image codecs " + path->string() +
                                 ": no " BVHSIM_IMAGE_CODECS_ENTRY_NAME " (a stale module?)");
    return *entry();
}

}  // namespace

const ImageCodecs& image_codecs() {
    static const ImageCodecs& codecs = load_module();  // a throw leaves it for the next call
    return codecs;
}

}  // namespace bvhsim::image_codecs
