#include "osmesa_oracle.h"

#include "gl_replay.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace tessera::conformance {

namespace {

using namespace tessera::glreplay;  // the GL table and the state replay
using tessera::scene::Object;
using tessera::scene::PrimitiveKind;
using tessera::scene::Scene;

GLint gl_filter(TextureFilter f) {
    switch (f) {
    case TextureFilter::Nearest: return GL_NEAREST;
    case TextureFilter::Linear: return GL_LINEAR;
    case TextureFilter::NearestMipmapNearest: return GL_NEAREST_MIPMAP_NEAREST;
    case TextureFilter::LinearMipmapNearest: return GL_LINEAR_MIPMAP_NEAREST;
    case TextureFilter::NearestMipmapLinear: return GL_NEAREST_MIPMAP_LINEAR;
    case TextureFilter::LinearMipmapLinear: return GL_LINEAR_MIPMAP_LINEAR;
    }
    return GL_LINEAR;
}

GLint gl_wrap(TextureWrap w) { return w == TextureWrap::Repeat ? GL_REPEAT : GL_CLAMP_TO_EDGE; }

GLint gl_env(TextureEnv e) {
    switch (e) {
    case TextureEnv::Modulate: return GL_MODULATE;
    case TextureEnv::Replace: return GL_REPLACE;
    case TextureEnv::Decal: return GL_DECAL;
    case TextureEnv::Add: return GL_ADD;
    case TextureEnv::Blend: return GL_BLEND;
    }
    return GL_MODULATE;
}

// The object's texture as a GL texture object holding every level tessera
// built (so that both sample the same mips), its sampler state and env.
// Returns the name (0: no texture) for the caller to delete after the draw.
GLuint setup_texture(const Object& obj) {
    if (!obj.texture) {
        gl.Disable(GL_TEXTURE_2D);
        return 0;
    }
    const scene::TextureDesc& t = *obj.texture;
    const Texture& tex = *t.image;
    GLuint name = 0;
    gl.GenTextures(1, &name);
    gl.BindTexture(GL_TEXTURE_2D, name);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0; l < tex.level_count(); ++l)
        gl.TexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, tex.level_width(l), tex.level_height(l), 0, GL_RGBA,
                      GL_UNSIGNED_BYTE, tex.level_texels(l));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, gl_filter(t.min_filter));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, gl_filter(t.mag_filter));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(t.wrap_s));
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(t.wrap_t));
    gl.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, gl_env(t.env));
    gl.TexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, glm::value_ptr(t.env_color));
    gl.Enable(GL_TEXTURE_2D);
    check_gl("setting up the texture");
    return name;
}

// The keys of issue 6 that fixed-function GL replays directly.
void setup_object_extras(const Object& obj) {
    gl.PointSize(obj.state.point_size);
    gl.LineWidth(obj.state.line_width);
    if (obj.alpha_test) {
        gl.Enable(GL_ALPHA_TEST);
        gl.AlphaFunc(gl_compare(obj.alpha_test->func), obj.alpha_test->ref);
    } else {
        gl.Disable(GL_ALPHA_TEST);
    }
    if (obj.fog) {
        const auto& f = *obj.fog;
        gl.Enable(GL_FOG);
        gl.Fogi(GL_FOG_MODE, f.mode == scene::FogMode::Linear ? GL_LINEAR
                            : f.mode == scene::FogMode::Exp  ? GL_EXP
                                                             : GL_EXP2);
        gl.Fogfv(GL_FOG_COLOR, glm::value_ptr(f.color));
        gl.Fogf(GL_FOG_DENSITY, f.density);
        gl.Fogf(GL_FOG_START, f.start);
        gl.Fogf(GL_FOG_END, f.end);
    } else {
        gl.Disable(GL_FOG);
    }
    if (obj.scissor) {
        gl.Enable(GL_SCISSOR_TEST);
        gl.Scissor(obj.scissor->x, obj.scissor->y, obj.scissor->z, obj.scissor->w);
    } else {
        gl.Disable(GL_SCISSOR_TEST);
    }
    check_gl("setting up points, lines, alpha test, fog, scissor");
}

// Mesa quirk: its fixed-function vertex program lights with the eye
// position V*M*v as it is, without dividing by w (OpenGL 1.5, 2.14.1, and
// pipeline.md section 2 use P/w). Only positional lights see the
// difference (the direction of -P, for local_viewer, does not change). For
// such objects the oracle hands GL the positions divided by w: the same
// points, clipping, window coordinates and depth (for w > 0), but a
// different clip w, i.e. different perspective-correct interpolation, so
// this is exact only for flat shading. Smooth shading of such an object
// cannot be replayed and is refused.
std::vector<glm::vec4> positions_for_gl(const Object& obj, const Scene& scene) {
    const auto& pos = obj.mesh.positions;
    const bool any_w = std::any_of(pos.begin(), pos.end(), [](const glm::vec4& p) { return p.w != 1.0f; });
    const bool positional = std::any_of(scene.world_lights.begin(), scene.world_lights.end(),
                                        [](const Light& l) { return l.position.w != 0.0f; });
    if (!any_w || !obj.state.lighting || !positional) return {};
    if (obj.state.shade_model != ShadeModel::Flat)
        throw OracleError("OSMesa oracle: a smooth-shaded lit object with w != 1 positions under a positional "
                          "light cannot be replayed (Mesa lights with the undivided eye position)");
    std::vector<glm::vec4> out(pos.size());
    for (std::size_t i = 0; i < pos.size(); ++i) {
        if (!(pos[i].w > 0.0f))
            throw OracleError("OSMesa oracle: w <= 0 positions on a lit object under a positional light");
        out[i] = glm::vec4(glm::vec3(pos[i]) / pos[i].w, 1.0f);
    }
    return out;
}

void draw_mesh(const tessera::scene::MeshData& m, const std::vector<glm::vec4>& divided) {
    if (m.positions.empty()) return;
    gl.EnableClientState(GL_VERTEX_ARRAY);
    gl.VertexPointer(4, GL_FLOAT, 0, divided.empty() ? m.positions.data() : divided.data());
    if (!m.normals.empty()) {
        gl.EnableClientState(GL_NORMAL_ARRAY);
        gl.NormalPointer(GL_FLOAT, 0, m.normals.data());
    } else {
        gl.DisableClientState(GL_NORMAL_ARRAY);
    }
    if (!m.colors.empty()) {
        gl.EnableClientState(GL_COLOR_ARRAY);
        gl.ColorPointer(4, GL_FLOAT, 0, m.colors.data());
    } else {
        gl.DisableClientState(GL_COLOR_ARRAY);
    }
    if (!m.texcoords.empty()) {
        gl.EnableClientState(GL_TEXTURE_COORD_ARRAY);
        gl.TexCoordPointer(2, GL_FLOAT, 0, m.texcoords.data());
    } else {
        gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    }
    const GLenum mode = gl_primitive(m.primitive);
    if (m.indices.empty())
        gl.DrawArrays(mode, 0, static_cast<GLsizei>(m.positions.size()));
    else
        gl.DrawElements(mode, static_cast<GLsizei>(m.indices.size()), GL_UNSIGNED_INT, m.indices.data());
    gl.DisableClientState(GL_VERTEX_ARRAY);
    gl.DisableClientState(GL_NORMAL_ARRAY);
    gl.DisableClientState(GL_COLOR_ARRAY);
    gl.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    check_gl("drawing a mesh");
}

}  // namespace

std::vector<std::uint8_t> render_with_osmesa(const Scene& scene, const OsmesaOptions& options,
                                             OsmesaInfo* info) {
    const int w = scene.width, h = scene.height;
    if (w < 1 || h < 1 || w > 16384 || h > 16384) throw OracleError("OSMesa oracle: bad image size");

    // Read by Mesa once, when the first context creates the gallium screen.
    setenv("GALLIUM_DRIVER", options.driver.c_str(), 1);
    // Exact texture filtering (float weights) instead of llvmpipe's default
    // 8-bit weights for RGBA8 textures (pipeline spec: no 8-bit weights).
    // Read once per process too, when gallivm initializes.
    const char* perf = std::getenv("GALLIVM_PERF");
    std::string perf_flags = perf ? perf : "";
    if (perf_flags.find("no_aos_sampling") == std::string::npos) {
        if (!perf_flags.empty()) perf_flags += ",";
        perf_flags += "no_aos_sampling";
        setenv("GALLIVM_PERF", perf_flags.c_str(), 1);
    }
    if (options.threads >= 0) setenv("LP_NUM_THREADS", std::to_string(options.threads).c_str(), 1);

    MesaContext context(w, h, "OSMesa oracle");
    if (info) *info = {context.renderer(), context.version(), {}};
    context.require_driver(options.driver);

    // Declared after the context: destroyed before it.
    bool stencil = false;  // only scenes that use it get a stencil buffer (as tessera's Framebuffer)
    for (const Object& obj : scene.objects) stencil = stencil || obj.state.stencil.enabled;
    Fbo fbo(w, h, stencil);
    clear_frame(scene);
    check_gl("clearing");

    setup_lights(scene);
    for (const Object& obj : scene.objects) {
        setup_object_state(obj, w, h);
        setup_object_extras(obj);
        const GLuint texture = setup_texture(obj);
        draw_mesh(obj.mesh, positions_for_gl(obj, scene));
        if (texture) gl.DeleteTextures(1, &texture);
    }
    gl.Finish();

    std::vector<std::uint8_t> pixels = read_rgba8_top_down(w, h);
    if (options.read_depth && info) {
        std::vector<float> depth(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
        gl.ReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
        check_gl("reading depth");
        info->depth = flip_rows(depth, h);
    }
    return pixels;
}

}  // namespace tessera::conformance
