// Image metrics of the conformance suite and the accuracy report, between two RGBA8 images of the
// same size (tightly packed, either row order as long as both agree).
// Only RGB is compared: alpha is not part of the acceptance bar.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tessera::conformance {

struct ImageDiff {
    std::size_t pixels = 0;
    std::size_t over_1 = 0;      // pixels with some RGB channel differing by more than 1/255
    std::size_t over_8 = 0;      // ... by more than 8/255
    int max_abs = 0;             // largest channel difference, in 1/255 steps
    double rmse = 0.0;           // root mean square RGB error, in 1/255 steps
    double psnr = 0.0;           // dB, 20*log10(255/rmse); +infinity for identical RGB

    double fraction_over_1() const { return pixels ? double(over_1) / double(pixels) : 0.0; }
    double fraction_over_8() const { return pixels ? double(over_8) / double(pixels) : 0.0; }
    std::string summary() const;  // one line with every figure
};

// Throws std::invalid_argument if the sizes disagree with width*height*4.
ImageDiff compare_rgba8(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width,
                        int height);

// Same, over only the pixels whose byte in `mask` (width*height bytes, the
// images' row order) is nonzero; `pixels` counts those. An empty selection
// gives all-zero figures (and PSNR +infinity).
ImageDiff compare_rgba8_masked(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width,
                               int height, const std::vector<std::uint8_t>& mask);

// Writes a difference image: a dimmed gray copy of `a` where RGB agrees
// within 1/255 (so the place is recognisable); elsewhere the largest channel
// difference amplified (x16, at least 64), red for pixels differing by more
// than 8/255, yellow for smaller differences.
void write_diff_image(const std::filesystem::path& file, const std::vector<std::uint8_t>& a,
                      const std::vector<std::uint8_t>& b, int width, int height);

}  // namespace tessera::conformance
