#include "objects.h"

namespace tessera::egl {

Context::~Context() {
    // The GL context first: it finishes its frames, which draw into the
    // surfaces and run on the device.
    if (gl) gles1::destroy_context(gl);
}

void Display::initialize() {
    if (initialized_) return;
    initialized_ = true;
    // Configs are made once: their handles stay valid across
    // eglTerminate/eglInitialize, as the display's own handle does.
    if (!configs_.empty()) return;
    EGLint visual_id = 0, visual_type = EGL_NONE;
    if (native_display_ != EGL_DEFAULT_DISPLAY) {
        if (X11Connection* x = x11()) {
            visual_id = x->visual_id();
            visual_type = X11Connection::visual_type();
        }
    }
    configs_ = make_configs(visual_id, visual_type);
}

void Display::terminate() {
    initialized_ = false;
    surfaces_.clear();
    contexts_.clear();
}

const Config* Display::find_config(EGLConfig handle) const {
    for (const Config& c : configs_) {
        if (static_cast<const void*>(&c) == handle) return &c;
    }
    return nullptr;
}

std::shared_ptr<Surface> Display::find_surface(EGLSurface handle) const {
    const auto it = surfaces_.find(handle);
    return it == surfaces_.end() ? nullptr : it->second;
}

std::shared_ptr<Context> Display::find_context(EGLContext handle) const {
    const auto it = contexts_.find(handle);
    return it == contexts_.end() ? nullptr : it->second;
}

EGLSurface Display::add_surface(std::shared_ptr<Surface> surface) {
    void* handle = surface.get();
    surfaces_.emplace(handle, std::move(surface));
    return handle;
}

EGLContext Display::add_context(std::shared_ptr<Context> context) {
    void* handle = context.get();
    contexts_.emplace(handle, std::move(context));
    return handle;
}

X11Connection* Display::x11() {
    if (!x11_tried_) {
        x11_tried_ = true;
        x11_ = X11Connection::open(native_display_ == EGL_DEFAULT_DISPLAY ? nullptr : native_display_);
    }
    return x11_.get();
}

}  // namespace tessera::egl
