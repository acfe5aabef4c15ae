// Mesa through OSMesa, shared by the conformance oracle (osmesa_oracle.h)
// and the llvmpipe benchmark (bench/gl_player.h): the table of GL entry
// points, the context, the frame's clear and read-back, and the
// fixed-function replay of a tessera Scene's state.
//
// Every entry point comes from OSMesaGetProcAddress rather than being linked
// by name: tessera's GL ES facade (libtessera_gles1) defines gl* symbols of
// its own, and a by-name call could bind to those and render with tessera.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include "gl_replay_error.h"

#include <tessera/scene/scene.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tessera::glreplay {

#define TESSERA_GL_REPLAY_FUNCTIONS(X)                                                                 \
    X(AlphaFunc) X(BindBuffer) X(BindFramebuffer) X(BindRenderbuffer) X(BlendFunc) X(BufferData)      \
    X(CheckFramebufferStatus) X(Clear) X(ClearColor) X(ClearDepth) X(ClearStencil) X(ClipPlane) X(Color4fv)           \
    X(ColorMask) X(ColorMaterial) X(ColorPointer) X(CullFace) X(DeleteBuffers) X(DeleteFramebuffers)  \
    X(DeleteRenderbuffers) X(DepthFunc) X(DepthMask) X(DepthRange) X(Disable) X(DisableClientState)   \
    X(DrawArrays) X(DrawElements) X(Enable) X(EnableClientState) X(Finish) X(Fogf) X(Fogfv) X(Fogi)   \
    X(FramebufferRenderbuffer) X(FrontFace) X(GenBuffers) X(GenFramebuffers) X(GenRenderbuffers)      \
    X(GetError) X(GetString) X(LightModelfv) X(LightModeli) X(Lightf) X(Lightfv) X(LineWidth)         \
    X(LoadMatrixf) X(LogicOp) X(Materialf) X(Materialfv) X(MatrixMode) X(Normal3f) X(NormalPointer)              \
    X(PixelStorei) X(PointSize) X(PolygonOffset) X(ReadPixels) X(RenderbufferStorage) X(Scissor) X(ShadeModel) X(StencilFunc) X(StencilMask) X(StencilOp)         \
    X(VertexPointer) X(Viewport)                                                                      \
    X(BindTexture) X(DeleteTextures) X(GenTextures) X(TexCoordPointer) X(TexEnvfv) X(TexEnvi)         \
    X(TexImage2D) X(TexParameteri)

struct GlApi {
#define TESSERA_GL_REPLAY_MEMBER(name) decltype(&::gl##name) name = nullptr;
    TESSERA_GL_REPLAY_FUNCTIONS(TESSERA_GL_REPLAY_MEMBER)
#undef TESSERA_GL_REPLAY_MEMBER
    // Fills the table; a context must be current. Throws GlReplayError.
    void load();
};
extern GlApi gl;

// Throws GlReplayError naming `what` if GL has recorded an error.
void check_gl(const char* what);
GLenum gl_compare(CompareFunc f);
GLenum gl_primitive(scene::PrimitiveKind p);
void set_enabled(GLenum cap, bool on);

// Lights go in with the view matrix on the modelview stack, so GL moves them
// to eye space as the loader does (OpenGL 1.5, 2.14.1); light model too.
void setup_lights(const scene::Scene& scene);
// Matrices (modelview = view * model), clip planes, materials, shading,
// culling, depth and blending of one object.
// width, height: the framebuffer's size, for DrawState::viewport's -1 (the
// whole framebuffer); 0 leaves GL's viewport as clear_frame set it.
void setup_object_state(const scene::Object& obj, int width = 0, int height = 0);

// An OSMesa context (RGBA, compatibility profile) made current on a
// window-system buffer of the image's size, which only makes it current:
// drawing goes to an Fbo. Loads `gl`. Errors are GlReplayErrors starting
// with `who`. Mesa reads GALLIUM_DRIVER and LP_NUM_THREADS once per process,
// when the first context is made: set them before.
class MesaContext {
public:
    MesaContext(int width, int height, std::string who);
    ~MesaContext();  // releases the context if current, destroys it
    MesaContext(const MesaContext&) = delete;
    MesaContext& operator=(const MesaContext&) = delete;

    void make_current();  // nothing to do when it is current already
    // Throws unless GL_RENDERER names `driver` ("llvmpipe", "softpipe").
    void require_driver(const std::string& driver) const;
    const std::string& renderer() const { return renderer_; }  // glGetString(GL_RENDERER)
    const std::string& version() const { return version_; }    // glGetString(GL_VERSION)

private:
    OSMesaContext ctx_ = nullptr;
    int width_, height_;
    std::string who_;
    std::vector<std::uint8_t> winsys_;
    std::string renderer_, version_;
};

// The start of a frame into the bound framebuffer: viewport = the whole
// image, depth range [0, 1], no dither or scissor, every mask on, color and
// depth cleared to the scene's.
void clear_frame(const scene::Scene& scene);

// A framebuffer object with tessera's formats: RGBA8 color, float depth,
// and with_stencil an 8-bit stencil (GL_DEPTH32F_STENCIL8).
struct Fbo {
    GLuint fbo = 0, color = 0, depth = 0;
    Fbo(int w, int h, bool with_stencil = false);
    ~Fbo();
    Fbo(const Fbo&) = delete;
    Fbo& operator=(const Fbo&) = delete;
};

// GL rows are bottom row first; tessera's images top row first.
template <typename T>
std::vector<T> flip_rows(const std::vector<T>& in, int h) {
    const std::size_t row = in.size() / static_cast<std::size_t>(h);
    std::vector<T> out(in.size());
    for (int y = 0; y < h; ++y)
        std::copy_n(in.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row), row,
                    out.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(h - 1 - y) * row));
    return out;
}

// The bound framebuffer's width*height RGBA8 pixels, top row first (the
// order of Framebuffer::read_rgba8_top_down).
std::vector<std::uint8_t> read_rgba8_top_down(int width, int height);

}  // namespace tessera::glreplay
