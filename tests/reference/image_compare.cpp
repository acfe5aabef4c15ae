#include "image_compare.h"

#include "image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace tessera::conformance {

namespace {
void check_sizes(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width, int height) {
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
    if (width < 1 || height < 1 || a.size() != n || b.size() != n)
        throw std::invalid_argument("image compare: images are not both " + std::to_string(width) + "x" +
                                    std::to_string(height) + " RGBA8");
}

int channel_diff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, std::size_t i) {
    return std::abs(int(a[i]) - int(b[i]));
}
}  // namespace

std::string ImageDiff::summary() const {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%zu pixels: %zu (%.4f%%) differ by > 1/255, %zu (%.4f%%) by > 8/255, max %d/255, "
                  "RMSE %.4f/255, PSNR %.2f dB",
                  pixels, over_1, 100.0 * fraction_over_1(), over_8, 100.0 * fraction_over_8(), max_abs, rmse,
                  psnr);
    return buf;
}

ImageDiff compare_rgba8_masked(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width,
                               int height, const std::vector<std::uint8_t>& mask) {
    check_sizes(a, b, width, height);
    const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
    if (!mask.empty() && mask.size() != n)
        throw std::invalid_argument("image compare: mask is not width*height bytes");
    ImageDiff d;
    double sum_sq = 0.0;
    for (std::size_t p = 0; p < n; ++p) {
        if (!mask.empty() && mask[p] == 0) continue;
        ++d.pixels;
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) {
            const int e = channel_diff(a, b, p * 4 + c);
            worst = std::max(worst, e);
            sum_sq += double(e) * double(e);
        }
        d.max_abs = std::max(d.max_abs, worst);
        if (worst > 1) ++d.over_1;
        if (worst > 8) ++d.over_8;
    }
    d.rmse = d.pixels ? std::sqrt(sum_sq / (3.0 * double(d.pixels))) : 0.0;
    d.psnr = d.rmse == 0.0 ? std::numeric_limits<double>::infinity() : 20.0 * std::log10(255.0 / d.rmse);
    return d;
}

ImageDiff compare_rgba8(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width,
                        int height) {
    return compare_rgba8_masked(a, b, width, height, {});  // an empty mask selects every pixel
}

void write_diff_image(const std::filesystem::path& file, const std::vector<std::uint8_t>& a,
                      const std::vector<std::uint8_t>& b, int width, int height) {
    check_sizes(a, b, width, height);
    std::vector<std::uint8_t> out(a.size());
    for (std::size_t p = 0; p < out.size() / 4; ++p) {
        int worst = 0;
        for (std::size_t c = 0; c < 3; ++c) worst = std::max(worst, channel_diff(a, b, p * 4 + c));
        const std::uint8_t* pa = &a[p * 4];
        const int gray = (int(pa[0]) + int(pa[1]) + int(pa[2])) / 12;  // a quarter of the mean
        std::uint8_t* o = &out[p * 4];
        o[3] = 255;
        if (worst <= 1) {
            o[0] = o[1] = o[2] = static_cast<std::uint8_t>(gray);
            continue;
        }
        const auto amp = static_cast<std::uint8_t>(std::clamp(std::max(64, worst * 16), 0, 255));
        o[0] = amp;
        o[1] = worst > 8 ? 0 : amp;
        o[2] = 0;
    }
    apps::write_rgba8(file.string(), width, height, out);
}

}  // namespace tessera::conformance
