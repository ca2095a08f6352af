#include "bvhsim/image_codecs/image_codecs.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace bvhsim::image_codecs {
namespace {

bool openimageio_mapped() {
    std::ifstream maps("/proc/self/maps");
    const std::string text{std::istreambuf_iterator<char>(maps), {}};
    return text.find("libOpenImageIO.so") != std::string::npos;
}

std::filesystem::path scratch(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "bvhsim_image_codecs_test";
    std::filesystem::create_directories(dir);
    return dir / name;
}

std::vector<unsigned char> file_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// The point of the module: nothing of OpenImageIO is in a process until the first call (run
// in a fresh process: another test of this one may have loaded it).
TEST(ImageCodecsDeathTest, LoadedOnFirstUseOnly) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            const bool before = openimageio_mapped();
            (void)image_codecs();
            std::exit(!before && openimageio_mapped() ? 3 : 4);
        },
        testing::ExitedWithCode(3), "");
}

// What bvhsim writes: the image encoded in memory (then written by a checked writer) is the
// very file OpenImageIO writes itself, for PNG and OpenEXR.
TEST(ImageCodecs, EncodedInMemoryAreTheBytesOfTheFile) {
    const std::vector<unsigned char> rgb{0, 128, 255, 10, 20, 30, 255, 0, 0, 1, 2, 3};
    const std::vector<float> linear{0.0f, 0.5f, 1.0f, 2.0f, 0.25f, 0.125f,
                                    4.0f, 0.0f, 0.0f, 0.1f, 0.2f,  0.3f};
    const auto png = scratch("encoded.png"), exr = scratch("encoded.exr");
    image_codecs().write_rgb(png.string(), 2, 2, PixelType::kUint8, PixelType::kUint8, rgb.data(),
                             false);
    image_codecs().write_rgb(exr.string(), 2, 2, PixelType::kHalf, PixelType::kFloat, linear.data(),
                             true);
    EXPECT_EQ(image_codecs().encode_rgb(png.string(), 2, 2, PixelType::kUint8, PixelType::kUint8,
                                        rgb.data(), false),
              file_bytes(png));
    EXPECT_EQ(image_codecs().encode_rgb(exr.string(), 2, 2, PixelType::kHalf, PixelType::kFloat,
                                        linear.data(), true),
              file_bytes(exr));
    EXPECT_THROW(image_codecs().encode_rgb("x.unknown", 1, 1, PixelType::kUint8, PixelType::kUint8,
                                           rgb.data(), false),
                 std::runtime_error);
}

TEST(ImageCodecs, PngRoundTripKeepsTheBytesAndSaysTheFileIsEightBit) {
    const std::vector<unsigned char> rgb{0, 128, 255, 10, 20, 30, 255, 0, 0, 1, 2, 3};
    const auto path = scratch("round_trip.png");
    image_codecs().write_rgb(path.string(), 2, 2, PixelType::kUint8, PixelType::kUint8, rgb.data(),
                             false);
    const FloatFile file = image_codecs().read_floats(path.string());
    EXPECT_EQ(file.file_type, PixelType::kUint8);
    ASSERT_EQ(file.pixels.width, 2);
    ASSERT_EQ(file.pixels.height, 2);
    ASSERT_EQ(file.pixels.channels, 3);
    for (size_t i = 0; i < rgb.size(); ++i)
        EXPECT_FLOAT_EQ(file.pixels.values[i], rgb[i] / 255.0f) << i;
}

TEST(ImageCodecs, ExrStoresHalfsAndIsByteReproducible) {
    const std::vector<float> rgb{0.5f, 1.0f / 3.0f, 2.0f, 0.0f, 65504.0f, 1e-3f};
    const auto first = scratch("first.exr");
    const auto second = scratch("second.exr");
    for (const auto& path : {first, second})
        image_codecs().write_rgb(path.string(), 2, 1, PixelType::kHalf, PixelType::kFloat,
                                 rgb.data(), true);
    EXPECT_EQ(file_bytes(first), file_bytes(second));  // no time stamp
    const FloatFile file = image_codecs().read_floats(first.string());
    EXPECT_EQ(file.file_type, PixelType::kHalf);
    EXPECT_EQ(file.pixels.values[0], 0.5f);         // exact in half
    EXPECT_NE(file.pixels.values[1], 1.0f / 3.0f);  // rounded to half
    EXPECT_NEAR(file.pixels.values[1], 1.0f / 3.0f, 1e-3f);
}

TEST(ImageCodecs, DecodesFromMemoryAndRefusesImagesAboveTheSizeLimit) {
    const std::vector<unsigned char> rgb(4 * 3 * 3, 77);
    const auto path = scratch("decode.png");
    image_codecs().write_rgb(path.string(), 4, 3, PixelType::kUint8, PixelType::kUint8, rgb.data(),
                             false);
    const std::vector<unsigned char> bytes = file_bytes(path);
    Pixels<unsigned char> pixels;
    std::string problem;
    ASSERT_TRUE(
        image_codecs().decode_uint8(bytes.data(), bytes.size(), "image.png", 16, pixels, problem))
        << problem;
    EXPECT_EQ(pixels.width, 4);
    EXPECT_EQ(pixels.height, 3);
    EXPECT_EQ(pixels.values, rgb);
    EXPECT_FALSE(
        image_codecs().decode_uint8(bytes.data(), bytes.size(), "image.png", 3, pixels, problem));
    EXPECT_EQ(problem, "unsupported size or channel count");
    EXPECT_FALSE(
        image_codecs().decode_file_uint8(scratch("missing.png").string(), 16, pixels, problem));
    EXPECT_NE(problem.find("cannot open"), std::string::npos) << problem;
}

TEST(ImageCodecs, AnUnwritablePathThrowsOneLine) {
    const std::vector<unsigned char> rgb(3, 0);
    try {
        image_codecs().write_rgb("/nonexistent-dir/x.png", 1, 1, PixelType::kUint8,
                                 PixelType::kUint8, rgb.data(), false);
        FAIL() << "no throw";
    } catch (const std::runtime_error& e) {
        const std::string message = e.what();
        EXPECT_EQ(message.rfind("cannot write /nonexistent-dir/x.png", 0), 0u) << message;
    }
}

// A missing module is a clear error, and the next call may still load the right one. Run in a
// fresh process: the module may already be loaded in this one.
TEST(ImageCodecsDeathTest, AMissingModuleIsAClearErrorAndLeavesTheNextCallFree) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            setenv("BVHSIM_IMAGE_CODECS", "/nonexistent/libbvhsim_openimageio.so", 1);
            try {
                (void)image_codecs();
            } catch (const std::runtime_error& e) {
                std::cerr << e.what() << '\n';
                unsetenv("BVHSIM_IMAGE_CODECS");
                (void)image_codecs();  // found beside the executable's build tree now
                std::exit(openimageio_mapped() ? 3 : 4);
            }
            std::exit(5);
        },
        testing::ExitedWithCode(3),
        "cannot load the image codecs /nonexistent/libbvhsim_openimageio.so: .*");
}

}  // namespace
}  // namespace bvhsim::image_codecs
