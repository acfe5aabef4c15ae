// Frames drawn through tessera/gles1.h are byte-identical to the same frames
// drawn through the native API (scene.make_frame()).
#include <tessera/gles1.h>
#include <tessera/scene/scene.h>

#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace {

// The loader gives triangle meshes as triangle lists; points and lines keep
// their primitive.
GLenum gl_mode(tessera::scene::PrimitiveKind k) {
    using tessera::scene::PrimitiveKind;
    switch (k) {
        case PrimitiveKind::Points: return GL_POINTS;
        case PrimitiveKind::Lines: return GL_LINES;
        case PrimitiveKind::LineStrip: return GL_LINE_STRIP;
        case PrimitiveKind::LineLoop: return GL_LINE_LOOP;
        default: return GL_TRIANGLES;
    }
}

namespace fs = std::filesystem;
using tessera::scene::Object;
using tessera::scene::Scene;

GLenum gl_compare(tessera::CompareFunc f) { return GL_NEVER + static_cast<GLenum>(f); }

GLint gl_filter(tessera::TextureFilter f) {
    static const GLint names[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                                  GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
    return names[static_cast<int>(f)];
}

// Binds the object's texture as GL code would: every level uploaded (the
// scene's levels, so both paths sample the same mips), parameters, env.
void bind_texture_with_gl(const tessera::scene::TextureDesc& t, GLuint name) {
    glBindTexture(GL_TEXTURE_2D, name);
    const tessera::Texture& tex = *t.image;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0; l < tex.level_count(); ++l)
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, tex.level_width(l), tex.level_height(l), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     tex.level_texels(l));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, gl_filter(t.min_filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, gl_filter(t.mag_filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, t.wrap_s == tessera::TextureWrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, t.wrap_t == tessera::TextureWrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE);
    static const GLint envs[] = {GL_MODULATE, GL_REPLACE, GL_DECAL, GL_ADD, GL_BLEND};
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, envs[static_cast<int>(t.env)]);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, glm::value_ptr(t.env_color));
}

void set_material(GLenum face, const tessera::Material& m) {
    glMaterialfv(face, GL_AMBIENT, glm::value_ptr(m.ambient));
    glMaterialfv(face, GL_DIFFUSE, glm::value_ptr(m.diffuse));
    glMaterialfv(face, GL_SPECULAR, glm::value_ptr(m.specular));
    glMaterialfv(face, GL_EMISSION, glm::value_ptr(m.emission));
    glMaterialf(face, GL_SHININESS, m.shininess);
}

// Replays a scene with GL calls, the way fixed-function code would draw it.
void draw_with_gl(const Scene& scene) {
    glViewport(0, 0, scene.width, scene.height);
    glClearColor(scene.clear_color.r, scene.clear_color.g, scene.clear_color.b, scene.clear_color.a);
    glClearDepthf(scene.clear_depth);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(glm::value_ptr(scene.projection));
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(glm::value_ptr(scene.view));
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(scene.light_model.ambient));
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, scene.light_model.local_viewer ? 1.0f : 0.0f);
    glLightModelf(GL_LIGHT_MODEL_TWO_SIDE, scene.light_model.two_sided ? 1.0f : 0.0f);
    for (std::size_t i = 0; i < scene.world_lights.size(); ++i) {
        const tessera::Light& l = scene.world_lights[i];
        const GLenum id = GL_LIGHT0 + GLenum(i);
        glEnable(id);
        glLightfv(id, GL_POSITION, glm::value_ptr(l.position));  // world space, view on the stack
        glLightfv(id, GL_AMBIENT, glm::value_ptr(l.ambient));
        glLightfv(id, GL_DIFFUSE, glm::value_ptr(l.diffuse));
        glLightfv(id, GL_SPECULAR, glm::value_ptr(l.specular));
        const GLfloat dir[4] = {l.spot_direction.x, l.spot_direction.y, l.spot_direction.z, 0.0f};
        glLightfv(id, GL_SPOT_DIRECTION, dir);
        glLightf(id, GL_SPOT_EXPONENT, l.spot_exponent);
        glLightf(id, GL_SPOT_CUTOFF, l.spot_cutoff);
        glLightf(id, GL_CONSTANT_ATTENUATION, l.attenuation.x);
        glLightf(id, GL_LINEAR_ATTENUATION, l.attenuation.y);
        glLightf(id, GL_QUADRATIC_ATTENUATION, l.attenuation.z);
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    for (const Object& o : scene.objects) {
        const tessera::DrawState& s = o.state;
        glPushMatrix();
        glMultMatrixf(glm::value_ptr(s.model));
        for (int p = 0; p < tessera::kMaxClipPlanes; ++p) {
            if (p < s.clip_plane_count) {
                glClipPlanef(GL_CLIP_PLANE0 + p, glm::value_ptr(s.clip_planes[p]));
                glEnable(GL_CLIP_PLANE0 + p);
            } else {
                glDisable(GL_CLIP_PLANE0 + p);
            }
        }
        s.lighting ? glEnable(GL_LIGHTING) : glDisable(GL_LIGHTING);
        glDisable(GL_COLOR_MATERIAL);
        set_material(GL_FRONT, s.front_material);
        set_material(GL_BACK, s.back_material);
        glColor4f(s.color.r, s.color.g, s.color.b, s.color.a);
        if (s.color_material) glEnable(GL_COLOR_MATERIAL);
        glShadeModel(s.shade_model == tessera::ShadeModel::Flat ? GL_FLAT : GL_SMOOTH);
        s.normalize == tessera::NormalizeMode::Normalize ? glEnable(GL_NORMALIZE) : glDisable(GL_NORMALIZE);
        s.normalize == tessera::NormalizeMode::Rescale ? glEnable(GL_RESCALE_NORMAL) : glDisable(GL_RESCALE_NORMAL);
        if (s.cull_face == tessera::CullFace::None) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(s.cull_face == tessera::CullFace::Back    ? GL_BACK
                       : s.cull_face == tessera::CullFace::Front ? GL_FRONT
                                                                 : GL_FRONT_AND_BACK);
        }
        glFrontFace(s.front_face == tessera::FrontFace::CCW ? GL_CCW : GL_CW);
        s.depth_test ? glEnable(GL_DEPTH_TEST) : glDisable(GL_DEPTH_TEST);
        glDepthFunc(gl_compare(s.depth_func));
        glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
        if (s.blend == tessera::BlendMode::None) {
            glDisable(GL_BLEND);
        } else {
            glEnable(GL_BLEND);
            s.blend == tessera::BlendMode::Alpha ? glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA)
                                                 : glBlendFunc(GL_ONE, GL_ONE);
        }
        if (o.fog) {
            glEnable(GL_FOG);
            glFogf(GL_FOG_MODE, GLfloat(o.fog->mode == tessera::FogMode::Linear ? GL_LINEAR
                                        : o.fog->mode == tessera::FogMode::Exp  ? GL_EXP
                                                                                : GL_EXP2));
            glFogfv(GL_FOG_COLOR, glm::value_ptr(o.fog->color));
            glFogf(GL_FOG_DENSITY, o.fog->density);
            glFogf(GL_FOG_START, o.fog->start);
            glFogf(GL_FOG_END, o.fog->end);
        } else {
            glDisable(GL_FOG);
        }
        if (o.alpha_test) {
            glEnable(GL_ALPHA_TEST);
            glAlphaFunc(gl_compare(o.alpha_test->func), o.alpha_test->ref);
        } else {
            glDisable(GL_ALPHA_TEST);
        }
        if (o.scissor) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(o.scissor->x, o.scissor->y, o.scissor->z, o.scissor->w);
        } else {
            glDisable(GL_SCISSOR_TEST);
        }
        glPointSize(s.point_size);
        glLineWidth(s.line_width);
        const auto& m = o.mesh;
        const GLenum mode = gl_mode(m.primitive);
        glVertexPointer(4, GL_FLOAT, 0, m.positions.data());
        m.normals.empty() ? glDisableClientState(GL_NORMAL_ARRAY) : glEnableClientState(GL_NORMAL_ARRAY);
        glNormalPointer(GL_FLOAT, 0, m.normals.data());
        m.colors.empty() ? glDisableClientState(GL_COLOR_ARRAY) : glEnableClientState(GL_COLOR_ARRAY);
        glColorPointer(4, GL_FLOAT, 0, m.colors.data());
        if (o.texture) {
            GLuint name = 0;
            glGenTextures(1, &name);
            bind_texture_with_gl(*o.texture, name);
            glEnable(GL_TEXTURE_2D);
            glEnableClientState(GL_TEXTURE_COORD_ARRAY);
            glTexCoordPointer(2, GL_FLOAT, 0, m.texcoords.data());
        } else {
            glDisable(GL_TEXTURE_2D);
            glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        }
        if (m.indices.empty())
            glDrawArrays(mode, 0, GLsizei(m.positions.size()));
        else
            glDrawElements(mode, GLsizei(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
        glPopMatrix();
    }
    glFinish();
}

class FacadeVsNative : public ::testing::TestWithParam<fs::path> {};

TEST_P(FacadeVsNative, IdenticalBytes) {
    const Scene scene = tessera::scene::load_scene(GetParam());
    for (const auto& o : scene.objects)
        if (o.state.shade_model == tessera::ShadeModel::Phong)
            GTEST_SKIP() << "per-pixel Phong shading is tessera's extension: glShadeModel has no such mode";
    tessera::Device device;
    tessera::Framebuffer native(scene.width, scene.height), facade(scene.width, scene.height);
    const tessera::Frame frame = scene.make_frame();
    device.submit(frame, native).wait();

    tessera::gles1::Context* ctx = tessera::gles1::create_context(device, facade);
    tessera::gles1::make_current(ctx);
    draw_with_gl(scene);
    const GLenum error = glGetError();
    tessera::gles1::destroy_context(ctx);
    ASSERT_EQ(error, GLenum(GL_NO_ERROR));

    const auto a = native.read_rgba8_top_down(), b = facade.read_rgba8_top_down();
    std::size_t differing = 0;
    for (std::size_t i = 0; i < a.size(); i += 4)
        differing += a[i] != b[i] || a[i + 1] != b[i + 1] || a[i + 2] != b[i + 2] || a[i + 3] != b[i + 3];
    EXPECT_EQ(differing, 0u) << "pixels differing between the facade and the native API";
}

std::vector<fs::path> scenes() {
    std::vector<fs::path> out;
    for (const char* dir : {TESSERA_SCENES_DIR, TESSERA_TEST_DATA_DIR "/conformance"}) {
        if (!fs::exists(dir)) continue;
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".json") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

INSTANTIATE_TEST_SUITE_P(Scenes, FacadeVsNative, ::testing::ValuesIn(scenes()), [](const auto& param_info) {
    std::string n = param_info.param.parent_path().filename().string() + "_" + param_info.param.stem().string();
    for (char& c : n)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
    return n;
});

}  // namespace
