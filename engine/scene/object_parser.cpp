#include "object_parser.h"

#include "lighting.h"
#include "mesh_builder.h"
#include "texture_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

namespace tessera::scene::detail {

namespace {

glm::dmat4 rotation_matrix(double angle_deg, glm::dvec3 axis) {
    // glRotate: the axis is normalized.
    axis = glm::normalize(axis);
    const double a = angle_deg * std::numbers::pi / 180.0;
    const double c = std::cos(a), s = std::sin(a), k = 1.0 - c;
    const double x = axis.x, y = axis.y, z = axis.z;
    glm::dmat4 m(1.0);  // m[column][row]
    m[0][0] = x * x * k + c;
    m[1][0] = x * y * k - z * s;
    m[2][0] = x * z * k + y * s;
    m[0][1] = y * x * k + z * s;
    m[1][1] = y * y * k + c;
    m[2][1] = y * z * k - x * s;
    m[0][2] = x * z * k - y * s;
    m[1][2] = y * z * k + x * s;
    m[2][2] = z * z * k + c;
    return m;
}

glm::dmat4 parse_operation(const Value& v) {
    const ObjectReader o(v, {"translate", "rotate", "scale"});
    if (v->size() != 1) fail(v.path, "must have exactly one of \"translate\", \"rotate\" or \"scale\"");
    if (auto t = o.find("translate")) {
        glm::dmat4 m(1.0);
        m[3] = glm::dvec4(as_dvec3(*t), 1.0);
        return m;
    }
    if (auto s = o.find("scale")) {
        const glm::dvec3 f = as_dvec3(*s);
        glm::dmat4 m(1.0);
        m[0][0] = f.x;
        m[1][1] = f.y;
        m[2][2] = f.z;
        return m;
    }
    const Value r = o.require("rotate");
    as_array_of_size(r, 4, "4 finite numbers [degrees, x, y, z]");
    const double angle = as_number(r.element(0));
    const glm::dvec3 axis(as_number(r.element(1)), as_number(r.element(2)), as_number(r.element(3)));
    if (axis == glm::dvec3(0.0)) fail(r.path, "the rotation axis must not be zero");
    return rotation_matrix(angle, axis);
}

NormalsSpec parse_normals(const Value& v) {
    using Mode = NormalsSpec::Mode;
    if (v->is_object()) {
        const ObjectReader o(v, {"crease"});
        return NormalsSpec{Mode::Crease, as_number_in(o.require("crease"), 0, 180)};
    }
    if (!v->is_string())
        fail(v.path, "must be \"auto\", \"file\", \"average\", \"area_weighted\", \"faceted\" or {\"crease\": DEG}");
    return NormalsSpec{as_enum<Mode>(v, {{"auto", Mode::Auto},
                                         {"file", Mode::File},
                                         {"average", Mode::Average},
                                         {"area_weighted", Mode::AreaWeighted},
                                         {"faceted", Mode::Faceted}}),
                       0};
}

std::vector<glm::vec4> parse_clip_planes(const Value& v) {
    const Json::array_t& planes = as_array(v);
    if (planes.size() > kMaxClipPlanes)
        fail(v.path, "at most " + std::to_string(kMaxClipPlanes) + " clip planes, got " + std::to_string(planes.size()));
    std::vector<glm::vec4> out;
    for (std::size_t i = 0; i < planes.size(); ++i) out.emplace_back(as_dvec4(v.element(i)));
    return out;
}

glm::vec4 clamped(glm::vec4 c) { return glm::clamp(c, glm::vec4(0.0f), glm::vec4(1.0f)); }

TextureDesc parse_texture(const Value& v, const std::filesystem::path& base_dir) {
    const ObjectReader o(v, {"file", "min_filter", "mag_filter", "wrap_s", "wrap_t", "env", "env_color"});
    TextureDesc t;
    const Value file = o.require("file");
    t.file = resolve_scene_path(base_dir, as_string(file));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(t.file, ec))
        fail(file.path, "cannot open '" + t.file.string() + "': " +
                            (std::filesystem::exists(t.file, ec) ? "not a regular file" : "no such file"));
    using F = TextureFilter;
    t.min_filter = get_enum<F>(o, "min_filter",
                               {{"nearest", F::Nearest},
                                {"linear", F::Linear},
                                {"nearest_mipmap_nearest", F::NearestMipmapNearest},
                                {"linear_mipmap_nearest", F::LinearMipmapNearest},
                                {"nearest_mipmap_linear", F::NearestMipmapLinear},
                                {"linear_mipmap_linear", F::LinearMipmapLinear}},
                               t.min_filter);
    t.mag_filter = get_enum<F>(o, "mag_filter", {{"nearest", F::Nearest}, {"linear", F::Linear}}, t.mag_filter);
    const EnumNames<TextureWrap> wraps = {{"repeat", TextureWrap::Repeat}, {"clamp_to_edge", TextureWrap::ClampToEdge}};
    t.wrap_s = get_enum<TextureWrap>(o, "wrap_s", wraps, t.wrap_s);
    t.wrap_t = get_enum<TextureWrap>(o, "wrap_t", wraps, t.wrap_t);
    t.env = get_enum<TextureEnv>(o, "env",
                                 {{"modulate", TextureEnv::Modulate},
                                  {"replace", TextureEnv::Replace},
                                  {"decal", TextureEnv::Decal},
                                  {"add", TextureEnv::Add},
                                  {"blend", TextureEnv::Blend}},
                                 t.env);
    t.env_color = clamped(o.get_color("env_color", t.env_color));
    t.image = read_texture_file(t.file, file.path);
    return t;
}

AlphaTestDesc parse_alpha_test(const Value& v) {
    const ObjectReader o(v, {"func", "ref"});
    AlphaTestDesc a;
    a.func = as_compare_func(o.require("func"));
    a.ref = static_cast<float>(as_number_in(o.require("ref"), 0, 1));
    return a;
}

FogDesc parse_fog(const Value& v) {
    const ObjectReader o(v, {"mode", "color", "density", "start", "end"});
    FogDesc f;
    f.mode = as_enum<FogMode>(o.require("mode"), {{"linear", FogMode::Linear}, {"exp", FogMode::Exp}, {"exp2", FogMode::Exp2}});
    f.color = clamped(as_color(o.require("color")));
    if (auto d = o.find("density")) f.density = static_cast<float>(as_number_at_least(*d, 0));
    const double start = o.get_number("start", 0), end = o.get_number("end", 1);
    if (f.mode == FogMode::Linear && start == end)
        fail(o.has("end") ? o.require("end").path : member_path(o.path(), "start"),
             "linear fog needs start != end");
    f.start = static_cast<float>(start);
    f.end = static_cast<float>(end);
    return f;
}

glm::ivec4 parse_scissor(const Value& v) {
    as_array_of_size(v, 4, "4 integers [x, y, width, height]");
    constexpr long long kMax = 1ll << 30;
    glm::ivec4 s;
    for (int i = 0; i < 4; ++i)
        s[i] = static_cast<int>(as_integer_in(v.element(static_cast<std::size_t>(i)), i < 2 ? -kMax : 0, kMax));
    return s;
}

}  // namespace

glm::dmat4 parse_transform(const Value& v) {
    if (!v->is_array()) fail(v.path, "must be a 16-number matrix or an array of operations");
    if (!v->empty() && (*v)[0].is_number()) return as_matrix(v);
    glm::dmat4 model(1.0);
    for (std::size_t i = 0; i < v->size(); ++i) {
        const Value op = v.element(i);
        if (!op->is_object())
            fail(op.path, "must be an operation ({\"translate\": ...}, {\"rotate\": ...} or {\"scale\": ...})");
        model = model * parse_operation(op);
    }
    return model;
}

Object parse_object(const Value& v, const SceneState& scene, MeshContext& meshes) {
    const ObjectReader o(v, {"mesh", "normals", "transform", "material", "back_material", "lighting", "color",
                             "color_material", "shade_model", "normalize", "cull_face", "front_face", "clip_planes",
                             "depth_test", "depth_func", "depth_write", "blend", "point_size", "line_width",
                             "texture", "alpha_test", "fog", "scissor"});
    Object obj;
    DrawState& s = obj.state;
    s.projection = scene.projection;
    s.view = scene.view;
    s.light_model = scene.light_model;
    s.light_count = static_cast<int>(scene.eye_lights.size());
    std::copy(scene.eye_lights.begin(), scene.eye_lights.end(), s.lights.begin());

    if (auto t = o.find("transform")) s.model = glm::mat4(parse_transform(*t));
    if (auto m = o.find("material")) s.front_material = parse_material(*m);
    s.back_material = s.front_material;
    if (auto m = o.find("back_material")) s.back_material = parse_material(*m);
    s.lighting = o.get_bool("lighting", s.lighting);
    s.color = o.get_color("color", s.color);
    s.color_material = o.get_bool("color_material", s.color_material);
    // "phong": tessera's extension to the format (README, "Per-pixel Phong shading").
    s.shade_model = get_enum<ShadeModel>(
        o, "shade_model", {{"smooth", ShadeModel::Smooth}, {"flat", ShadeModel::Flat}, {"phong", ShadeModel::Phong}},
        s.shade_model);
    s.normalize = get_enum<NormalizeMode>(o, "normalize",
                                          {{"none", NormalizeMode::None},
                                           {"rescale", NormalizeMode::Rescale},
                                           {"normalize", NormalizeMode::Normalize}},
                                          s.normalize);
    s.cull_face = get_enum<CullFace>(o, "cull_face",
                                     {{"none", CullFace::None},
                                      {"back", CullFace::Back},
                                      {"front", CullFace::Front},
                                      {"front_and_back", CullFace::FrontAndBack}},
                                     s.cull_face);
    s.front_face = get_enum<FrontFace>(o, "front_face", {{"ccw", FrontFace::CCW}, {"cw", FrontFace::CW}}, s.front_face);
    if (auto c = o.find("clip_planes")) {
        const std::vector<glm::vec4> planes = parse_clip_planes(*c);
        std::copy(planes.begin(), planes.end(), s.clip_planes.begin());
        s.clip_plane_count = static_cast<int>(planes.size());
    }
    s.depth_test = o.get_bool("depth_test", s.depth_test);
    if (auto f = o.find("depth_func")) s.depth_func = as_compare_func(*f);
    s.depth_write = o.get_bool("depth_write", s.depth_write);
    s.blend = get_enum<BlendMode>(o, "blend", {{"none", BlendMode::None}, {"alpha", BlendMode::Alpha}, {"add", BlendMode::Add}},
                                  s.blend);

    if (auto p = o.find("point_size"))
        obj.state.point_size = static_cast<float>(as_number_in(*p, kMinPointSize, kMaxPointSize));
    if (auto w = o.find("line_width"))
        obj.state.line_width = static_cast<float>(as_number_in(*w, kMinLineWidth, kMaxLineWidth));
    if (auto t = o.find("texture")) obj.texture = parse_texture(*t, meshes.base_dir);
    if (auto a = o.find("alpha_test")) obj.alpha_test = parse_alpha_test(*a);
    if (auto f = o.find("fog")) obj.fog = parse_fog(*f);
    if (auto sc = o.find("scissor")) obj.scissor = parse_scissor(*sc);

    // The mesh last: it is the expensive part, and its checks depend on the
    // keys above.
    const NormalsSpec normals = o.has("normals") ? parse_normals(o.require("normals")) : NormalsSpec{};
    const Value mesh_value = o.require("mesh");
    const std::shared_ptr<const SourceMesh> source = parse_mesh(mesh_value, meshes);
    if (obj.texture && !source->has_texcoords())
        fail(member_path(o.path(), "texture"),
             source->some_corners_lack_texcoords
                 ? "the mesh has texture coordinates on some face corners only"
                 : "the mesh has no texture coordinates (OBJ vt or inline texcoords are needed)");
    obj.mesh = build_mesh(*source, normals, member_path(o.path(), "normals"));
    return obj;
}

}  // namespace tessera::scene::detail
