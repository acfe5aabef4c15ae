// Mip level sizes and the box filter that makes each level from the one
// above (texture.h states the rules for odd sizes).
#pragma once

#include <cstdint>

namespace tessera::detail {

inline int next_level_size(int size) { return size > 1 ? size / 2 : 1; }

inline int level_size(int size0, int level) {
    for (int n = 0; n < level; ++n) size0 = next_level_size(size0);
    return size0;
}

// Levels down to 1x1 (OpenGL's floor(log2(max(w, h))) + 1).
inline int mip_level_count(int width, int height) {
    int n = 1;
    while (width > 1 || height > 1) {
        width = next_level_size(width);
        height = next_level_size(height);
        ++n;
    }
    return n;
}

// The source texels [first, first + count) that destination texel i covers
// along one direction of sizes src -> dst.
struct BoxSpan {
    int first, count;
};
inline BoxSpan box_span(int i, int src, int dst) {
    if (src == dst) return {i, 1};                 // this direction is already 1
    if (i == dst - 1 && (src & 1)) return {2 * i, 3};  // odd: the last texel takes the leftover
    return {2 * i, 2};
}

// dst (dw x dh) from src (sw x sh), both tightly packed RGBA8 words.
inline void box_filter_level(const std::uint32_t* src, int sw, int sh, std::uint32_t* dst, int dw, int dh) {
    for (int j = 0; j < dh; ++j) {
        const BoxSpan sy = box_span(j, sh, dh);
        for (int i = 0; i < dw; ++i) {
            const BoxSpan sx = box_span(i, sw, dw);
            std::uint32_t sum[4] = {0, 0, 0, 0};
            for (int y = sy.first; y < sy.first + sy.count; ++y)
                for (int x = sx.first; x < sx.first + sx.count; ++x) {
                    const std::uint32_t v = src[std::size_t(y) * sw + x];
                    for (int k = 0; k < 4; ++k) sum[k] += (v >> (8 * k)) & 0xffu;
                }
            const std::uint32_t n = std::uint32_t(sx.count * sy.count);
            std::uint32_t out = 0;
            for (int k = 0; k < 4; ++k) out |= ((sum[k] * 2 + n) / (2 * n)) << (8 * k);  // nearest, halves up
            dst[std::size_t(j) * dw + i] = out;
        }
    }
}

}  // namespace tessera::detail
