// `objects[i]`: per-object state keys and their defaults, transforms, clip
// planes, the keys of issue 6, and the Frame a Scene makes.
#include "scene_test_util.h"
#include "texture_image_util.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace scene_test;
using tessera::scene::Object;

Object object_with(const std::string& keys, const std::string& mesh = kTriangle) {
    return parse(document(object(mesh, keys))).objects.at(0);
}

std::string object_error(const std::string& keys, const std::string& mesh = kTriangle) {
    return error_of(document(object(mesh, keys)));
}

#define EXPECT_OBJECT_ERROR(keys, prefix) EXPECT_TRUE(starts_with(object_error(keys), prefix))

TEST(SceneObject, StateDefaults) {
    const Object o = object_with("");
    const tessera::DrawState& s = o.state;
    EXPECT_EQ(s.model, glm::mat4(1.0f));
    EXPECT_TRUE(s.lighting);
    EXPECT_FALSE(s.color_material);
    EXPECT_EQ(s.color, glm::vec4(1, 1, 1, 1));
    EXPECT_EQ(s.shade_model, tessera::ShadeModel::Smooth);
    EXPECT_EQ(s.normalize, tessera::NormalizeMode::None);
    EXPECT_EQ(s.cull_face, tessera::CullFace::None);
    EXPECT_EQ(s.front_face, tessera::FrontFace::CCW);
    EXPECT_EQ(s.clip_plane_count, 0);
    EXPECT_TRUE(s.depth_test);
    EXPECT_EQ(s.depth_func, tessera::CompareFunc::Less);
    EXPECT_TRUE(s.depth_write);
    EXPECT_EQ(s.blend, tessera::BlendMode::None);
    EXPECT_EQ(o.state.point_size, 1.0f);
    EXPECT_EQ(o.state.line_width, 1.0f);
    EXPECT_FALSE(o.texture);
    EXPECT_FALSE(o.alpha_test);
    EXPECT_FALSE(o.fog);
    EXPECT_FALSE(o.scissor);
}

TEST(SceneObject, StateKeys) {
    const Object o = object_with(R"("lighting": false, "color": [2, -1, 0.5, 1], "color_material": true,
                                    "shade_model": "flat", "normalize": "rescale", "cull_face": "front_and_back",
                                    "front_face": "cw", "depth_test": false, "depth_func": "gequal",
                                    "depth_write": false, "blend": "add")");
    const tessera::DrawState& s = o.state;
    EXPECT_FALSE(s.lighting);
    EXPECT_EQ(s.color, glm::vec4(2, -1, 0.5f, 1));  // clamping is per vertex, in the engine
    EXPECT_TRUE(s.color_material);
    EXPECT_EQ(s.shade_model, tessera::ShadeModel::Flat);
    EXPECT_EQ(s.normalize, tessera::NormalizeMode::Rescale);
    EXPECT_EQ(s.cull_face, tessera::CullFace::FrontAndBack);
    EXPECT_EQ(s.front_face, tessera::FrontFace::CW);
    EXPECT_FALSE(s.depth_test);
    EXPECT_EQ(s.depth_func, tessera::CompareFunc::GEqual);
    EXPECT_FALSE(s.depth_write);
    EXPECT_EQ(s.blend, tessera::BlendMode::Add);

    using C = tessera::CompareFunc;
    const std::pair<const char*, C> funcs[] = {{"never", C::Never},       {"less", C::Less},
                                               {"equal", C::Equal},       {"lequal", C::LEqual},
                                               {"greater", C::Greater},   {"notequal", C::NotEqual},
                                               {"gequal", C::GEqual},     {"always", C::Always}};
    for (const auto& [name, func] : funcs)
        EXPECT_EQ(object_with(std::string(R"("depth_func": ")") + name + "\"").state.depth_func, func) << name;
    EXPECT_EQ(object_with(R"("normalize": "normalize", "cull_face": "back", "blend": "alpha")").state.blend,
              tessera::BlendMode::Alpha);
    EXPECT_EQ(object_with(R"("cull_face": "front")").state.cull_face, tessera::CullFace::Front);
}

TEST(SceneObject, StateKeyErrors) {
    EXPECT_OBJECT_ERROR(R"("depth_func": "lesser")", "objects[0].depth_func: must be one of \"never\", \"less\"");
    EXPECT_OBJECT_ERROR(R"("blend": "multiply")", "objects[0].blend: must be one of \"none\", \"alpha\" or \"add\"");
    EXPECT_OBJECT_ERROR(R"("normalize": true)", "objects[0].normalize: must be one of");
    EXPECT_OBJECT_ERROR(R"("front_face": "CCW")", "objects[0].front_face: must be one of \"ccw\" or \"cw\"");
    EXPECT_OBJECT_ERROR(R"("color": [1, 1, 1])", "objects[0].color: must be an array of 4 finite numbers");
    EXPECT_OBJECT_ERROR(R"("depth_write": null)", "objects[0].depth_write: must be true or false");
    EXPECT_TRUE(starts_with(error_of(document(R"({"normals": "auto"})")), "objects[0].mesh: missing (required)"));
}

TEST(SceneObject, TransformOperationsApplyInOrder) {
    // model = T * R: the rotation applies first to the vertices.
    const Object o = object_with(R"("transform": [{"translate": [1, 2, 3]}, {"rotate": [90, 0, 0, 2]}, {"scale": [2, 3, 4]}])");
    const glm::vec4 p = o.state.model * glm::vec4(1, 1, 1, 1);
    // scale -> (2, 3, 4); rotate 90 about z -> (-3, 2, 4); translate -> (-2, 4, 7).
    EXPECT_NEAR(p.x, -2, 1e-6);
    EXPECT_NEAR(p.y, 4, 1e-6);
    EXPECT_NEAR(p.z, 7, 1e-6);
    EXPECT_EQ(p.w, 1.0f);
    EXPECT_EQ(object_with(R"("transform": [])").state.model, glm::mat4(1.0f));
}

TEST(SceneObject, RotateIsGlRotate) {
    // 120 degrees about (1,1,1) permutes the axes: x -> y -> z -> x.
    const Object o = object_with(R"("transform": [{"rotate": [120, 1, 1, 1]}])");
    const glm::vec4 p = o.state.model * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, 0, 1e-6);
    EXPECT_NEAR(p.y, 1, 1e-6);
    EXPECT_NEAR(p.z, 0, 1e-6);
}

TEST(SceneObject, TransformMatrixIsColumnMajor) {
    const Object o = object_with(R"("transform": [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,6,7,1])");
    EXPECT_EQ(o.state.model * glm::vec4(0, 0, 0, 1), glm::vec4(5, 6, 7, 1));
}

TEST(SceneObject, TransformErrors) {
    EXPECT_OBJECT_ERROR(R"("transform": [{"rotate": [30, 0, 0, 0]}])",
                        "objects[0].transform[0].rotate: the rotation axis must not be zero");
    EXPECT_OBJECT_ERROR(R"("transform": [{"translate": [1, 2, 3]}, {"translate": [1, 2]}])",
                        "objects[0].transform[1].translate: must be an array of 3 finite numbers");
    EXPECT_OBJECT_ERROR(R"("transform": [{"translate": [1, 2, 3], "scale": [1, 1, 1]}])",
                        "objects[0].transform[0]: must have exactly one of");
    EXPECT_OBJECT_ERROR(R"("transform": [{}])", "objects[0].transform[0]: must have exactly one of");
    EXPECT_OBJECT_ERROR(R"("transform": [{"shear": [1, 2, 3]}])", "objects[0].transform[0].shear: unknown key");
    EXPECT_OBJECT_ERROR(R"("transform": [1, 0, 0])", "objects[0].transform: must be an array of 16 finite numbers");
    EXPECT_OBJECT_ERROR(R"("transform": [{"scale": [1, 1, 1]}, 3])", "objects[0].transform[1]: must be an operation");
    EXPECT_OBJECT_ERROR(R"("transform": {"scale": [1, 1, 1]})", "objects[0].transform: must be a 16-number matrix or");
    EXPECT_OBJECT_ERROR(R"("transform": [{"rotate": [30, 1, 0]}])", "objects[0].transform[0].rotate: must be an array of 4");
}

TEST(SceneObject, ClipPlanes) {
    const Object o = object_with(R"("clip_planes": [[1, 0, 0, 0.5], [0, -1, 0, 2]])");
    EXPECT_EQ(o.state.clip_plane_count, 2);
    EXPECT_EQ(o.state.clip_planes[0], glm::vec4(1, 0, 0, 0.5f));
    EXPECT_EQ(o.state.clip_planes[1], glm::vec4(0, -1, 0, 2));
    std::string six = "[[1,0,0,0]";
    for (int i = 1; i < 6; ++i) six += ",[1,0,0,0]";
    EXPECT_EQ(object_with(R"("clip_planes": )" + six + "]").state.clip_plane_count, 6);
    EXPECT_OBJECT_ERROR(R"("clip_planes": )" + six + ",[0,0,1,0]]", "objects[0].clip_planes: at most 6 clip planes, got 7");
    EXPECT_OBJECT_ERROR(R"("clip_planes": [[1, 0, 0]])", "objects[0].clip_planes[0]: must be an array of 4 finite numbers");
}

const std::string kTexturedTriangle =
    R"({"inline": {"primitive": "triangles", "positions": [[0,0,0],[1,0,0],[0,1,0]], "texcoords": [[0,0],[1,0],[0,1]]}})";

TEST(SceneObject, PointSizeAndLineWidth) {
    const Object o = object_with(R"("point_size": 2.5, "line_width": 64)");
    EXPECT_EQ(o.state.point_size, 2.5f);
    EXPECT_EQ(o.state.line_width, 64.0f);
    EXPECT_OBJECT_ERROR(R"("point_size": 0.5)", "objects[0].point_size: must be a finite number in [1, 64]");
    EXPECT_OBJECT_ERROR(R"("line_width": 65)", "objects[0].line_width: must be a finite number in [1, 64]");
}

TEST(SceneObject, TextureDefaultsAndKeys) {
    TempDir dir;
    write_png_2x2(dir.path() / "tex.png");
    const auto parse_in_dir = [&](const std::string& keys) {
        return parse(document(object(kTexturedTriangle, keys)), dir.path()).objects.at(0);
    };
    const Object d = parse_in_dir(R"("texture": {"file": "tex.png"})");
    ASSERT_TRUE(d.texture);
    EXPECT_EQ(d.texture->file, (dir.path() / "tex.png").lexically_normal());
    EXPECT_EQ(d.texture->min_filter, tessera::scene::TextureFilter::NearestMipmapLinear);
    EXPECT_EQ(d.texture->mag_filter, tessera::scene::TextureFilter::Linear);
    EXPECT_EQ(d.texture->wrap_s, tessera::scene::TextureWrap::Repeat);
    EXPECT_EQ(d.texture->wrap_t, tessera::scene::TextureWrap::Repeat);
    EXPECT_EQ(d.texture->env, tessera::scene::TextureEnv::Modulate);
    EXPECT_EQ(d.texture->env_color, glm::vec4(0, 0, 0, 0));
    EXPECT_EQ(d.mesh.texcoords.size(), 3u);

    const Object t = parse_in_dir(R"("texture": {"file": "tex.png", "min_filter": "linear_mipmap_nearest",
                                                 "mag_filter": "nearest", "wrap_s": "clamp_to_edge",
                                                 "env": "blend", "env_color": [2, 0.5, -1, 1]})");
    EXPECT_EQ(t.texture->min_filter, tessera::scene::TextureFilter::LinearMipmapNearest);
    EXPECT_EQ(t.texture->mag_filter, tessera::scene::TextureFilter::Nearest);
    EXPECT_EQ(t.texture->wrap_s, tessera::scene::TextureWrap::ClampToEdge);
    EXPECT_EQ(t.texture->wrap_t, tessera::scene::TextureWrap::Repeat);
    EXPECT_EQ(t.texture->env, tessera::scene::TextureEnv::Blend);
    EXPECT_EQ(t.texture->env_color, glm::vec4(1, 0.5f, 0, 1));  // clamped
}

TEST(SceneObject, TextureErrors) {
    TempDir dir;
    write_png_2x2(dir.path() / "tex.png");
    const auto error_in_dir = [&](const std::string& mesh, const std::string& keys) {
        return error_of(document(object(mesh, keys)), dir.path());
    };
    const std::string missing = error_in_dir(kTexturedTriangle, R"("texture": {"file": "nope.png"})");
    EXPECT_TRUE(starts_with(missing, "objects[0].texture.file: cannot open '" + (dir.path() / "nope.png").string() + "'"))
        << missing;
    EXPECT_TRUE(starts_with(error_in_dir(kTriangle, R"("texture": {"file": "tex.png"})"),
                            "objects[0].texture: the mesh has no texture coordinates"));
    EXPECT_TRUE(starts_with(error_in_dir(kTexturedTriangle, R"("texture": {})"), "objects[0].texture.file: missing (required)"));
    EXPECT_TRUE(starts_with(error_in_dir(kTexturedTriangle, R"("texture": {"file": "tex.png", "mag_filter": "linear_mipmap_linear"})"),
                            "objects[0].texture.mag_filter: must be one of \"nearest\" or \"linear\""));
    EXPECT_TRUE(starts_with(error_in_dir(kTexturedTriangle, R"("texture": {"file": "tex.png", "env": "multiply"})"),
                            "objects[0].texture.env: must be one of"));
    EXPECT_TRUE(starts_with(error_in_dir(kTexturedTriangle, R"("texture": {"file": "tex.png", "wrap": "repeat"})"),
                            "objects[0].texture.wrap: unknown key"));
    EXPECT_TRUE(starts_with(error_in_dir(kTexturedTriangle, R"("texture": {"file": "."})"),
                            "objects[0].texture.file: cannot open"));
}

TEST(SceneObject, AlphaTestFogScissor) {
    const Object o = object_with(R"("alpha_test": {"func": "greater", "ref": 0.5},
                                    "fog": {"mode": "exp2", "color": [0.5, 2, 0, 1], "density": 0.25},
                                    "scissor": [-4, 2, 10, 20])");
    ASSERT_TRUE(o.alpha_test);
    EXPECT_EQ(o.alpha_test->func, tessera::CompareFunc::Greater);
    EXPECT_EQ(o.alpha_test->ref, 0.5f);
    ASSERT_TRUE(o.fog);
    EXPECT_EQ(o.fog->mode, tessera::scene::FogMode::Exp2);
    EXPECT_EQ(o.fog->color, glm::vec4(0.5f, 1, 0, 1));  // clamped
    EXPECT_EQ(o.fog->density, 0.25f);
    EXPECT_EQ(o.fog->start, 0.0f);
    EXPECT_EQ(o.fog->end, 1.0f);
    ASSERT_TRUE(o.scissor);
    EXPECT_EQ(*o.scissor, glm::ivec4(-4, 2, 10, 20));

    const Object f = object_with(R"("fog": {"mode": "linear", "color": [0, 0, 0, 1], "start": 2, "end": 8})");
    EXPECT_EQ(f.fog->density, 1.0f);
    EXPECT_EQ(f.fog->start, 2.0f);
    EXPECT_EQ(f.fog->end, 8.0f);
}

TEST(SceneObject, AlphaTestFogScissorErrors) {
    EXPECT_OBJECT_ERROR(R"("alpha_test": {"ref": 0.5})", "objects[0].alpha_test.func: missing (required)");
    EXPECT_OBJECT_ERROR(R"("alpha_test": {"func": "less"})", "objects[0].alpha_test.ref: missing (required)");
    EXPECT_OBJECT_ERROR(R"("alpha_test": {"func": "less", "ref": 1.5})", "objects[0].alpha_test.ref: must be a finite number in [0, 1]");
    EXPECT_OBJECT_ERROR(R"("alpha_test": {"func": "bigger", "ref": 1})", "objects[0].alpha_test.func: must be one of");
    EXPECT_OBJECT_ERROR(R"("fog": {"color": [0, 0, 0, 1]})", "objects[0].fog.mode: missing (required)");
    EXPECT_OBJECT_ERROR(R"("fog": {"mode": "exp"})", "objects[0].fog.color: missing (required)");
    EXPECT_OBJECT_ERROR(R"("fog": {"mode": "linear", "color": [0, 0, 0, 1], "start": 3, "end": 3})",
                        "objects[0].fog.end: linear fog needs start != end");
    EXPECT_OBJECT_ERROR(R"("fog": {"mode": "linear", "color": [0, 0, 0, 1], "start": 1})",
                        "objects[0].fog.start: linear fog needs start != end");
    EXPECT_NO_THROW(object_with(R"("fog": {"mode": "exp", "color": [0, 0, 0, 1], "start": 1})"));
    EXPECT_OBJECT_ERROR(R"("fog": {"mode": "exp", "color": [0, 0, 0, 1], "density": -1})",
                        "objects[0].fog.density: must be a finite number >= 0");
    EXPECT_OBJECT_ERROR(R"("fog": {"mode": "fancy", "color": [0, 0, 0, 1]})", "objects[0].fog.mode: must be one of");
    EXPECT_OBJECT_ERROR(R"("scissor": [0, 0, 10])", "objects[0].scissor: must be an array of 4 integers");
    EXPECT_OBJECT_ERROR(R"("scissor": [0, 0, -1, 10])", "objects[0].scissor[2]: must be an integer in [0, ");
    EXPECT_OBJECT_ERROR(R"("scissor": [0, 0.5, 1, 10])", "objects[0].scissor[1]: must be an integer in [");
}

TEST(SceneObject, MakeFrameDrawsEveryObjectInOrder) {
    const std::string points = R"({"inline": {"primitive": "points", "positions": [[0,0,0],[1,1,0]]}})";
    const Scene s = parse(document(object(kTriangle, R"("color": [1, 0, 0, 1])") + "," +
                                       object(points, R"("point_size": 3.5)") + "," +
                                       object(R"({"cube": {}})", R"("color": [0, 1, 0, 1])"),
                                   R"("clear": {"color": [0.25, 0.5, 0.75, 1], "depth": 0.5}, )"));
    ASSERT_EQ(s.objects.size(), 3u);
    EXPECT_EQ(s.objects[1].mesh.primitive, tessera::scene::PrimitiveKind::Points);
    const tessera::Frame f = s.make_frame();
    EXPECT_TRUE(f.clear);
    EXPECT_EQ(f.clear_color, glm::vec4(0.25f, 0.5f, 0.75f, 1));
    EXPECT_EQ(f.clear_depth, 0.5f);
    ASSERT_EQ(f.draws.size(), 3u);
    EXPECT_EQ(f.draws[0].state.color, glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(f.draws[1].mesh.primitive, tessera::Primitive::Points);
    EXPECT_EQ(f.draws[1].mesh.vertex_count, 2u);
    EXPECT_EQ(f.draws[1].state.point_size, 3.5f);
    EXPECT_EQ(f.draws[2].state.color, glm::vec4(0, 1, 0, 1));
    const tessera::Mesh& cube = f.draws[2].mesh;
    EXPECT_EQ(cube.primitive, tessera::Primitive::Triangles);
    EXPECT_EQ(cube.positions, s.objects[2].mesh.positions.data());
    EXPECT_EQ(cube.normals, s.objects[2].mesh.normals.data());
    EXPECT_EQ(cube.colors, nullptr);
    EXPECT_EQ(cube.vertex_count, 24u);
    EXPECT_EQ(cube.indices, s.objects[2].mesh.indices.data());
    EXPECT_EQ(cube.index_count, 36u);
    EXPECT_EQ(s.objects[1].mesh.view().primitive, tessera::Primitive::Points);
}

}  // namespace
