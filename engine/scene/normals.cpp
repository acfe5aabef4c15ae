#include "normals.h"

#include <cmath>
#include <numbers>

namespace tessera::scene::detail {

namespace {

constexpr glm::vec3 kNoNormal{0.0f, 0.0f, 1.0f};

// Cross product of each triangle's edges (length: twice its area), from
// positions divided by w; zero for a triangle that contributes nothing.
std::vector<glm::dvec3> face_cross_products(const std::vector<glm::vec4>& positions,
                                            const std::vector<std::uint32_t>& corners) {
    const std::size_t triangles = corners.size() / 3;
    std::vector<glm::dvec3> cross(triangles, glm::dvec3(0.0));
    for (std::size_t t = 0; t < triangles; ++t) {
        glm::dvec3 p[3];
        bool finite = true;
        for (int k = 0; k < 3; ++k) {
            const glm::dvec4 q(positions[corners[3 * t + static_cast<std::size_t>(k)]]);
            p[k] = glm::dvec3(q) / q.w;
            finite = finite && std::isfinite(p[k].x) && std::isfinite(p[k].y) && std::isfinite(p[k].z);
        }
        if (!finite) continue;
        const glm::dvec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
        if (std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)) cross[t] = c;
    }
    return cross;
}

bool contributes(const glm::dvec3& c) { return c != glm::dvec3(0.0); }

glm::vec3 normalized_or_default(const glm::dvec3& sum) {
    const double len = glm::length(sum);
    if (!(len > 0) || !std::isfinite(len)) return kNoNormal;
    return glm::vec3(sum / len);
}

// The triangles using each position index (a triangle using one index twice
// is listed twice; it has zero area, so it never contributes).
struct Adjacency {
    std::vector<std::uint32_t> first;      // position index -> start in `triangles`
    std::vector<std::uint32_t> triangles;  // grouped by position, in triangle order
};

Adjacency build_adjacency(std::size_t position_count, const std::vector<std::uint32_t>& corners) {
    Adjacency a;
    a.first.assign(position_count + 1, 0);
    for (std::uint32_t v : corners) ++a.first[v + 1];
    for (std::size_t i = 0; i < position_count; ++i) a.first[i + 1] += a.first[i];
    a.triangles.resize(corners.size());
    std::vector<std::uint32_t> fill(a.first.begin(), a.first.end() - 1);
    for (std::size_t c = 0; c < corners.size(); ++c) a.triangles[fill[corners[c]]++] = static_cast<std::uint32_t>(c / 3);
    return a;
}

}  // namespace

std::vector<glm::vec3> smooth_normals(const std::vector<glm::vec4>& positions,
                                      const std::vector<std::uint32_t>& corners, NormalWeighting weighting) {
    const std::vector<glm::dvec3> cross = face_cross_products(positions, corners);
    std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t < cross.size(); ++t) {
        if (!contributes(cross[t])) continue;
        const glm::dvec3 n = weighting == NormalWeighting::Area ? cross[t] : cross[t] / glm::length(cross[t]);
        for (int k = 0; k < 3; ++k) sum[corners[3 * t + static_cast<std::size_t>(k)]] += n;
    }
    std::vector<glm::vec3> normals(positions.size());
    for (std::size_t v = 0; v < positions.size(); ++v) normals[v] = normalized_or_default(sum[v]);
    return normals;
}

std::vector<glm::vec3> faceted_normals(const std::vector<glm::vec4>& positions,
                                       const std::vector<std::uint32_t>& corners) {
    const std::vector<glm::dvec3> cross = face_cross_products(positions, corners);
    std::vector<glm::vec3> normals(corners.size());
    for (std::size_t c = 0; c < corners.size(); ++c) normals[c] = normalized_or_default(cross[c / 3]);
    return normals;
}

std::vector<glm::vec3> crease_normals(const std::vector<glm::vec4>& positions,
                                      const std::vector<std::uint32_t>& corners, double crease_deg) {
    const std::vector<glm::dvec3> cross = face_cross_products(positions, corners);
    std::vector<glm::dvec3> unit(cross.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t < cross.size(); ++t)
        if (contributes(cross[t])) unit[t] = cross[t] / glm::length(cross[t]);
    const Adjacency adjacency = build_adjacency(positions.size(), corners);
    // "At most DEG": the cosine test gets a tolerance far below any angle a
    // scene would name, so that e.g. the 90 degrees between two cube faces
    // count as within a crease of exactly 90 despite cos(90 deg) != 0 in
    // floating point.
    const double min_cos = std::cos(crease_deg * std::numbers::pi / 180.0) - 1e-12;

    std::vector<glm::vec3> normals(corners.size());
    for (std::size_t c = 0; c < corners.size(); ++c) {
        const std::size_t t = c / 3;
        if (!contributes(cross[t])) {
            normals[c] = kNoNormal;  // no normal of its own: nothing is within DEG of it
            continue;
        }
        const std::uint32_t v = corners[c];
        glm::dvec3 sum(0.0);
        for (std::uint32_t i = adjacency.first[v]; i < adjacency.first[v + 1]; ++i) {
            const std::uint32_t u = adjacency.triangles[i];
            if (!contributes(cross[u])) continue;
            if (u == t || glm::dot(unit[u], unit[t]) >= min_cos) sum += cross[u];
        }
        normals[c] = normalized_or_default(sum);
    }
    return normals;
}

}  // namespace tessera::scene::detail
