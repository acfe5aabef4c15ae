/* EGL displays and configs: initialization errors, eglGetConfigs,
 * eglChooseConfig's matching and sorting rules (EGL 1.4 section 3.4.1),
 * eglGetConfigAttrib. */
#include "harness.h"

#include <string.h>

#define MAX_CONFIGS 256

static EGLint attrib(EGLDisplay d, EGLConfig c, EGLint a) {
    EGLint v = -12345;
    tc_check(eglGetConfigAttrib(d, c, a, &v), "eglGetConfigAttrib(0x%04x): 0x%04x", (unsigned)a,
             (unsigned)eglGetError());
    return v;
}

/* The sum of the color sizes the caller asked for (non-zero, not EGL_DONT_CARE). */
static EGLint asked_color_bits(EGLDisplay d, EGLConfig c, const EGLint* asked) {
    EGLint bits = 0;
    for (const EGLint* a = asked; a[0] != EGL_NONE; a += 2) {
        const int color = a[0] == EGL_RED_SIZE || a[0] == EGL_GREEN_SIZE || a[0] == EGL_BLUE_SIZE ||
                          a[0] == EGL_ALPHA_SIZE;
        if (color && a[1] > 0 && a[1] != EGL_DONT_CARE) bits += attrib(d, c, a[0]);
    }
    return bits;
}

/* Every config returned matches `asked` and they come in the order of the
 * specification's sort keys. */
static EGLint check_choose(EGLDisplay d, const EGLint* asked, const char* what) {
    EGLConfig configs[MAX_CONFIGS];
    EGLint count = -1, total = -1;
    tc_check(eglChooseConfig(d, asked, NULL, 0, &total), "%s: count", what);
    tc_check(eglChooseConfig(d, asked, configs, MAX_CONFIGS, &count), "%s", what);
    tc_check(count == total || (total > MAX_CONFIGS && count == MAX_CONFIGS), "%s: %d then %d configs", what, total,
             count);
    for (EGLint i = 0; i < count; ++i) {
        for (const EGLint* a = asked; a[0] != EGL_NONE; a += 2) {
            const EGLint v = attrib(d, configs[i], a[0]);
            if (a[1] == EGL_DONT_CARE) continue;
            if (a[0] == EGL_SURFACE_TYPE || a[0] == EGL_RENDERABLE_TYPE) {
                tc_check((v & a[1]) == a[1], "%s: config %d mask 0x%x lacks 0x%x", what, i, v, a[1]);
            } else {
                tc_check(v >= a[1], "%s: config %d has %d for 0x%04x, asked at least %d", what, i, v, a[0], a[1]);
            }
        }
        if (i == 0) continue;
        const EGLConfig p = configs[i - 1], c = configs[i];
        const EGLint pc = asked_color_bits(d, p, asked), cc = asked_color_bits(d, c, asked);
        if (attrib(d, p, EGL_CONFIG_CAVEAT) != attrib(d, c, EGL_CONFIG_CAVEAT)) continue;
        if (attrib(d, p, EGL_COLOR_BUFFER_TYPE) != attrib(d, c, EGL_COLOR_BUFFER_TYPE)) continue;
        tc_check(pc >= cc, "%s: config %d has more color bits (%d) than config %d (%d)", what, i, cc, i - 1, pc);
        if (pc != cc) continue;
        tc_check(attrib(d, p, EGL_BUFFER_SIZE) <= attrib(d, c, EGL_BUFFER_SIZE), "%s: buffer size order at %d", what, i);
        if (attrib(d, p, EGL_BUFFER_SIZE) != attrib(d, c, EGL_BUFFER_SIZE)) continue;
        if (attrib(d, p, EGL_SAMPLE_BUFFERS) != attrib(d, c, EGL_SAMPLE_BUFFERS)) continue;
        if (attrib(d, p, EGL_SAMPLES) != attrib(d, c, EGL_SAMPLES)) continue;
        tc_check(attrib(d, p, EGL_DEPTH_SIZE) <= attrib(d, c, EGL_DEPTH_SIZE), "%s: depth order at %d", what, i);
        if (attrib(d, p, EGL_DEPTH_SIZE) != attrib(d, c, EGL_DEPTH_SIZE)) continue;
        tc_check(attrib(d, p, EGL_STENCIL_SIZE) <= attrib(d, c, EGL_STENCIL_SIZE), "%s: stencil order at %d", what, i);
    }
    return count;
}

int main(int argc, char** argv) {
    tc_begin(argc, argv);
    tc_check_egl_error(EGL_SUCCESS);

    /* Errors before and during initialization. */
    tc_check(!eglInitialize(EGL_NO_DISPLAY, NULL, NULL), "eglInitialize(EGL_NO_DISPLAY)");
    tc_check_egl_error(EGL_BAD_DISPLAY);
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    tc_check(d != EGL_NO_DISPLAY, "eglGetDisplay(EGL_DEFAULT_DISPLAY)");
    tc_check(eglGetDisplay(EGL_DEFAULT_DISPLAY) == d, "one handle per native display");
    EGLint n = 0;
    tc_check(!eglGetConfigs(d, NULL, 0, &n), "eglGetConfigs before eglInitialize");
    tc_check_egl_error(EGL_NOT_INITIALIZED);
    tc_check(eglQueryString(d, EGL_VENDOR) == NULL, "eglQueryString before eglInitialize");
    tc_check_egl_error(EGL_NOT_INITIALIZED);

    EGLint major = 0, minor = 0;
    tc_check(eglInitialize(d, &major, &minor), "eglInitialize");
    tc_check_egl_error(EGL_SUCCESS);
    tc_check(major == 1 && minor >= 4, "EGL %d.%d", major, minor);
    tc_check(eglInitialize(d, NULL, NULL), "a second eglInitialize");
    tc_impl_value("EGL_VERSION", "%s", eglQueryString(d, EGL_VERSION));
    tc_impl_value("EGL_VENDOR", "%s", eglQueryString(d, EGL_VENDOR));
    tc_check(strstr(eglQueryString(d, EGL_CLIENT_APIS), "OpenGL_ES") != NULL, "EGL_CLIENT_APIS");
    tc_check(strstr(eglQueryString(d, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context") != NULL, "surfaceless");
    tc_check(eglQueryString(d, 0x1234) == NULL, "eglQueryString(bad name)");
    tc_check_egl_error(EGL_BAD_PARAMETER);

    /* eglGetConfigs. */
    tc_check(!eglGetConfigs(d, NULL, 0, NULL), "eglGetConfigs(num_config NULL)");
    tc_check_egl_error(EGL_BAD_PARAMETER);
    EGLint total = 0;
    tc_check(eglGetConfigs(d, NULL, 0, &total) && total > 0, "eglGetConfigs: %d configs", total);
    tc_impl_value("config count", "%d", total);
    EGLConfig two[2];
    tc_check(eglGetConfigs(d, two, 1, &n) && n == 1, "eglGetConfigs returns at most config_size");

    /* eglGetConfigAttrib errors. */
    EGLint v;
    tc_check(!eglGetConfigAttrib(d, two[0], 0x1234, &v), "bad attribute");
    tc_check_egl_error(EGL_BAD_ATTRIBUTE);
    tc_check(!eglGetConfigAttrib(d, (EGLConfig)&v, EGL_RED_SIZE, &v), "bad config");
    tc_check_egl_error(EGL_BAD_CONFIG);

    /* eglChooseConfig: matching and sorting. */
    const EGLint rgba8_depth[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                  EGL_DEPTH_SIZE, 16, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                  EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT, EGL_NONE};
    tc_check(check_choose(d, rgba8_depth, "rgba8 depth16") > 0, "an RGBA8888 config with depth");
    const EGLint rgb565[] = {EGL_RED_SIZE, 5, EGL_GREEN_SIZE, 6, EGL_BLUE_SIZE, 5, EGL_SURFACE_TYPE,
                             EGL_PBUFFER_BIT, EGL_NONE};
    const EGLint n565 = check_choose(d, rgb565, "rgb565");
    tc_check(n565 > 0, "an RGB565-or-better config");
    const EGLint stencil[] = {EGL_STENCIL_SIZE, 8, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    tc_impl_value("stencil configs", "%d", check_choose(d, stencil, "stencil 8"));
    const EGLint none[] = {EGL_NONE};
    /* The defaults ask for EGL_WINDOW_BIT: a display without a window
     * system may have no such config. */
    tc_impl_value("configs matching the defaults", "%d", check_choose(d, none, "defaults"));
    const EGLint pbuffer_only[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    tc_check(check_choose(d, pbuffer_only, "pbuffer") > 0, "pbuffer configs");
    const EGLint dont_care[] = {EGL_RED_SIZE, EGL_DONT_CARE, EGL_DEPTH_SIZE, EGL_DONT_CARE,
                                EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    tc_check(check_choose(d, dont_care, "dont care") > 0, "EGL_DONT_CARE matches");
    EGLConfig c;
    tc_check(eglChooseConfig(d, NULL, &c, 1, &n), "a null attribute list (the defaults)");

    /* An RGB565 request is answered with the smallest buffer among the
     * configs with the most requested color bits: 5/6/5 is last only if the
     * 8-bit configs come first, as the rule says (more color bits first). */
    EGLConfig best;
    tc_check(eglChooseConfig(d, rgb565, &best, 1, &n) && n == 1, "rgb565 best");
    tc_impl_value("rgb565 best red size", "%d", attrib(d, best, EGL_RED_SIZE));

    /* EGL_CONFIG_ID selects that config, whatever else is asked. */
    const EGLint id = attrib(d, best, EGL_CONFIG_ID);
    const EGLint by_id[] = {EGL_CONFIG_ID, id, EGL_RED_SIZE, 100, EGL_NONE};
    tc_check(eglChooseConfig(d, by_id, &c, 1, &n) && n == 1 && c == best, "EGL_CONFIG_ID");
    /* Nothing has 100-bit red. */
    const EGLint impossible[] = {EGL_RED_SIZE, 100, EGL_NONE};
    tc_check(eglChooseConfig(d, impossible, &c, 1, &n) && n == 0, "no match");
    tc_value("impossible matches", "%d", n);

    const EGLint unknown[] = {0x1234, 1, EGL_NONE};
    tc_check(!eglChooseConfig(d, unknown, &c, 1, &n), "an unknown attribute");
    tc_check_egl_error(EGL_BAD_ATTRIBUTE);
    tc_check(!eglChooseConfig(d, none, &c, 1, NULL), "num_config NULL");
    tc_check_egl_error(EGL_BAD_PARAMETER);

    /* What every OpenGL ES 1.1 config of both says. */
    EGLConfig all[MAX_CONFIGS];
    tc_check(eglGetConfigs(d, all, MAX_CONFIGS, &n), "all configs");
    for (EGLint i = 0; i < n; ++i) {
        if (!(attrib(d, all[i], EGL_RENDERABLE_TYPE) & EGL_OPENGL_ES_BIT)) continue;
        const EGLint bits = attrib(d, all[i], EGL_RED_SIZE) + attrib(d, all[i], EGL_GREEN_SIZE) +
                            attrib(d, all[i], EGL_BLUE_SIZE) + attrib(d, all[i], EGL_ALPHA_SIZE);
        tc_check(attrib(d, all[i], EGL_BUFFER_SIZE) >= bits, "buffer size of config %d", i);
        tc_check(attrib(d, all[i], EGL_COLOR_BUFFER_TYPE) == EGL_RGB_BUFFER, "RGB buffer");
        tc_check(attrib(d, all[i], EGL_LEVEL) == 0, "level 0");
    }

    tc_check(eglTerminate(d), "eglTerminate");
    tc_check(!eglGetConfigs(d, NULL, 0, &n), "eglGetConfigs after eglTerminate");
    tc_check_egl_error(EGL_NOT_INITIALIZED);
    tc_check(!eglTerminate(EGL_NO_DISPLAY), "eglTerminate(EGL_NO_DISPLAY)");
    tc_check_egl_error(EGL_BAD_DISPLAY);
    return tc_end();
}
