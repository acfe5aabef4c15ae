// `texture`: the image read through OpenImageIO as RGBA (gray to RGB,
// missing alpha 1), flipped so that t = 0 is the file's bottom row; errors
// name the JSON path and the file; make_frame binds the texture.
#include "scene_test_util.h"
#include "texture_image_util.h"

#include <gtest/gtest.h>

namespace {

using namespace scene_test;

const std::string kTextured =
    R"({"inline": {"primitive": "triangles", "positions": [[0,0,0],[1,0,0],[0,1,0]], "texcoords": [[0,0],[1,0],[0,1]]}})";

tessera::scene::Scene textured_scene(const TempDir& dir, const std::string& file, const std::string& keys = "") {
    return parse(document(object(kTextured, R"("texture": {"file": ")" + file + "\"" + keys + "}")), dir.path());
}

TEST(SceneTexture, RgbaIsFlippedSoThatTZeroIsTheBottomRow) {
    TempDir dir;
    write_png_2x2(dir.path() / "t.png");  // top row red, green; bottom row blue, white (alpha 128)
    const auto s = textured_scene(dir, "t.png");
    const tessera::Texture& tex = *s.objects.at(0).texture->image;
    ASSERT_EQ(tex.width(), 2);
    ASSERT_EQ(tex.level_count(), 2);
    EXPECT_EQ(tex.texel(0, 0, 0), glm::u8vec4(0, 0, 255, 255));      // bottom left: blue
    EXPECT_EQ(tex.texel(0, 1, 0), glm::u8vec4(255, 255, 255, 128));  // bottom right
    EXPECT_EQ(tex.texel(0, 0, 1), glm::u8vec4(255, 0, 0, 255));      // top left: red
    EXPECT_EQ(tex.format(), tessera::TextureFormat::RGBA);
}

TEST(SceneTexture, GrayAndRgbFillChannelsAsOpenGL) {
    TempDir dir;
    write_image(dir.path() / "g.png", 2, 1, 1, {10, 200});
    write_image(dir.path() / "ga.png", 1, 1, 2, {10, 20});
    write_image(dir.path() / "rgb.png", 1, 1, 3, {1, 2, 3});
    EXPECT_EQ(textured_scene(dir, "g.png").objects[0].texture->image->texel(0, 1, 0), glm::u8vec4(200, 200, 200, 255));
    EXPECT_EQ(textured_scene(dir, "ga.png").objects[0].texture->image->texel(0, 0, 0), glm::u8vec4(10, 10, 10, 20));
    EXPECT_EQ(textured_scene(dir, "rgb.png").objects[0].texture->image->texel(0, 0, 0), glm::u8vec4(1, 2, 3, 255));
}

// Other formats through OpenImageIO: float EXR and 16-bit TIFF values are
// converted to 8 bits by clamping to [0, 1] and rounding (no color space
// conversion: texels are taken as stored), JPEG within its loss.
TEST(SceneTexture, ExrTiffAndJpegAreRead) {
    TempDir dir;
    // 2x1 RGB EXR (half floats), top row = the only row: 0.5, 2 (over 1), -1 (under 0); 0.25, 1, 0.
    write_float_image(dir.path() / "t.exr", 2, 1, 3, {0.5f, 2.0f, -1.0f, 0.25f, 1.0f, 0.0f}, OIIO::TypeDesc::HALF);
    const auto exr = textured_scene(dir, "t.exr");
    EXPECT_EQ(exr.objects[0].texture->image->texel(0, 0, 0), glm::u8vec4(128, 255, 0, 255));
    EXPECT_EQ(exr.objects[0].texture->image->texel(0, 1, 0), glm::u8vec4(64, 255, 0, 255));
    // 1x2 RGBA 16-bit TIFF: the top row is t = 1.
    write_float_image(dir.path() / "t.tif", 1, 2, 4, {0.2f, 0.4f, 0.6f, 1.0f, 1.0f, 0.0f, 0.0f, 0.5f},
                      OIIO::TypeDesc::UINT16);
    const auto tif = textured_scene(dir, "t.tif");
    EXPECT_EQ(tif.objects[0].texture->image->texel(0, 0, 1), glm::u8vec4(51, 102, 153, 255));
    EXPECT_EQ(tif.objects[0].texture->image->texel(0, 0, 0), glm::u8vec4(255, 0, 0, 128));
    // An 8x8 flat-colored JPEG.
    std::vector<std::uint8_t> flat(8 * 8 * 3);
    for (std::size_t i = 0; i < flat.size(); i += 3) {
        flat[i] = 200;
        flat[i + 1] = 100;
        flat[i + 2] = 50;
    }
    write_image(dir.path() / "t.jpg", 8, 8, 3, flat);
    const auto jpg = textured_scene(dir, "t.jpg");
    const glm::u8vec4 c = jpg.objects[0].texture->image->texel(0, 3, 4);
    EXPECT_NEAR(c.r, 200, 3);
    EXPECT_NEAR(c.g, 100, 3);
    EXPECT_NEAR(c.b, 50, 3);
    EXPECT_EQ(c.a, 255);
}

TEST(SceneTexture, UnreadableFileNamesPathAndFile) {
    TempDir dir;
    dir.write("bad.png", "not a png");
    const std::string e = error_of(document(object(kTextured, R"("texture": {"file": "bad.png"})")), dir.path());
    EXPECT_TRUE(starts_with(e, "objects[0].texture.file: cannot read '" + (dir.path() / "bad.png").string() + "'")) << e;
}

TEST(SceneTexture, MakeFrameBindsTextureAndTexcoords) {
    TempDir dir;
    write_png_2x2(dir.path() / "t.png");
    const auto s = textured_scene(dir, "t.png", R"(, "min_filter": "linear", "mag_filter": "nearest", "wrap_t": "clamp_to_edge",
                                                   "env": "blend", "env_color": [0.5, 0.25, 1, 1])");
    const tessera::Frame f = s.make_frame();
    ASSERT_EQ(f.draws.size(), 1u);
    const tessera::TextureUnit& u = f.draws[0].state.texture_unit;
    EXPECT_EQ(u.texture, s.objects[0].texture->image.get());
    EXPECT_EQ(u.min_filter, tessera::TextureFilter::Linear);
    EXPECT_EQ(u.mag_filter, tessera::TextureFilter::Nearest);
    EXPECT_EQ(u.wrap_s, tessera::TextureWrap::Repeat);
    EXPECT_EQ(u.wrap_t, tessera::TextureWrap::ClampToEdge);
    EXPECT_EQ(u.env, tessera::TextureEnv::Blend);
    EXPECT_EQ(u.env_color, glm::vec4(0.5f, 0.25f, 1, 1));
    ASSERT_NE(f.draws[0].mesh.texcoords, nullptr);
    EXPECT_EQ(f.draws[0].mesh.texcoords[1], glm::vec2(1, 0));
    // Untextured objects draw with texturing off.
    const tessera::Frame plain = parse(document(object(kTextured))).make_frame();
    EXPECT_EQ(plain.draws.at(0).state.texture_unit.texture, nullptr);
}

}  // namespace
