// glTF textures that real files hold (scene/src/gltf_image_loader.cpp): an image
// OpenImageIO cannot read from memory is decoded from its file; a missing or undecodable one
// leaves its materials with their factors and ONE warning line that counts them.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include "bvhsim/scene/gltf_loader.h"
#include "gltf_test_files.h"

namespace bvhsim::scene {
namespace {

/// One triangle; each image of `uris` is the base colour texture of one material
/// (plus, for material 0, the emissive texture too).
std::string textured_gltf(const std::vector<std::string>& uris) {
    std::string images, textures, materials;
    for (std::size_t i = 0; i < uris.size(); ++i) {
        const std::string n = std::to_string(i), sep = i ? ", " : "";
        images += sep + R"({"uri": ")" + uris[i] + R"("})";
        textures += sep + R"({"source": )" + n + "}";
        materials +=
            sep + R"({"name": "m)" + n +
            R"(", "pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.4, 0.6, 1], )" +
            R"("baseColorTexture": {"index": )" + n + "}}" +
            (i == 0 ? R"(, "emissiveTexture": {"index": 0}, "emissiveFactor": [1, 1, 1])" : "") +
            "}";
    }
    std::string text = test::one_triangle_gltf(R"("mesh": 0)");
    const std::string extra = R"(, "images": [)" + images + R"(], "textures": [)" + textures +
                              R"(], "materials": [)" + materials + "]";
    text.insert(text.rfind('}'), extra);
    return text;
}

void write_sgi(const std::filesystem::path& file) {
    auto out = OIIO::ImageOutput::create(file.string());
    ASSERT_TRUE(out) << OIIO::geterror();
    const OIIO::ImageSpec spec(4, 2, 3, OIIO::TypeDesc::UINT8);
    std::vector<unsigned char> pixels(4 * 2 * 3);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = static_cast<unsigned char>(i * 10);
    ASSERT_TRUE(out->open(file.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, pixels.data()));
    ASSERT_TRUE(out->close());
}

struct Loaded {
    Scene scene;
    std::vector<std::string> warnings;
};

Loaded load(const std::filesystem::path& file) {
    Loaded loaded;
    GltfLoadOptions options;
    options.warn = [&](const std::string& w) { loaded.warnings.push_back(w); };
    loaded.scene = load_gltf(file, options);
    return loaded;
}

TEST(GltfTextures, AnSgiImageIsDecodedFromItsFile) {
    const auto dir = test::scratch_dir("SgiTexture");
    write_sgi(dir / "bark.rgb");
    test::write_file(dir / "sgi.gltf", textured_gltf({"bark.rgb"}));
    const Loaded loaded = load(dir / "sgi.gltf");
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    ASSERT_EQ(loaded.scene.textures.size(), 1u);
    EXPECT_EQ(loaded.scene.textures[0].width, 4);
    EXPECT_EQ(loaded.scene.textures[0].height, 2);
    EXPECT_EQ(loaded.scene.textures[0].rgba8[4], 30);  // texel 1's red: pixels[3] = 30
    EXPECT_EQ(loaded.scene.materials[0].base_color_texture, 0);
}

TEST(GltfTextures, MissingAndUndecodableImagesFallBackWithOneCountedWarning) {
    const auto dir = test::scratch_dir("TextureFallback");
    test::write_file(dir / "garbage.png", "this is not an image at all");
    write_sgi(dir / "good.rgb");
    test::write_file(dir / "fallback.gltf", textured_gltf({"missing.png", "garbage.png", "good.rgb",
                                                           "missing%20too.tga"}));
    const Loaded loaded = load(dir / "fallback.gltf");
    ASSERT_EQ(loaded.warnings.size(), 1u) << "one line, not one per use";
    const std::string& warning = loaded.warnings.front();
    EXPECT_EQ(warning.find('\n'), std::string::npos);
    EXPECT_NE(warning.find("3 of 4 images"), std::string::npos) << warning;
    // Material 0 uses its missing image twice (base colour and emissive): 4 uses in all.
    EXPECT_NE(warning.find("4 material texture(s)"), std::string::npos) << warning;
    const auto& m = loaded.scene.materials;
    EXPECT_EQ(m[0].base_color_texture, -1);
    EXPECT_EQ(m[0].emissive_texture, -1);
    EXPECT_EQ(m[0].base_color_factor, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f)) << "the factor stays";
    EXPECT_EQ(m[1].base_color_texture, -1);
    EXPECT_EQ(m[2].base_color_texture, 2);
    EXPECT_EQ(m[3].base_color_texture, -1);
}

}  // namespace
}  // namespace bvhsim::scene
