#include "analytic_reference.h"

#include "vertex/reference_vertex.h"

#include <oneapi/tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tessera::reference {

namespace {

double intersect_sphere(double radius, const glm::dvec3& o, const glm::dvec3& d, double t_min, double t_max) {
    const double a = glm::dot(d, d), b = glm::dot(o, d), c = glm::dot(o, o) - radius * radius;
    const double disc = b * b - a * c;
    if (a == 0.0 || disc < 0.0) return -1.0;
    // The root of larger magnitude first, without cancellation; the other by Vieta.
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    double t0 = q / a, t1 = q != 0.0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 >= t_min && t0 <= t_max) return t0;
    if (t1 >= t_min && t1 <= t_max) return t1;
    return -1.0;
}

// Exact signed distance to the torus: sphere tracing never steps through it.
double torus_distance(double major, double minor, const glm::dvec3& p) {
    const double ring = std::hypot(p.x, p.y) - major;
    return std::hypot(ring, p.z) - minor;
}

double intersect_torus(double major, double minor, const glm::dvec3& o, const glm::dvec3& d, double t_min,
                       double t_max) {
    const double len = glm::length(d);
    if (len == 0.0) return -1.0;
    const glm::dvec3 u = d / len;
    // Start where the segment enters the bounding sphere.
    double s = t_min * len;
    const double s_end = t_max * len;
    const double enter = intersect_sphere(major + minor, o, u, s, s_end);
    if (enter < 0.0 && glm::length(o + s * u) > major + minor) return -1.0;
    if (enter > s && glm::length(o + s * u) > major + minor) s = enter;
    const double eps = 1e-11 * (major + minor);
    // Sphere tracing slows down (and can stall) on rays that graze the tube,
    // so steps are at least min_step; a step that lands inside is bisected
    // back to the surface. A dip shallower than ~min_step^2 may be missed:
    // far below a pixel.
    const double min_step = 1e-5 * (major + minor);
    if (torus_distance(major, minor, o + s * u) < 0.0) return -1.0;  // starts inside: not a scene we make
    for (int i = 0; i < 1000000 && s <= s_end; ++i) {
        const double dist = torus_distance(major, minor, o + s * u);
        if (dist < eps) return s / len;
        const double next = s + std::max(dist, min_step);
        if (torus_distance(major, minor, o + next * u) < 0.0) {
            double a = s, b = next;  // outside at a, inside at b
            for (int k = 0; k < 80 && b - a > eps; ++k) {
                const double m = 0.5 * (a + b);
                (torus_distance(major, minor, o + m * u) < 0.0 ? b : a) = m;
            }
            return b <= s_end ? b / len : -1.0;
        }
        s = next;
    }
    return -1.0;
}

std::uint8_t quantize(double c) {  // pipeline.md section 6: nearest, ties to even
    return static_cast<std::uint8_t>(std::nearbyint(std::clamp(c, 0.0, 1.0) * 255.0));
}

}  // namespace

double intersect(const AnalyticShape& shape, const glm::dvec3& origin, const glm::dvec3& dir, double t_min,
                 double t_max) {
    return shape.kind == ShapeKind::Sphere ? intersect_sphere(shape.radius, origin, dir, t_min, t_max)
                                           : intersect_torus(shape.major, shape.minor, origin, dir, t_min, t_max);
}

glm::dvec3 surface_normal(const AnalyticShape& shape, const glm::dvec3& p) {
    if (shape.kind == ShapeKind::Sphere) return glm::normalize(p);
    const double r = std::hypot(p.x, p.y);
    const glm::dvec3 ring_point = r > 0.0 ? glm::dvec3(p.x / r, p.y / r, 0.0) * shape.major : glm::dvec3(0.0);
    return glm::normalize(p - ring_point);
}

ReferenceImage render_analytic(const std::vector<AnalyticObject>& objects, int width, int height,
                               glm::vec4 clear_color, int samples_per_axis) {
    if (objects.empty() || width < 1 || height < 1 || samples_per_axis < 1)
        throw std::invalid_argument("render_analytic: no objects, or an empty image");
    ReferenceImage img;
    img.width = width;
    img.height = height;
    img.rgba.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    img.coverage.assign(std::size_t(width) * std::size_t(height), 0);

    const DrawState& camera = objects.front().state;
    const glm::dmat4 inv_pv = glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
    std::vector<glm::dmat4> inv_model;
    for (const AnalyticObject& o : objects) inv_model.push_back(glm::inverse(glm::dmat4(o.state.model)));
    const glm::dvec4 clear = glm::clamp(glm::dvec4(clear_color), 0.0, 1.0);
    const int n = samples_per_axis;

    // One sample at window position (xw, yw): its color, or nothing.
    auto shade_sample = [&](double xw, double yw, glm::dvec4& color) {
        const double xn = 2.0 * xw / width - 1.0, yn = 2.0 * yw / height - 1.0;
        const glm::dvec4 nh = inv_pv * glm::dvec4(xn, yn, -1.0, 1.0), fh = inv_pv * glm::dvec4(xn, yn, 1.0, 1.0);
        const glm::dvec4 near_w(glm::dvec3(nh) / nh.w, 1.0), far_w(glm::dvec3(fh) / fh.w, 1.0);
        double best_t = 2.0;
        std::size_t best = objects.size();
        glm::dvec3 best_p{};
        for (std::size_t i = 0; i < objects.size(); ++i) {
            // An affine model matrix keeps the segment's parameter, so t compares across objects.
            const glm::dvec3 o = glm::dvec3(inv_model[i] * near_w), e = glm::dvec3(inv_model[i] * far_w);
            const double t = intersect(objects[i].shape, o, e - o, 0.0, 1.0);
            if (t >= 0.0 && t < best_t) {
                best_t = t;
                best = i;
                best_p = o + t * (e - o);
            }
        }
        if (best == objects.size()) return false;
        const glm::vec3 normal(surface_normal(objects[best].shape, best_p));
        color = test::reference_vertex(objects[best].state, glm::vec4(glm::vec3(best_p), 1.0f), &normal, nullptr)
                    .front;
        return true;
    };

    tbb::parallel_for(0, height, [&](int row) {  // row 0 = top of the image
        for (int x = 0; x < width; ++x) {
            glm::dvec4 sum(0.0);
            int hits = 0;
            for (int sy = 0; sy < n; ++sy)
                for (int sx = 0; sx < n; ++sx) {
                    const double xw = x + (sx + 0.5) / n, yw = (height - 1 - row) + (sy + 0.5) / n;
                    glm::dvec4 c;
                    if (shade_sample(xw, yw, c)) {
                        sum += c;
                        ++hits;
                    } else {
                        sum += clear;
                    }
                }
            const std::size_t p = std::size_t(row) * std::size_t(width) + std::size_t(x);
            const glm::dvec4 mean = sum / double(n * n);
            for (int c = 0; c < 4; ++c) img.rgba[p * 4 + std::size_t(c)] = quantize(mean[c]);
            img.coverage[p] = quantize(double(hits) / double(n * n));
        }
    });
    return img;
}

std::vector<std::uint8_t> mask_from_alpha(const std::vector<std::uint8_t>& rgba) {
    std::vector<std::uint8_t> m(rgba.size() / 4);
    for (std::size_t p = 0; p < m.size(); ++p) m[p] = rgba[p * 4 + 3] != 0;
    return m;
}

std::vector<std::uint8_t> mask_full_coverage(const ReferenceImage& ref) {
    std::vector<std::uint8_t> m(ref.coverage.size());
    for (std::size_t p = 0; p < m.size(); ++p) m[p] = ref.coverage[p] == 255;
    return m;
}

std::vector<std::uint8_t> mask_and(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    if (a.size() != b.size()) throw std::invalid_argument("mask_and: masks of different sizes");
    std::vector<std::uint8_t> m(a.size());
    for (std::size_t p = 0; p < m.size(); ++p) m[p] = a[p] && b[p];
    return m;
}

std::vector<std::uint8_t> mask_erode(const std::vector<std::uint8_t>& mask, int width, int height, int r) {
    std::vector<std::uint8_t> m(mask.size(), 0);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            bool all = true;
            for (int dy = -r; dy <= r && all; ++dy)
                for (int dx = -r; dx <= r && all; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    all = xx >= 0 && yy >= 0 && xx < width && yy < height &&
                          mask[std::size_t(yy) * std::size_t(width) + std::size_t(xx)];
                }
            m[std::size_t(y) * std::size_t(width) + std::size_t(x)] = all;
        }
    return m;
}

}  // namespace tessera::reference
