// The triangle indices of a grid of quads, shared by the tests and
// benchmarks that draw one (tests/pipeline/batches_test.cpp,
// bench/setup_bench.cpp).
#pragma once

#include <cstdint>
#include <vector>

namespace tessera::test {

// Vertices (nx + 1) x (ny + 1), row by row (vertex (i, j) at j * (nx + 1) + i);
// each cell (i, j), row by row, is two counterclockwise triangles a b c and
// a c d, from its lower-left corner a, then b, c, d counterclockwise.
inline std::vector<std::uint32_t> grid_indices(int nx, int ny) {
    std::vector<std::uint32_t> indices;
    indices.reserve(std::size_t(nx) * std::size_t(ny) * 6);
    const std::uint32_t row = std::uint32_t(nx + 1);
    for (std::uint32_t j = 0; j < std::uint32_t(ny); ++j)
        for (std::uint32_t i = 0; i < std::uint32_t(nx); ++i) {
            const std::uint32_t a = j * row + i, b = a + 1, c = a + row + 1, d = a + row;
            for (std::uint32_t k : {a, b, c, a, c, d}) indices.push_back(k);
        }
    return indices;
}

}  // namespace tessera::test
