/// @file
/// tessera: 2D textures and how a draw samples them (OpenGL ES 1.1, one
/// texture unit; docs/scene-format.md, "texture"; docs/pipeline.md section 6).
///
/// A Texture owns an RGBA8 mip chain. Texel rows are stored bottom row
/// first: row 0 is texture coordinate t = 0, as glTexImage2D takes them (an
/// image file, written top row first, must be flipped; the scene loader
/// does). A draw borrows a Texture through DrawState::texture_unit; the
/// Texture must stay alive and unchanged until that frame has finished.
///
/// Sizes: any width and height in 1..16384, not only powers of two (OpenGL
/// ES 1.1 asks for powers of two; tessera accepts what desktop OpenGL 2.0
/// accepts, with its level sizes). Level n+1 is max(1, floor(size_n / 2))
/// in each direction, down to 1x1. Generated levels are box filtered: texel
/// (i, j) of level n+1 is the mean of texels 2i..2i+1 by 2j..2j+1 of level
/// n, rounded to nearest; where level n is odd in a direction, the last
/// texel of level n+1 also takes the leftover row or column (a 3-texel
/// box), so every texel of level n counts (the 1x1 level of a 3x3 image is
/// the mean of its 9 texels), and a dimension already 1 is kept (a 1x2 box).
#pragma once

#include <tessera/export.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tessera {

enum class TextureFilter : std::uint8_t {
    Nearest, Linear, NearestMipmapNearest, LinearMipmapNearest, NearestMipmapLinear, LinearMipmapLinear
};
enum class TextureWrap : std::uint8_t { Repeat, ClampToEdge };
/// The texture environment (OpenGL ES 1.1 table 3.15).
enum class TextureEnv : std::uint8_t { Modulate, Replace, Decal, Add, Blend };

/// Which channels the texels really have (glTexImage2D's base internal
/// format). Texels are always stored as RGBA8, missing channels filled as
/// OpenGL fills them (luminance to RGB, alpha 1, RGB of an alpha texture 0);
/// the format decides which row of the texture environment table applies:
/// without alpha (RGB, Luminance) the fragment keeps its alpha in every
/// mode, without color (Alpha) it keeps its color.
enum class TextureFormat : std::uint8_t { RGBA, RGB, Luminance, LuminanceAlpha, Alpha };

/// One image of RGBA8 texels, bottom row first (row 0 is t = 0).
struct TextureImage {
    int width = 0, height = 0;
    const std::uint8_t* rgba = nullptr;  ///< borrowed; width * 4 bytes per row
    std::size_t row_stride = 0;          ///< bytes between rows; 0 means width * 4
};

class TESSERA_API Texture {
public:
    static constexpr int kMaxSize = 16384;

    /// Copies `level0` and generates every smaller level by box filtering.
    /// Throws tessera::Error for a size outside 1..kMaxSize, null texels or
    /// a row stride below width * 4.
    explicit Texture(const TextureImage& level0, TextureFormat format = TextureFormat::RGBA);
    /// Same, from arguments.
    Texture(int width, int height, const std::uint8_t* rgba, std::size_t row_stride = 0,
            TextureFormat format = TextureFormat::RGBA);

    /// Copies a complete chain given level by level (glTexImage2D per
    /// level): levels[n] must be max(1, floor(width / 2^n)) by
    /// max(1, floor(height / 2^n)), down to 1x1. Throws tessera::Error naming
    /// the first level that does not fit.
    static Texture from_levels(const std::vector<TextureImage>& levels, TextureFormat format = TextureFormat::RGBA);

    int width() const { return levels_[0].width; }
    int height() const { return levels_[0].height; }
    TextureFormat format() const { return format_; }
    int level_count() const { return static_cast<int>(levels_.size()); }
    int level_width(int level) const { return levels_.at(level).width; }
    int level_height(int level) const { return levels_.at(level).height; }
    /// Texels of a level, tightly packed, bottom row first; each texel is
    /// 4 bytes R, G, B, A in memory (a little-endian uint32 R | G << 8 | ...).
    const std::uint32_t* level_texels(int level) const { return texels_.data() + levels_.at(level).offset; }
    /// One texel as RGBA bytes (x, y within the level).
    glm::u8vec4 texel(int level, int x, int y) const;

private:
    struct Level {
        int width, height;
        std::size_t offset;  // in texels_
    };
    Texture() = default;
    void append_level(const TextureImage& image, const char* what);

    std::vector<std::uint32_t> texels_;
    std::vector<Level> levels_;
    TextureFormat format_ = TextureFormat::RGBA;
};

/// The texture unit of a draw: the bound texture and how it is sampled.
/// Defaults are OpenGL ES 1.1's (and the scene format's).
struct TextureUnit {
    const Texture* texture = nullptr;  ///< borrowed; nullptr: texturing off
    TextureFilter min_filter = TextureFilter::NearestMipmapLinear;
    TextureFilter mag_filter = TextureFilter::Linear;  ///< Nearest or Linear only
    TextureWrap wrap_s = TextureWrap::Repeat;
    TextureWrap wrap_t = TextureWrap::Repeat;
    TextureEnv env = TextureEnv::Modulate;
    glm::vec4 env_color{0.0f};  ///< used by Blend; clamped to [0,1] when drawn
};

}  // namespace tessera
