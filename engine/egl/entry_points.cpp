// The EGL 1.4 entry points. Each takes the EGL lock, checks its arguments in
// the order of the specification's error list, sets the thread's error
// (EGL_SUCCESS when it succeeds) and never lets a C++ exception out.
#include "state.h"

#include <EGL/eglext.h>

#include <dlfcn.h>

#include <algorithm>
#include <cstring>
#include <exception>
#include <new>

using namespace tessera::egl;

namespace {

constexpr int kMaxSurfaceSize = 16384;

EGLBoolean fail(EGLint error) {
    thread_state().error = error;
    return EGL_FALSE;
}

template <class Result>
Result fail_with(EGLint error, Result result) {
    thread_state().error = error;
    return result;
}

EGLBoolean succeed() {
    thread_state().error = EGL_SUCCESS;
    return EGL_TRUE;
}

// Runs `body` under the EGL lock; an exception becomes EGL_BAD_ALLOC (the
// only failure left once arguments are checked: memory, threads).
template <class Result, class Body>
Result guarded(Result on_exception, Body&& body) noexcept {
    try {
        std::lock_guard lock(egl_lock());
        return body();
    } catch (...) {
        thread_state().error = EGL_BAD_ALLOC;
        return on_exception;
    }
}

// The display of `handle`, or null with EGL_BAD_DISPLAY / EGL_NOT_INITIALIZED set.
Display* checked_display(EGLDisplay handle, bool must_be_initialized = true) {
    Display* d = find_display(handle);
    if (!d) return fail_with<Display*>(EGL_BAD_DISPLAY, nullptr);
    if (must_be_initialized && !d->initialized()) return fail_with<Display*>(EGL_NOT_INITIALIZED, nullptr);
    return d;
}

EGLSurface new_surface(Display& display, const Config& config, Surface::Kind kind, int width, int height) {
    auto s = std::make_shared<Surface>();
    s->kind = kind;
    s->display = &display;
    s->config = &config;
    s->width = width;
    s->height = height;
    s->framebuffer = std::make_unique<tessera::Framebuffer>(std::max(width, 1), std::max(height, 1), config.depth > 0,
                                                            tessera::PixelFormat::RGBA8, config.stencil > 0);
    return display.add_surface(std::move(s));
}

bool surfaces_match(const Config& a, const Config& b) {
    return a.red == b.red && a.green == b.green && a.blue == b.blue && a.alpha == b.alpha && a.depth == b.depth &&
           a.stencil == b.stencil;
}

// A window resized since the last frame gets a framebuffer of its new size
// (EGL: the surface follows the window; the GL viewport does not).
void follow_window_size(Surface& s, Context* current) {
    X11Connection* x = s.display->x11();
    int w = 0, h = 0;
    if (!x || !x->window_size(s.window, w, h) || (w == s.width && h == s.height) || w < 1 || h < 1) return;
    auto fb = std::make_unique<tessera::Framebuffer>(std::min(w, kMaxSurfaceSize), std::min(h, kMaxSurfaceSize),
                                                     s.config->depth > 0, tessera::PixelFormat::RGBA8,
                                                     s.config->stencil > 0);
    if (current) tessera::gles1::set_target(current->gl, fb.get());
    s.framebuffer = std::move(fb);
    s.width = s.framebuffer->width();
    s.height = s.framebuffer->height();
}

void* symbol_of_library_defining(const void* function, const char* name) {
    Dl_info info{};
    if (!dladdr(function, &info) || !info.dli_fname) return nullptr;
    void* library = dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD);
    if (!library) return nullptr;
    void* symbol = dlsym(library, name);
    dlclose(library);  // RTLD_NOLOAD took a reference
    return symbol;
}

}  // namespace

extern "C" {

EGLAPI EGLint EGLAPIENTRY eglGetError(void) {
    ThreadState& t = thread_state();
    const EGLint e = t.error;
    t.error = EGL_SUCCESS;
    return e;
}

EGLAPI EGLDisplay EGLAPIENTRY eglGetDisplay(EGLNativeDisplayType display_id) {
    return guarded<EGLDisplay>(EGL_NO_DISPLAY, [&]() -> EGLDisplay {
        thread_state().error = EGL_SUCCESS;
        return display_for(reinterpret_cast<void*>(display_id));
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglInitialize(EGLDisplay dpy, EGLint* major, EGLint* minor) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy, false);
        if (!d) return EGL_FALSE;
        d->initialize();
        if (major) *major = 1;
        if (minor) *minor = 4;
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglTerminate(EGLDisplay dpy) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy, false);
        if (!d) return EGL_FALSE;
        d->terminate();
        return succeed();
    });
}

EGLAPI const char* EGLAPIENTRY eglQueryString(EGLDisplay dpy, EGLint name) {
    return guarded<const char*>(nullptr, [&]() -> const char* {
        if (!checked_display(dpy)) return nullptr;
        const char* value = nullptr;
        switch (name) {
        case EGL_VENDOR: value = "tessera"; break;
        case EGL_VERSION: value = "1.4 tessera " TESSERA_VERSION; break;
        case EGL_CLIENT_APIS: value = "OpenGL_ES"; break;
        case EGL_EXTENSIONS: value = "EGL_KHR_get_all_proc_addresses EGL_KHR_surfaceless_context"; break;
        default: return fail_with<const char*>(EGL_BAD_PARAMETER, nullptr);
        }
        succeed();
        return value;
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglGetConfigs(EGLDisplay dpy, EGLConfig* configs, EGLint config_size,
                                            EGLint* num_config) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        if (!num_config) return fail(EGL_BAD_PARAMETER);
        const auto& all = d->configs();
        EGLint n = static_cast<EGLint>(all.size());
        if (configs) {
            n = std::clamp<EGLint>(config_size, 0, n);
            for (EGLint i = 0; i < n; ++i) configs[i] = const_cast<Config*>(&all[static_cast<std::size_t>(i)]);
        }
        *num_config = n;
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglChooseConfig(EGLDisplay dpy, const EGLint* attrib_list, EGLConfig* configs,
                                              EGLint config_size, EGLint* num_config) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        if (!num_config) return fail(EGL_BAD_PARAMETER);
        std::vector<const Config*> matches;
        if (const EGLint e = choose_configs(d->configs(), attrib_list, matches); e != EGL_SUCCESS) return fail(e);
        EGLint n = static_cast<EGLint>(matches.size());
        if (configs) {
            n = std::clamp<EGLint>(config_size, 0, n);
            for (EGLint i = 0; i < n; ++i) configs[i] = const_cast<Config*>(matches[static_cast<std::size_t>(i)]);
        }
        *num_config = n;
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglGetConfigAttrib(EGLDisplay dpy, EGLConfig config, EGLint attribute,
                                                 EGLint* value) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        const Config* c = d->find_config(config);
        if (!c) return fail(EGL_BAD_CONFIG);
        EGLint v = 0;
        if (!config_attrib(*c, attribute, &v)) return fail(EGL_BAD_ATTRIBUTE);
        if (!value) return fail(EGL_BAD_PARAMETER);
        *value = v;
        return succeed();
    });
}

EGLAPI EGLSurface EGLAPIENTRY eglCreateWindowSurface(EGLDisplay dpy, EGLConfig config, EGLNativeWindowType win,
                                                     const EGLint* attrib_list) {
    return guarded<EGLSurface>(EGL_NO_SURFACE, [&]() -> EGLSurface {
        Display* d = checked_display(dpy);
        if (!d) return EGL_NO_SURFACE;
        const Config* c = d->find_config(config);
        if (!c) return fail_with(EGL_BAD_CONFIG, EGL_NO_SURFACE);
        for (const EGLint* a = attrib_list; a && a[0] != EGL_NONE; a += 2) {
            switch (a[0]) {
            case EGL_RENDER_BUFFER:
                if (a[1] != EGL_BACK_BUFFER && a[1] != EGL_SINGLE_BUFFER) return fail_with(EGL_BAD_ATTRIBUTE, EGL_NO_SURFACE);
                break;
            case EGL_VG_COLORSPACE:
            case EGL_VG_ALPHA_FORMAT: break;  // OpenVG's; no effect on GL ES
            default: return fail_with(EGL_BAD_ATTRIBUTE, EGL_NO_SURFACE);
            }
        }
        X11Connection* x = d->x11();
        int w = 0, h = 0;
        if (!x || !x->window_size(static_cast<std::uintptr_t>(win), w, h)) {
            return fail_with(EGL_BAD_NATIVE_WINDOW, EGL_NO_SURFACE);
        }
        w = std::clamp(w, 1, kMaxSurfaceSize);
        h = std::clamp(h, 1, kMaxSurfaceSize);
        EGLSurface handle = new_surface(*d, *c, Surface::Kind::Window, w, h);
        d->find_surface(handle)->window = static_cast<std::uintptr_t>(win);
        succeed();
        return handle;
    });
}

EGLAPI EGLSurface EGLAPIENTRY eglCreatePbufferSurface(EGLDisplay dpy, EGLConfig config, const EGLint* attrib_list) {
    return guarded<EGLSurface>(EGL_NO_SURFACE, [&]() -> EGLSurface {
        Display* d = checked_display(dpy);
        if (!d) return EGL_NO_SURFACE;
        const Config* c = d->find_config(config);
        if (!c) return fail_with(EGL_BAD_CONFIG, EGL_NO_SURFACE);
        EGLint width = 0, height = 0, texture_format = EGL_NO_TEXTURE, texture_target = EGL_NO_TEXTURE;
        bool largest = false;
        for (const EGLint* a = attrib_list; a && a[0] != EGL_NONE; a += 2) {
            switch (a[0]) {
            case EGL_WIDTH: width = a[1]; break;
            case EGL_HEIGHT: height = a[1]; break;
            case EGL_LARGEST_PBUFFER: largest = a[1] != EGL_FALSE; break;
            case EGL_TEXTURE_FORMAT: texture_format = a[1]; break;
            case EGL_TEXTURE_TARGET: texture_target = a[1]; break;
            case EGL_MIPMAP_TEXTURE:
            case EGL_VG_COLORSPACE:
            case EGL_VG_ALPHA_FORMAT: break;
            default: return fail_with(EGL_BAD_ATTRIBUTE, EGL_NO_SURFACE);
            }
        }
        if (width < 0 || height < 0) return fail_with(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
        // No config binds to textures (EGL_BIND_TO_TEXTURE_* false).
        if (texture_format != EGL_NO_TEXTURE || texture_target != EGL_NO_TEXTURE) {
            const bool known_format = texture_format == EGL_NO_TEXTURE || texture_format == EGL_TEXTURE_RGB ||
                                      texture_format == EGL_TEXTURE_RGBA;
            const bool known_target = texture_target == EGL_NO_TEXTURE || texture_target == EGL_TEXTURE_2D;
            return fail_with(known_format && known_target ? EGL_BAD_MATCH : EGL_BAD_ATTRIBUTE, EGL_NO_SURFACE);
        }
        if (width > kMaxSurfaceSize || height > kMaxSurfaceSize) {
            if (!largest) return fail_with(EGL_BAD_ALLOC, EGL_NO_SURFACE);
            width = std::min(width, kMaxSurfaceSize);
            height = std::min(height, kMaxSurfaceSize);
        }
        EGLSurface handle = new_surface(*d, *c, Surface::Kind::Pbuffer, width, height);
        d->find_surface(handle)->largest_pbuffer = largest;
        succeed();
        return handle;
    });
}

EGLAPI EGLSurface EGLAPIENTRY eglCreatePixmapSurface(EGLDisplay dpy, EGLConfig config, EGLNativePixmapType,
                                                     const EGLint*) {
    return guarded<EGLSurface>(EGL_NO_SURFACE, [&]() -> EGLSurface {
        Display* d = checked_display(dpy);
        if (!d) return EGL_NO_SURFACE;
        if (!d->find_config(config)) return fail_with(EGL_BAD_CONFIG, EGL_NO_SURFACE);
        return fail_with(EGL_BAD_MATCH, EGL_NO_SURFACE);  // no config has EGL_PIXMAP_BIT
    });
}

EGLAPI EGLSurface EGLAPIENTRY eglCreatePbufferFromClientBuffer(EGLDisplay dpy, EGLenum, EGLClientBuffer,
                                                               EGLConfig config, const EGLint*) {
    return guarded<EGLSurface>(EGL_NO_SURFACE, [&]() -> EGLSurface {
        Display* d = checked_display(dpy);
        if (!d) return EGL_NO_SURFACE;
        if (!d->find_config(config)) return fail_with(EGL_BAD_CONFIG, EGL_NO_SURFACE);
        // The one client buffer type of EGL 1.4 is an OpenVG image; there is no OpenVG.
        return fail_with(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglDestroySurface(EGLDisplay dpy, EGLSurface surface) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        if (!d->find_surface(surface)) return fail(EGL_BAD_SURFACE);
        d->remove_surface(surface);
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglQuerySurface(EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint* value) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        const std::shared_ptr<Surface> s = d->find_surface(surface);
        if (!s) return fail(EGL_BAD_SURFACE);
        EGLint v = 0;
        switch (attribute) {
        case EGL_CONFIG_ID: v = s->config->id; break;
        case EGL_WIDTH: v = s->width; break;
        case EGL_HEIGHT: v = s->height; break;
        case EGL_HORIZONTAL_RESOLUTION:
        case EGL_VERTICAL_RESOLUTION:
        case EGL_PIXEL_ASPECT_RATIO: v = EGL_UNKNOWN; break;
        case EGL_LARGEST_PBUFFER:
            if (s->kind != Surface::Kind::Pbuffer) return succeed();  // value left unchanged
            v = s->largest_pbuffer;
            break;
        case EGL_MIPMAP_TEXTURE: v = EGL_FALSE; break;
        case EGL_MIPMAP_LEVEL: v = s->mipmap_level; break;
        case EGL_MULTISAMPLE_RESOLVE: v = EGL_MULTISAMPLE_RESOLVE_DEFAULT; break;
        case EGL_RENDER_BUFFER: v = EGL_BACK_BUFFER; break;
        case EGL_SWAP_BEHAVIOR: v = s->swap_behavior; break;
        case EGL_TEXTURE_FORMAT:
        case EGL_TEXTURE_TARGET: v = EGL_NO_TEXTURE; break;
        case EGL_VG_ALPHA_FORMAT: v = EGL_VG_ALPHA_FORMAT_NONPRE; break;
        case EGL_VG_COLORSPACE: v = EGL_VG_COLORSPACE_sRGB; break;
        default: return fail(EGL_BAD_ATTRIBUTE);
        }
        if (!value) return fail(EGL_BAD_PARAMETER);
        *value = v;
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglSurfaceAttrib(EGLDisplay dpy, EGLSurface surface, EGLint attribute, EGLint value) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        const std::shared_ptr<Surface> s = d->find_surface(surface);
        if (!s) return fail(EGL_BAD_SURFACE);
        switch (attribute) {
        case EGL_MIPMAP_LEVEL: s->mipmap_level = value; break;
        case EGL_MULTISAMPLE_RESOLVE:
            if (value == EGL_MULTISAMPLE_RESOLVE_BOX) return fail(EGL_BAD_MATCH);  // no config has the box bit
            if (value != EGL_MULTISAMPLE_RESOLVE_DEFAULT) return fail(EGL_BAD_PARAMETER);
            break;
        case EGL_SWAP_BEHAVIOR:
            // Every config has EGL_SWAP_BEHAVIOR_PRESERVED_BIT: both are honoured
            // (tessera draws into one buffer, so "destroyed" also keeps the pixels).
            if (value != EGL_BUFFER_PRESERVED && value != EGL_BUFFER_DESTROYED) return fail(EGL_BAD_PARAMETER);
            s->swap_behavior = value;
            break;
        default: return fail(EGL_BAD_ATTRIBUTE);
        }
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglBindTexImage(EGLDisplay dpy, EGLSurface surface, EGLint buffer) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        if (!d->find_surface(surface)) return fail(EGL_BAD_SURFACE);
        if (buffer != EGL_BACK_BUFFER) return fail(EGL_BAD_PARAMETER);
        return fail(EGL_BAD_MATCH);  // every surface's EGL_TEXTURE_FORMAT is EGL_NO_TEXTURE
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglReleaseTexImage(EGLDisplay dpy, EGLSurface surface, EGLint buffer) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        if (!d->find_surface(surface)) return fail(EGL_BAD_SURFACE);
        if (buffer != EGL_BACK_BUFFER) return fail(EGL_BAD_PARAMETER);
        return fail(EGL_BAD_MATCH);
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglBindAPI(EGLenum api) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        if (api != EGL_OPENGL_ES_API) return fail(EGL_BAD_PARAMETER);  // OpenGL and OpenVG are not offered
        thread_state().api = api;
        return succeed();
    });
}

EGLAPI EGLenum EGLAPIENTRY eglQueryAPI(void) { return thread_state().api; }

EGLAPI EGLBoolean EGLAPIENTRY eglWaitClient(void) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        ThreadState& t = thread_state();
        if (t.context) tessera::gles1::finish(t.context->gl);
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglWaitGL(void) { return eglWaitClient(); }

EGLAPI EGLBoolean EGLAPIENTRY eglWaitNative(EGLint engine) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        // Nothing native draws into tessera's surfaces.
        if (engine != EGL_CORE_NATIVE_ENGINE) return fail(EGL_BAD_PARAMETER);
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglReleaseThread(void) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        ThreadState& t = thread_state();
        release_current(t);
        t.api = EGL_OPENGL_ES_API;
        return succeed();
    });
}

EGLAPI EGLContext EGLAPIENTRY eglCreateContext(EGLDisplay dpy, EGLConfig config, EGLContext share_context,
                                               const EGLint* attrib_list) {
    return guarded<EGLContext>(EGL_NO_CONTEXT, [&]() -> EGLContext {
        Display* d = checked_display(dpy);
        if (!d) return EGL_NO_CONTEXT;
        const Config* c = d->find_config(config);
        if (!c) return fail_with(EGL_BAD_CONFIG, EGL_NO_CONTEXT);
        if (thread_state().api != EGL_OPENGL_ES_API) return fail_with(EGL_BAD_MATCH, EGL_NO_CONTEXT);
        std::shared_ptr<Context> share;
        if (share_context != EGL_NO_CONTEXT) {
            share = d->find_context(share_context);
            if (!share) return fail_with(EGL_BAD_CONTEXT, EGL_NO_CONTEXT);
        }
        for (const EGLint* a = attrib_list; a && a[0] != EGL_NONE; a += 2) {
            if (a[0] != EGL_CONTEXT_CLIENT_VERSION) return fail_with(EGL_BAD_ATTRIBUTE, EGL_NO_CONTEXT);
            // Version 1 is OpenGL ES 1.x; no config is EGL_OPENGL_ES2_BIT.
            if (a[1] != 1) return fail_with(a[1] == 2 || a[1] == 3 ? EGL_BAD_CONFIG : EGL_BAD_MATCH, EGL_NO_CONTEXT);
        }
        auto context = std::make_shared<Context>();
        context->display = d;
        context->config = c;
        context->device = share ? share->device : std::make_shared<tessera::Device>();
        context->gl = tessera::gles1::create_context(*context->device, nullptr, share ? share->gl : nullptr);
        if (!context->gl) return fail_with(EGL_BAD_ALLOC, EGL_NO_CONTEXT);
        succeed();
        return d->add_context(std::move(context));
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglDestroyContext(EGLDisplay dpy, EGLContext ctx) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        if (!d->find_context(ctx)) return fail(EGL_BAD_CONTEXT);
        d->remove_context(ctx);
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglMakeCurrent(EGLDisplay dpy, EGLSurface draw, EGLSurface read, EGLContext ctx) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        ThreadState& t = thread_state();
        const bool releasing = ctx == EGL_NO_CONTEXT;
        // Releasing works on a terminated display too (its objects may be
        // current only through this thread).
        Display* d = checked_display(dpy, !releasing);
        if (!d) return EGL_FALSE;
        if (releasing) {
            if (draw != EGL_NO_SURFACE || read != EGL_NO_SURFACE) return fail(EGL_BAD_MATCH);
            release_current(t);
            return succeed();
        }
        const std::shared_ptr<Context> c = d->find_context(ctx);
        if (!c) return fail(EGL_BAD_CONTEXT);
        if ((draw == EGL_NO_SURFACE) != (read == EGL_NO_SURFACE)) return fail(EGL_BAD_MATCH);
        std::shared_ptr<Surface> draw_surface, read_surface;
        if (draw != EGL_NO_SURFACE) {
            draw_surface = d->find_surface(draw);
            read_surface = d->find_surface(read);
            if (!draw_surface || !read_surface) return fail(EGL_BAD_SURFACE);
            if (!surfaces_match(*c->config, *draw_surface->config) || !surfaces_match(*c->config, *read_surface->config)) {
                return fail(EGL_BAD_MATCH);
            }
        }
        if (c->is_current() && c->current_thread != std::this_thread::get_id()) return fail(EGL_BAD_ACCESS);
        // A surface current with a context of another thread is busy (the
        // calling thread's own context is about to let it go).
        for (const std::shared_ptr<Surface>& s : {draw_surface, read_surface}) {
            if (s && s->bound && s->bound != t.context.get()) return fail(EGL_BAD_ACCESS);
        }

        if (t.context != c) release_current(t);
        if (c->draw) c->draw->bound = nullptr;
        if (c->read) c->read->bound = nullptr;
        if (c->draw != draw_surface) {
            tessera::gles1::set_target(c->gl, draw_surface ? draw_surface->framebuffer.get() : nullptr);
        }
        c->draw = draw_surface;
        c->read = read_surface;  // reads come from the draw surface (tessera/gles1.h)
        if (draw_surface) draw_surface->bound = c.get();
        if (read_surface) read_surface->bound = c.get();
        c->current_thread = std::this_thread::get_id();
        t.context = c;
        tessera::gles1::make_current(c->gl);
        return succeed();
    });
}

EGLAPI EGLContext EGLAPIENTRY eglGetCurrentContext(void) {
    ThreadState& t = thread_state();
    return t.context ? static_cast<EGLContext>(t.context.get()) : EGL_NO_CONTEXT;
}

EGLAPI EGLSurface EGLAPIENTRY eglGetCurrentSurface(EGLint readdraw) {
    ThreadState& t = thread_state();
    if (readdraw != EGL_READ && readdraw != EGL_DRAW) return fail_with(EGL_BAD_PARAMETER, EGL_NO_SURFACE);
    t.error = EGL_SUCCESS;
    if (!t.context) return EGL_NO_SURFACE;
    const std::shared_ptr<Surface>& s = readdraw == EGL_DRAW ? t.context->draw : t.context->read;
    return s ? static_cast<EGLSurface>(s.get()) : EGL_NO_SURFACE;
}

EGLAPI EGLDisplay EGLAPIENTRY eglGetCurrentDisplay(void) {
    ThreadState& t = thread_state();
    return t.context ? static_cast<EGLDisplay>(t.context->display) : EGL_NO_DISPLAY;
}

EGLAPI EGLBoolean EGLAPIENTRY eglQueryContext(EGLDisplay dpy, EGLContext ctx, EGLint attribute, EGLint* value) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        const std::shared_ptr<Context> c = d->find_context(ctx);
        if (!c) return fail(EGL_BAD_CONTEXT);
        EGLint v = 0;
        switch (attribute) {
        case EGL_CONFIG_ID: v = c->config->id; break;
        case EGL_CONTEXT_CLIENT_TYPE: v = EGL_OPENGL_ES_API; break;
        case EGL_CONTEXT_CLIENT_VERSION: v = 1; break;
        case EGL_RENDER_BUFFER: v = c->draw ? EGL_BACK_BUFFER : EGL_NONE; break;
        default: return fail(EGL_BAD_ATTRIBUTE);
        }
        if (!value) return fail(EGL_BAD_PARAMETER);
        *value = v;
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglSwapBuffers(EGLDisplay dpy, EGLSurface surface) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        const std::shared_ptr<Surface> s = d->find_surface(surface);
        if (!s) return fail(EGL_BAD_SURFACE);
        ThreadState& t = thread_state();
        if (!t.context) return fail(EGL_BAD_CONTEXT);
        if (t.context->draw != s) return fail(EGL_BAD_SURFACE);
        if (s->kind == Surface::Kind::Pbuffer) return succeed();  // no effect on a pbuffer
        tessera::gles1::finish(t.context->gl);
        if (!d->x11() || !d->x11()->put_image(s->window, *s->framebuffer)) return fail(EGL_BAD_NATIVE_WINDOW);
        follow_window_size(*s, t.context.get());
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglCopyBuffers(EGLDisplay dpy, EGLSurface surface, EGLNativePixmapType target) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        Display* d = checked_display(dpy);
        if (!d) return EGL_FALSE;
        const std::shared_ptr<Surface> s = d->find_surface(surface);
        if (!s) return fail(EGL_BAD_SURFACE);
        ThreadState& t = thread_state();
        if (t.context && t.context->draw == s) tessera::gles1::finish(t.context->gl);
        if (!d->x11() || !d->x11()->put_image(static_cast<std::uintptr_t>(target), *s->framebuffer)) {
            return fail(EGL_BAD_NATIVE_PIXMAP);
        }
        return succeed();
    });
}

EGLAPI EGLBoolean EGLAPIENTRY eglSwapInterval(EGLDisplay dpy, EGLint interval) {
    return guarded<EGLBoolean>(EGL_FALSE, [&]() -> EGLBoolean {
        if (!checked_display(dpy)) return EGL_FALSE;
        ThreadState& t = thread_state();
        if (!t.context) return fail(EGL_BAD_CONTEXT);
        if (!t.context->draw) return fail(EGL_BAD_SURFACE);
        // Stored, clamped to [EGL_MIN_SWAP_INTERVAL, EGL_MAX_SWAP_INTERVAL];
        // frames are shown as soon as they are done (no vertical sync).
        t.context->draw->swap_interval = std::clamp(interval, 0, 1);
        return succeed();
    });
}

// Every egl* and gl* function, core or extension (EGL_KHR_get_all_proc_addresses).
EGLAPI __eglMustCastToProperFunctionPointerType EGLAPIENTRY eglGetProcAddress(const char* procname) {
    if (!procname) return nullptr;
    const void* library_function = nullptr;
    if (std::strncmp(procname, "egl", 3) == 0) {
        library_function = reinterpret_cast<const void*>(&eglGetProcAddress);
    } else if (std::strncmp(procname, "gl", 2) == 0) {
        library_function = reinterpret_cast<const void*>(&glGetError);
    } else {
        return nullptr;
    }
    return reinterpret_cast<__eglMustCastToProperFunctionPointerType>(
        symbol_of_library_defining(library_function, procname));
}

}  // extern "C"
