// Output images are byte-reproducible (render/src/image.cpp): no timestamp or host name
// in the EXR or PNG metadata, so two identical writes give identical files.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "bvhsim/render/image.h"

namespace bvhsim::render {
namespace {

std::string bytes_of(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(Images, IdenticalWritesGiveIdenticalBytes) {
    const auto dir = std::filesystem::path(BVHSIM_BINARY_DIR) / "test_tmp" / "render_reproducible";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    Image image(16, 8);
    for (std::size_t i = 0; i < image.size(); ++i)
        image.pixels[i] = glm::vec3(0.01f * static_cast<float>(i), 0.5f, 2.0f);
    for (int copy = 0; copy < 2; ++copy) {
        write_exr(image, (dir / ("a" + std::to_string(copy) + ".exr")).string());
        write_png(image, (dir / ("a" + std::to_string(copy) + ".png")).string());
        // Past a one-second boundary, so that a timestamp (EXR capDate, PNG tIME) would differ.
        if (copy == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    }
    char host[256] = {};
    gethostname(host, sizeof host - 1);
    const std::regex timestamp(R"(\d{4}[:-]\d\d[:-]\d\d[ T]\d\d:\d\d:\d\d)");
    for (const char* ext : {".exr", ".png"}) {
        SCOPED_TRACE(ext);
        const std::string first = bytes_of(dir / (std::string("a0") + ext));
        ASSERT_FALSE(first.empty());
        EXPECT_EQ(first, bytes_of(dir / (std::string("a1") + ext)));
        EXPECT_FALSE(std::regex_search(first, timestamp));
        if (std::string(host).size() >= 3) {
            EXPECT_EQ(first.find(host), std::string::npos);
        }
    }
}

}  // namespace
}  // namespace bvhsim::render
