// EGL configs: the fixed table tessera offers, attribute queries, and
// eglChooseConfig's matching and sorting rules (EGL 1.4 section 3.4).
#pragma once

#include <EGL/egl.h>

#include <span>
#include <vector>

namespace tessera::egl {

// One EGLConfig. Color is stored as RGBA8 whatever the config says (an
// RGB565 config is reported with 5/6/5 bits, rendered at 8 bits per channel);
// depth is tessera's 32-bit float buffer, reported as 24 bits.
struct Config {
    EGLint id = 0;  // EGL_CONFIG_ID, 1-based
    EGLint red = 8, green = 8, blue = 8, alpha = 8;
    EGLint depth = 0, stencil = 0;
    EGLint native_visual_id = 0;    // the X visual windows of this config need (0: no X display)
    EGLint native_visual_type = EGL_NONE;

    EGLint buffer_size() const { return red + green + blue + alpha; }
};

// The configs of a display: RGBA8888 and RGB565, each with and without a
// depth buffer and with and without an 8-bit stencil buffer.
std::vector<Config> make_configs(EGLint native_visual_id, EGLint native_visual_type);

// eglGetConfigAttrib: false for an attribute that is not a config attribute.
bool config_attrib(const Config& config, EGLint attribute, EGLint* value);

// eglChooseConfig: the configs matching `attrib_list` (EGL_NONE-terminated,
// may be null), best first. Returns EGL_SUCCESS or the error to report
// (EGL_BAD_ATTRIBUTE for an unknown attribute or a bad value).
EGLint choose_configs(std::span<const Config> configs, const EGLint* attrib_list,
                      std::vector<const Config*>& matches);

}  // namespace tessera::egl
