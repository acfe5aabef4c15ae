#include "source_mesh.h"

namespace tessera::scene::detail {

void append_strip_triangles(const std::uint32_t* sequence, std::size_t count, std::vector<std::uint32_t>& corners) {
    for (std::size_t i = 0; i + 2 < count; ++i) {
        if (i % 2 == 0) corners.insert(corners.end(), {sequence[i], sequence[i + 1], sequence[i + 2]});
        else corners.insert(corners.end(), {sequence[i + 1], sequence[i], sequence[i + 2]});
    }
}

void append_fan_triangles(const std::uint32_t* sequence, std::size_t count, std::vector<std::uint32_t>& corners) {
    for (std::size_t i = 0; i + 2 < count; ++i) corners.insert(corners.end(), {sequence[0], sequence[i + 1], sequence[i + 2]});
}

}  // namespace tessera::scene::detail
