// The objects behind EGL's handles: displays, surfaces and contexts. A
// handle is the object's address, checked against its display's sets before
// use (a stale or foreign handle is an EGL error, never a dereference).
// Surfaces and contexts are shared_ptr-owned: eglDestroy* and eglTerminate
// drop the display's reference, a thread that has them current keeps them
// alive until it releases them (EGL 1.4 section 3.2, "marked for deletion").
#pragma once

#include "config.h"
#include "x11_window.h"

#include <tessera/device.h>
#include <tessera/framebuffer.h>
#include <tessera/gles1.h>

#include <EGL/egl.h>

#include <cstdint>
#include <map>
#include <memory>
#include <thread>
#include <vector>

namespace tessera::egl {

class Display;
struct Context;

struct Surface {
    enum class Kind { Pbuffer, Window };
    Kind kind = Kind::Pbuffer;
    Display* display = nullptr;
    const Config* config = nullptr;
    int width = 0, height = 0;              // as reported (a pbuffer may be 0 x 0)
    std::unique_ptr<Framebuffer> framebuffer;  // at least 1 x 1
    std::uintptr_t window = 0;              // Kind::Window: the X window
    bool largest_pbuffer = false;
    EGLint swap_behavior = EGL_BUFFER_PRESERVED;
    EGLint swap_interval = 1;
    EGLint mipmap_level = 0;
    Context* bound = nullptr;  // the context current (on some thread) with this surface
};

struct Context {
    Display* display = nullptr;
    const Config* config = nullptr;
    // One device per share group (tessera::gles1 shares names only between
    // contexts of one device). Contexts of a group current on two threads
    // submit to it concurrently: Device::submit and finish queue under the
    // device's lock.
    std::shared_ptr<Device> device;
    gles1::Context* gl = nullptr;
    std::shared_ptr<Surface> draw, read;
    std::thread::id current_thread{};  // default: current on no thread
    bool is_current() const { return current_thread != std::thread::id{}; }
    ~Context();
};

class Display {
public:
    explicit Display(void* native_display) : native_display_(native_display) {}

    void* native_display() const { return native_display_; }
    bool initialized() const { return initialized_; }
    void initialize();  // idempotent
    // Drops the display's references: objects current on a thread live on
    // until released there.
    void terminate();

    const std::vector<Config>& configs() const { return configs_; }
    const Config* find_config(EGLConfig handle) const;
    std::shared_ptr<Surface> find_surface(EGLSurface handle) const;
    std::shared_ptr<Context> find_context(EGLContext handle) const;

    EGLSurface add_surface(std::shared_ptr<Surface> surface);
    EGLContext add_context(std::shared_ptr<Context> context);
    void remove_surface(EGLSurface handle) { surfaces_.erase(handle); }
    void remove_context(EGLContext handle) { contexts_.erase(handle); }

    // The X connection for window surfaces, opened on first use; null when
    // there is no X server.
    X11Connection* x11();

private:
    void* native_display_;
    bool initialized_ = false;
    std::vector<Config> configs_;
    std::map<void*, std::shared_ptr<Surface>> surfaces_;
    std::map<void*, std::shared_ptr<Context>> contexts_;
    std::unique_ptr<X11Connection> x11_;
    bool x11_tried_ = false;
};

}  // namespace tessera::egl
