// tessera::Texture: level sizes, the box filter (texture.h), row strides,
// complete chains given level by level, and the errors.
#include <tessera/error.h>
#include <tessera/texture.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace {

using tessera::Texture;
using tessera::TextureImage;

// A w x h image whose channel k of texel (x, y) is f(x, y, k).
template <class F>
std::vector<std::uint8_t> image(int w, int h, F f) {
    std::vector<std::uint8_t> px(std::size_t(w) * h * 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k) px[(std::size_t(y) * w + x) * 4 + k] = std::uint8_t(f(x, y, k));
    return px;
}

TEST(TextureMips, PowerOfTwoChainIsTheRounded2x2Mean) {
    const auto px = image(4, 2, [](int x, int y, int k) { return (x * 37 + y * 91 + k * 13) % 256; });
    const Texture t(4, 2, px.data());
    ASSERT_EQ(t.level_count(), 3);
    EXPECT_EQ(t.level_width(1), 2);
    EXPECT_EQ(t.level_height(1), 1);
    EXPECT_EQ(t.level_width(2), 1);
    EXPECT_EQ(t.level_height(2), 1);
    for (int i = 0; i < 2; ++i)
        for (int k = 0; k < 4; ++k) {
            int sum = 0;
            for (int y = 0; y < 2; ++y)
                for (int x = 2 * i; x < 2 * i + 2; ++x) sum += px[(y * 4 + x) * 4 + k];
            EXPECT_EQ(int(t.texel(1, i, 0)[k]), (2 * sum + 4) / 8) << i << " " << k;  // nearest, halves up
        }
    // Level 2 is made from level 1 (a 2x1 box of the rounded values).
    for (int k = 0; k < 4; ++k)
        EXPECT_EQ(int(t.texel(2, 0, 0)[k]), (2 * (t.texel(1, 0, 0)[k] + t.texel(1, 1, 0)[k]) + 2) / 4);
}

TEST(TextureMips, OddSizesLetEveryTexelCount) {
    // 3x3 -> 1x1: the mean of all nine texels, not of the first four.
    const auto px = image(3, 3, [](int x, int y, int) { return x == 2 || y == 2 ? 255 : 0; });
    const Texture t(3, 3, px.data());
    ASSERT_EQ(t.level_count(), 2);
    EXPECT_EQ(int(t.texel(1, 0, 0).r), (2 * 5 * 255 + 9) / 18);  // 5 of 9 texels are 255
    // 5x1 -> 2x1: texels {0,1} and {2,3,4}; the height stays 1.
    const auto row = image(5, 1, [](int x, int, int) { return x * 10; });
    const Texture r(5, 1, row.data());
    ASSERT_EQ(r.level_count(), 3);
    EXPECT_EQ(r.level_width(1), 2);
    EXPECT_EQ(r.level_height(1), 1);
    EXPECT_EQ(int(r.texel(1, 0, 0).r), 5);   // (0 + 10) / 2
    EXPECT_EQ(int(r.texel(1, 1, 0).r), 30);  // (20 + 30 + 40) / 3
    EXPECT_EQ(int(r.texel(2, 0, 0).r), 18);  // (5 + 30) / 2 = 17.5, rounded up
}

TEST(TextureMips, RowStrideAndBottomRowFirst) {
    // Rows 12 bytes apart for a 2-texel width; row 0 stays row 0 (t = 0).
    std::vector<std::uint8_t> px(12 * 3, 0xEE);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 2; ++x)
            for (int k = 0; k < 4; ++k) px[y * 12 + x * 4 + k] = std::uint8_t(y * 100 + x * 10 + k);
    const Texture t(TextureImage{2, 3, px.data(), 12});
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 2; ++x) EXPECT_EQ(int(t.texel(0, x, y).g), y * 100 + x * 10 + 1);
    EXPECT_EQ(t.level_texels(0)[2 * 2 + 1], 0x03020100u + 0x01010101u * (200 + 10));  // packed R first
}

TEST(TextureMips, FromLevelsKeepsTheGivenLevels) {
    const auto l0 = image(4, 4, [](int, int, int) { return 10; });
    const auto l1 = image(2, 2, [](int, int, int) { return 200; });  // not the mean of l0
    const auto l2 = image(1, 1, [](int, int, int) { return 7; });
    const Texture t = Texture::from_levels({{4, 4, l0.data()}, {2, 2, l1.data()}, {1, 1, l2.data()}});
    EXPECT_EQ(int(t.texel(1, 1, 1).r), 200);
    EXPECT_EQ(int(t.texel(2, 0, 0).a), 7);
}

TEST(TextureMips, Errors) {
    const auto px = image(4, 4, [](int, int, int) { return 0; });
    EXPECT_THROW(Texture(0, 4, px.data()), tessera::Error);
    EXPECT_THROW(Texture(Texture::kMaxSize + 1, 1, px.data()), tessera::Error);
    EXPECT_THROW(Texture(4, 4, nullptr), tessera::Error);
    EXPECT_THROW(Texture(4, 4, px.data(), 15), tessera::Error);  // stride below 4 * 4
    try {
        (void)Texture::from_levels({{4, 4, px.data()}, {2, 1, px.data()}, {1, 1, px.data()}});
        FAIL() << "expected an error";
    } catch (const tessera::Error& e) {
        EXPECT_STREQ(e.what(), "texture level 1: must be 2x2, got 2x1");
    }
    EXPECT_THROW((void)Texture::from_levels({{4, 4, px.data()}, {2, 2, px.data()}}), tessera::Error);
    EXPECT_THROW((void)Texture(4, 4, px.data()).texel(0, 4, 0), tessera::Error);
}

}  // namespace
