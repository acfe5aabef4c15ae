// The fixed-point (16.16, GLfixed) forms of the Common profile and the
// OES_fixed_point / OES_single_precision aliases: each converts its
// arguments and calls the float entry point, so both forms share one
// implementation (and one error check). Enum-valued parameters passed as
// GLfixed (glTexEnvx's GL_TEXTURE_ENV_MODE, glFogx's GL_FOG_MODE, ...) are
// the enum itself, not 16.16, as the specification says.
#include <tessera/gles1.h>

#include "saturate.h"

#include <array>

namespace {

constexpr GLfloat from_fixed(GLfixed x) { return GLfloat(x) * (1.0f / 65536.0f); }

template <std::size_t N>
std::array<GLfloat, N> from_fixed(const GLfixed* x) {
    std::array<GLfloat, N> f{};
    if (x)
        for (std::size_t i = 0; i < N; ++i) f[i] = from_fixed(x[i]);
    return f;
}

// Float to 16.16, saturating (GL leaves out-of-range values undefined;
// saturating keeps the sign and never overflows).
GLfixed to_fixed(GLfloat f) { return tessera::gles1::saturate_to_int32(double(f) * 65536.0); }

// How many values a vector query or setter of `pname` takes (the x forms
// convert that many).
int light_values(GLenum pname) {
    switch (pname) {
        case GL_AMBIENT: case GL_DIFFUSE: case GL_SPECULAR: case GL_POSITION: case GL_EMISSION:
        case GL_AMBIENT_AND_DIFFUSE: return 4;
        case GL_SPOT_DIRECTION: return 3;
        default: return 1;
    }
}

// Texture environment and parameter values that are enums, not numbers.
bool tex_env_is_enum(GLenum pname) {
    switch (pname) {
        case GL_TEXTURE_ENV_MODE: case GL_COMBINE_RGB: case GL_COMBINE_ALPHA:
        case GL_SRC0_RGB: case GL_SRC1_RGB: case GL_SRC2_RGB: case GL_SRC0_ALPHA: case GL_SRC1_ALPHA:
        case GL_SRC2_ALPHA: case GL_OPERAND0_RGB: case GL_OPERAND1_RGB: case GL_OPERAND2_RGB:
        case GL_OPERAND0_ALPHA: case GL_OPERAND1_ALPHA: case GL_OPERAND2_ALPHA: case GL_COORD_REPLACE_OES:
            return true;
        default: return false;
    }
}

}  // namespace

extern "C" {

void GL_APIENTRY glAlphaFuncx(GLenum func, GLfixed ref) { glAlphaFunc(func, from_fixed(ref)); }
void GL_APIENTRY glClearColorx(GLfixed r, GLfixed g, GLfixed b, GLfixed a) {
    glClearColor(from_fixed(r), from_fixed(g), from_fixed(b), from_fixed(a));
}
void GL_APIENTRY glClearDepthx(GLfixed depth) { glClearDepthf(from_fixed(depth)); }
void GL_APIENTRY glClipPlanex(GLenum plane, const GLfixed* equation) {
    const auto e = from_fixed<4>(equation);
    glClipPlanef(plane, equation ? e.data() : nullptr);
}
void GL_APIENTRY glColor4x(GLfixed r, GLfixed g, GLfixed b, GLfixed a) {
    glColor4f(from_fixed(r), from_fixed(g), from_fixed(b), from_fixed(a));
}
void GL_APIENTRY glDepthRangex(GLfixed n, GLfixed f) { glDepthRangef(from_fixed(n), from_fixed(f)); }
void GL_APIENTRY glFogx(GLenum pname, GLfixed param) {
    glFogf(pname, pname == GL_FOG_MODE ? GLfloat(param) : from_fixed(param));
}
void GL_APIENTRY glFogxv(GLenum pname, const GLfixed* params) {
    if (pname == GL_FOG_MODE) {
        const GLfloat mode = params ? GLfloat(params[0]) : 0.0f;
        return glFogfv(pname, &mode);
    }
    const auto f = from_fixed<4>(params);
    glFogfv(pname, f.data());
}
void GL_APIENTRY glFrustumx(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f) {
    glFrustumf(from_fixed(l), from_fixed(r), from_fixed(b), from_fixed(t), from_fixed(n), from_fixed(f));
}
void GL_APIENTRY glLightModelx(GLenum pname, GLfixed param) { glLightModelf(pname, from_fixed(param)); }
void GL_APIENTRY glLightModelxv(GLenum pname, const GLfixed* params) {
    const auto f = from_fixed<4>(params);
    glLightModelfv(pname, f.data());
}
void GL_APIENTRY glLightx(GLenum light, GLenum pname, GLfixed param) { glLightf(light, pname, from_fixed(param)); }
void GL_APIENTRY glLightxv(GLenum light, GLenum pname, const GLfixed* params) {
    std::array<GLfloat, 4> f{};
    for (int i = 0; params && i < light_values(pname); ++i) f[i] = from_fixed(params[i]);
    glLightfv(light, pname, f.data());
}
void GL_APIENTRY glLineWidthx(GLfixed width) { glLineWidth(from_fixed(width)); }
void GL_APIENTRY glLoadMatrixx(const GLfixed* m) {
    const auto f = from_fixed<16>(m);
    glLoadMatrixf(f.data());
}
void GL_APIENTRY glMaterialx(GLenum face, GLenum pname, GLfixed param) {
    glMaterialf(face, pname, from_fixed(param));
}
void GL_APIENTRY glMaterialxv(GLenum face, GLenum pname, const GLfixed* params) {
    std::array<GLfloat, 4> f{};
    for (int i = 0; params && i < light_values(pname); ++i) f[i] = from_fixed(params[i]);
    glMaterialfv(face, pname, f.data());
}
void GL_APIENTRY glMultMatrixx(const GLfixed* m) {
    const auto f = from_fixed<16>(m);
    glMultMatrixf(f.data());
}
void GL_APIENTRY glMultiTexCoord4x(GLenum texture, GLfixed s, GLfixed t, GLfixed r, GLfixed q) {
    glMultiTexCoord4f(texture, from_fixed(s), from_fixed(t), from_fixed(r), from_fixed(q));
}
void GL_APIENTRY glNormal3x(GLfixed nx, GLfixed ny, GLfixed nz) {
    glNormal3f(from_fixed(nx), from_fixed(ny), from_fixed(nz));
}
void GL_APIENTRY glOrthox(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f) {
    glOrthof(from_fixed(l), from_fixed(r), from_fixed(b), from_fixed(t), from_fixed(n), from_fixed(f));
}
void GL_APIENTRY glPointParameterx(GLenum pname, GLfixed param) { glPointParameterf(pname, from_fixed(param)); }
void GL_APIENTRY glPointParameterxv(GLenum pname, const GLfixed* params) {
    const auto f = from_fixed<3>(params);
    glPointParameterfv(pname, f.data());
}
void GL_APIENTRY glPointSizex(GLfixed size) { glPointSize(from_fixed(size)); }
void GL_APIENTRY glPolygonOffsetx(GLfixed factor, GLfixed units) {
    glPolygonOffset(from_fixed(factor), from_fixed(units));
}
void GL_APIENTRY glRotatex(GLfixed angle, GLfixed x, GLfixed y, GLfixed z) {
    glRotatef(from_fixed(angle), from_fixed(x), from_fixed(y), from_fixed(z));
}
void GL_APIENTRY glSampleCoveragex(GLclampx value, GLboolean invert) { glSampleCoverage(from_fixed(value), invert); }
void GL_APIENTRY glScalex(GLfixed x, GLfixed y, GLfixed z) { glScalef(from_fixed(x), from_fixed(y), from_fixed(z)); }
void GL_APIENTRY glTexEnvx(GLenum target, GLenum pname, GLfixed param) {
    glTexEnvf(target, pname, tex_env_is_enum(pname) ? GLfloat(param) : from_fixed(param));
}
void GL_APIENTRY glTexEnvxv(GLenum target, GLenum pname, const GLfixed* params) {
    if (pname == GL_TEXTURE_ENV_COLOR) {
        const auto f = from_fixed<4>(params);
        return glTexEnvfv(target, pname, f.data());
    }
    const GLfloat f = !params ? 0.0f : tex_env_is_enum(pname) ? GLfloat(params[0]) : from_fixed(params[0]);
    glTexEnvfv(target, pname, &f);
}
// Texture parameters are all enums (filters, wraps, GL_GENERATE_MIPMAP's boolean).
void GL_APIENTRY glTexParameterx(GLenum target, GLenum pname, GLfixed param) {
    glTexParameterf(target, pname, GLfloat(param));
}
void GL_APIENTRY glTexParameterxv(GLenum target, GLenum pname, const GLfixed* params) {
    if (pname == GL_TEXTURE_CROP_RECT_OES) {
        GLint crop[4] = {0, 0, 0, 0};
        for (int i = 0; params && i < 4; ++i) crop[i] = params[i];
        return glTexParameteriv(target, pname, crop);
    }
    const GLfloat f = params ? GLfloat(params[0]) : 0.0f;
    glTexParameterfv(target, pname, &f);
}
void GL_APIENTRY glTranslatex(GLfixed x, GLfixed y, GLfixed z) {
    glTranslatef(from_fixed(x), from_fixed(y), from_fixed(z));
}

// Queries: the float query, converted. Enum-valued state (GL_FOG_MODE,
// GL_TEXTURE_ENV_MODE, filters...) comes back as the enum, as glGetIntegerv would.
void GL_APIENTRY glGetClipPlanex(GLenum plane, GLfixed* equation) {
    GLfloat f[4] = {0, 0, 0, 0};
    glGetClipPlanef(plane, f);
    for (int i = 0; equation && i < 4; ++i) equation[i] = to_fixed(f[i]);
}
void GL_APIENTRY glGetLightxv(GLenum light, GLenum pname, GLfixed* params) {
    GLfloat f[4] = {0, 0, 0, 0};
    glGetLightfv(light, pname, f);
    for (int i = 0; params && i < light_values(pname); ++i) params[i] = to_fixed(f[i]);
}
void GL_APIENTRY glGetMaterialxv(GLenum face, GLenum pname, GLfixed* params) {
    GLfloat f[4] = {0, 0, 0, 0};
    glGetMaterialfv(face, pname, f);
    for (int i = 0; params && i < light_values(pname); ++i) params[i] = to_fixed(f[i]);
}
void GL_APIENTRY glGetTexEnvxv(GLenum target, GLenum pname, GLfixed* params) {
    if (!params) return;
    if (pname == GL_TEXTURE_ENV_COLOR) {
        GLfloat f[4] = {0, 0, 0, 0};
        glGetTexEnvfv(target, pname, f);
        for (int i = 0; i < 4; ++i) params[i] = to_fixed(f[i]);
    } else if (tex_env_is_enum(pname)) {
        GLint v = 0;
        glGetTexEnviv(target, pname, &v);
        params[0] = v;
    } else {
        GLfloat f = 0.0f;
        glGetTexEnvfv(target, pname, &f);
        params[0] = to_fixed(f);
    }
}
void GL_APIENTRY glGetTexParameterxv(GLenum target, GLenum pname, GLfixed* params) {
    GLint v[4] = {0, 0, 0, 0};
    glGetTexParameteriv(target, pname, v);
    const int n = pname == GL_TEXTURE_CROP_RECT_OES ? 4 : 1;
    for (int i = 0; params && i < n; ++i) params[i] = v[i];
}

// OES_fixed_point: the same functions under their extension names.
void GL_APIENTRY glAlphaFuncxOES(GLenum func, GLfixed ref) { glAlphaFuncx(func, ref); }
void GL_APIENTRY glClearColorxOES(GLfixed r, GLfixed g, GLfixed b, GLfixed a) { glClearColorx(r, g, b, a); }
void GL_APIENTRY glClearDepthxOES(GLfixed depth) { glClearDepthx(depth); }
void GL_APIENTRY glClipPlanexOES(GLenum plane, const GLfixed* equation) { glClipPlanex(plane, equation); }
void GL_APIENTRY glColor4xOES(GLfixed r, GLfixed g, GLfixed b, GLfixed a) { glColor4x(r, g, b, a); }
void GL_APIENTRY glDepthRangexOES(GLfixed n, GLfixed f) { glDepthRangex(n, f); }
void GL_APIENTRY glFogxOES(GLenum pname, GLfixed param) { glFogx(pname, param); }
void GL_APIENTRY glFogxvOES(GLenum pname, const GLfixed* params) { glFogxv(pname, params); }
void GL_APIENTRY glFrustumxOES(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f) {
    glFrustumx(l, r, b, t, n, f);
}
void GL_APIENTRY glGetClipPlanexOES(GLenum plane, GLfixed* equation) { glGetClipPlanex(plane, equation); }
void GL_APIENTRY glGetFixedvOES(GLenum pname, GLfixed* params) { glGetFixedv(pname, params); }
void GL_APIENTRY glGetLightxvOES(GLenum light, GLenum pname, GLfixed* params) { glGetLightxv(light, pname, params); }
void GL_APIENTRY glGetMaterialxvOES(GLenum face, GLenum pname, GLfixed* params) {
    glGetMaterialxv(face, pname, params);
}
void GL_APIENTRY glGetTexEnvxvOES(GLenum target, GLenum pname, GLfixed* params) {
    glGetTexEnvxv(target, pname, params);
}
void GL_APIENTRY glGetTexParameterxvOES(GLenum target, GLenum pname, GLfixed* params) {
    glGetTexParameterxv(target, pname, params);
}
void GL_APIENTRY glLightModelxOES(GLenum pname, GLfixed param) { glLightModelx(pname, param); }
void GL_APIENTRY glLightModelxvOES(GLenum pname, const GLfixed* params) { glLightModelxv(pname, params); }
void GL_APIENTRY glLightxOES(GLenum light, GLenum pname, GLfixed param) { glLightx(light, pname, param); }
void GL_APIENTRY glLightxvOES(GLenum light, GLenum pname, const GLfixed* params) { glLightxv(light, pname, params); }
void GL_APIENTRY glLineWidthxOES(GLfixed width) { glLineWidthx(width); }
void GL_APIENTRY glLoadMatrixxOES(const GLfixed* m) { glLoadMatrixx(m); }
void GL_APIENTRY glMaterialxOES(GLenum face, GLenum pname, GLfixed param) { glMaterialx(face, pname, param); }
void GL_APIENTRY glMaterialxvOES(GLenum face, GLenum pname, const GLfixed* params) {
    glMaterialxv(face, pname, params);
}
void GL_APIENTRY glMultMatrixxOES(const GLfixed* m) { glMultMatrixx(m); }
void GL_APIENTRY glMultiTexCoord4xOES(GLenum texture, GLfixed s, GLfixed t, GLfixed r, GLfixed q) {
    glMultiTexCoord4x(texture, s, t, r, q);
}
void GL_APIENTRY glNormal3xOES(GLfixed nx, GLfixed ny, GLfixed nz) { glNormal3x(nx, ny, nz); }
void GL_APIENTRY glOrthoxOES(GLfixed l, GLfixed r, GLfixed b, GLfixed t, GLfixed n, GLfixed f) {
    glOrthox(l, r, b, t, n, f);
}
void GL_APIENTRY glPointParameterxOES(GLenum pname, GLfixed param) { glPointParameterx(pname, param); }
void GL_APIENTRY glPointParameterxvOES(GLenum pname, const GLfixed* params) { glPointParameterxv(pname, params); }
void GL_APIENTRY glPointSizexOES(GLfixed size) { glPointSizex(size); }
void GL_APIENTRY glPolygonOffsetxOES(GLfixed factor, GLfixed units) { glPolygonOffsetx(factor, units); }
void GL_APIENTRY glRotatexOES(GLfixed angle, GLfixed x, GLfixed y, GLfixed z) { glRotatex(angle, x, y, z); }
void GL_APIENTRY glSampleCoveragexOES(GLclampx value, GLboolean invert) { glSampleCoveragex(value, invert); }
void GL_APIENTRY glScalexOES(GLfixed x, GLfixed y, GLfixed z) { glScalex(x, y, z); }
void GL_APIENTRY glTexEnvxOES(GLenum target, GLenum pname, GLfixed param) { glTexEnvx(target, pname, param); }
void GL_APIENTRY glTexEnvxvOES(GLenum target, GLenum pname, const GLfixed* params) {
    glTexEnvxv(target, pname, params);
}
void GL_APIENTRY glTexParameterxOES(GLenum target, GLenum pname, GLfixed param) {
    glTexParameterx(target, pname, param);
}
void GL_APIENTRY glTexParameterxvOES(GLenum target, GLenum pname, const GLfixed* params) {
    glTexParameterxv(target, pname, params);
}
void GL_APIENTRY glTranslatexOES(GLfixed x, GLfixed y, GLfixed z) { glTranslatex(x, y, z); }

// OES_single_precision: the float forms under their extension names.
void GL_APIENTRY glClearDepthfOES(GLclampf depth) { glClearDepthf(depth); }
void GL_APIENTRY glClipPlanefOES(GLenum plane, const GLfloat* equation) { glClipPlanef(plane, equation); }
void GL_APIENTRY glDepthRangefOES(GLclampf n, GLclampf f) { glDepthRangef(n, f); }
void GL_APIENTRY glFrustumfOES(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
    glFrustumf(l, r, b, t, n, f);
}
void GL_APIENTRY glGetClipPlanefOES(GLenum plane, GLfloat* equation) { glGetClipPlanef(plane, equation); }
void GL_APIENTRY glOrthofOES(GLfloat l, GLfloat r, GLfloat b, GLfloat t, GLfloat n, GLfloat f) {
    glOrthof(l, r, b, t, n, f);
}

}  // extern "C"
