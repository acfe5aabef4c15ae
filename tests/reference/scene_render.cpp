#include "scene_render.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace tessera::reference {

TimedRender render_scene(const scene::Scene& scene, const DeviceOptions& options, int runs) {
    Device device(options);
    Framebuffer fb(scene.width, scene.height);
    const Frame frame = scene.make_frame();
    TimedRender r;
    std::vector<double> ms;
    for (int i = 0; i < std::max(runs, 1); ++i) {
        r.stats = FrameStats{};
        const auto t0 = std::chrono::steady_clock::now();
        device.submit(frame, fb, &r.stats).wait();
        ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    std::nth_element(ms.begin(), ms.begin() + std::ptrdiff_t(ms.size() / 2), ms.end());
    r.median_ms = ms[ms.size() / 2];
    r.rgba = fb.read_rgba8_top_down();
    return r;
}

conformance::ImageDiff error_inside_both(const std::vector<std::uint8_t>& rgba, const ReferenceImage& ref, int width,
                                         int height, int erode_pixels) {
    auto mask = mask_and(mask_from_alpha(rgba), mask_full_coverage(ref));
    if (erode_pixels > 0) mask = mask_erode(mask, width, height, erode_pixels);
    return conformance::compare_rgba8_masked(rgba, ref.rgba, width, height, mask);
}

std::string ProceduralScene::json() const {
    const std::string n = std::to_string(segments), half = std::to_string(std::max(segments / 2, 2));
    const std::string mesh = kind == ShapeKind::Sphere
                                 ? R"({"sphere": {"radius": 1, "slices": )" + n + R"(, "stacks": )" + half + "}}"
                                 : R"({"torus": {"major": 1, "minor": 0.4, "rings": )" + n + R"(, "sides": )" +
                                       half + "}}";
    // The torus is tilted so that both its hole and its side are seen.
    const std::string transform = kind == ShapeKind::Torus ? R"(, "transform": [{"rotate": [-60, 1, 0, 0]}])" : "";
    const std::string camera_distance = kind == ShapeKind::Sphere ? "3.2" : "4.2";
    return R"({"format": "tessera-scene/1", "width": )" + std::to_string(width) + R"(, "height": )" +
           std::to_string(height) + R"(,
  "clear": {"color": [0, 0, 0, 0]},
  "camera": {"perspective": {"fovy": 45, "near": 0.5, "far": 20},
             "look_at": {"eye": [0.6, 0.8, )" + camera_distance + R"(], "center": [0, 0, 0], "up": [0, 1, 0]}},
  "light_model": {"ambient": [0.1, 0.1, 0.1, 1]},
  "lights": [
    {"position": [1, 1.5, 2, 0], "diffuse": [0.8, 0.8, 0.75, 1], "specular": [1, 1, 1, 1]},
    {"position": [-2, 0.5, 2, 1], "diffuse": [0.3, 0.4, 0.8, 1], "specular": [0.5, 0.5, 0.5, 1],
     "attenuation": [1, 0.05, 0.02]}
  ],
  "objects": [{"mesh": )" + mesh + transform + R"(, "shade_model": ")" + (flat ? "flat" : phong ? "phong" : "smooth") + R"(",
    "material": {"ambient": [0.3, 0.2, 0.2, 1], "diffuse": [0.8, 0.5, 0.4, 1],
                 "specular": [0.8, 0.8, 0.8, 1], "shininess": )" + std::to_string(shininess) + R"(},
    "cull_face": "back"}]
})";
}

AnalyticShape ProceduralScene::shape() const {
    AnalyticShape s;
    s.kind = kind;
    s.radius = 1.0;
    s.major = 1.0;
    s.minor = 0.4;
    return s;
}

std::vector<AnalyticObject> analytic_objects(const scene::Scene& scene, const std::vector<AnalyticShape>& shapes) {
    if (shapes.size() != scene.objects.size())
        throw std::invalid_argument("analytic_objects: one shape per scene object is needed");
    std::vector<AnalyticObject> out;
    for (std::size_t i = 0; i < shapes.size(); ++i) out.push_back({shapes[i], scene.objects[i].state});
    return out;
}

ReferenceImage render_reference(const ProceduralScene& p, int samples_per_axis) {
    const scene::Scene s = scene::parse_scene(p.json(), ".");
    return render_analytic(analytic_objects(s, {p.shape()}), s.width, s.height, s.clear_color, samples_per_axis);
}

}  // namespace tessera::reference
