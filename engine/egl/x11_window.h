// Window surfaces on X11: the rendered frame is copied into the window with
// XPutImage at each eglSwapBuffers. Xlib types stay inside x11_window.cpp;
// without libX11 at build time (TESSERA_EGL_X11 off) every call fails.
#pragma once

#include <cstdint>
#include <memory>

namespace tessera {
class Framebuffer;
}

namespace tessera::egl {

// An Xlib connection: the program's own (eglGetDisplay(Display*)) or one
// opened on $DISPLAY for EGL_DEFAULT_DISPLAY.
class X11Connection {
public:
    // Borrows `native_display` (a Display*), or opens $DISPLAY when null;
    // returns null when there is no X server (or no X11 support).
    static std::unique_ptr<X11Connection> open(void* native_display);
    ~X11Connection();
    X11Connection(const X11Connection&) = delete;
    X11Connection& operator=(const X11Connection&) = delete;

    // The 24-bit TrueColor visual of the default screen that windows of
    // tessera's configs use (0 if there is none).
    int visual_id() const { return visual_id_; }
    static int visual_type();  // TrueColor

    // The window's size; false when `window` is not a window of this display.
    bool window_size(std::uintptr_t window, int& width, int& height) const;
    // Copies `framebuffer` (RGBA8, bottom row first) into the drawable
    // (window or pixmap) at its top left corner.
    bool put_image(std::uintptr_t drawable, const Framebuffer& framebuffer);

private:
    X11Connection() = default;
    void* display_ = nullptr;  // Display*
    bool owned_ = false;
    int visual_id_ = 0;
    void* visual_ = nullptr;  // Visual* of visual_id_
};

}  // namespace tessera::egl
