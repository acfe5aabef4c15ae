// Ground truth for the procedural sphere and torus of scene-format.md: a ray
// caster that finds the exact surface point and normal under each sample and
// evaluates the lighting equation of pipeline.md section 2 there in double
// precision (tests/vertex/reference_vertex.h, written from the spec).
//
// What tessera approximates and this does not: the tessellation (positions
// and Gouraud interpolation of per-vertex colors). So the difference between
// the two is the error of the approximation, not of the arithmetic.
#pragma once

#include <tessera/state.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace tessera::reference {

enum class ShapeKind : std::uint8_t { Sphere, Torus };

// The exact surface the procedural mesh of the same parameters samples.
struct AnalyticShape {
    ShapeKind kind = ShapeKind::Sphere;
    double radius = 1.0;                // sphere
    double major = 1.0, minor = 0.25;   // torus, around the object's z axis
};

// One object: its surface and its complete draw state (model, view and
// projection matrices, materials, lights in eye space), e.g. the DrawState
// the scene loader made for the matching procedural object.
struct AnalyticObject {
    AnalyticShape shape;
    DrawState state;
};

// An image as tessera's Framebuffer::read_rgba8_top_down gives it.
struct ReferenceImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;      // top row first; misses get the clear color
    // Per pixel, top row first: the fraction of samples that hit a surface,
    // 0..255 (255: every sample; with one sample 0 or 255).
    std::vector<std::uint8_t> coverage;
};

// Casts samples_per_axis^2 stratified samples per pixel (1: the pixel
// center) through inverse(P * V) of the first object's matrices, nearest hit
// between the near and the far plane wins. A pixel's color is the mean of its
// samples' clamped colors (misses count as the clear color), quantized as
// pipeline.md section 6 says. Only front surfaces are lit (no two-sided).
ReferenceImage render_analytic(const std::vector<AnalyticObject>& objects, int width, int height,
                               glm::vec4 clear_color, int samples_per_axis = 1);

// Nearest hit of the object-space segment origin + t*dir, t in [t_min, t_max]:
// t, or a negative number for none. Exposed for tests of the intersector.
double intersect(const AnalyticShape& shape, const glm::dvec3& origin, const glm::dvec3& dir, double t_min,
                 double t_max);
// The unit outward normal of the surface at (or next to) `p`, object space.
glm::dvec3 surface_normal(const AnalyticShape& shape, const glm::dvec3& p);

// Masks (width*height bytes, nonzero = selected) for image_compare's
// compare_rgba8_masked.
std::vector<std::uint8_t> mask_from_alpha(const std::vector<std::uint8_t>& rgba);  // alpha != 0
std::vector<std::uint8_t> mask_full_coverage(const ReferenceImage& ref);           // coverage == 255
std::vector<std::uint8_t> mask_and(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);
// Keeps the pixels whose (2r+1)^2 neighbourhood is entirely selected: the
// interior, away from silhouettes where tessellation moves the edge.
std::vector<std::uint8_t> mask_erode(const std::vector<std::uint8_t>& mask, int width, int height, int r);

}  // namespace tessera::reference
