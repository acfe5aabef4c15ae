#include "x11_window.h"

#include <tessera/framebuffer.h>

#ifdef TESSERA_EGL_X11
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <bit>
#include <cstdlib>
#include <vector>
#endif

namespace tessera::egl {

#ifdef TESSERA_EGL_X11

namespace {

::Display* xdisplay(void* d) { return static_cast<::Display*>(d); }

// Where a channel's 8 bits go in a pixel of `mask` (TrueColor masks are
// contiguous; a mask wider than 8 bits takes the top bits).
struct Channel {
    int shift = 0;
    int bits = 0;
    explicit Channel(unsigned long mask) : shift(std::countr_zero(mask)), bits(std::popcount(mask)) {}
    unsigned long place(std::uint8_t v) const {
        const unsigned long value = bits >= 8 ? static_cast<unsigned long>(v) << (bits - 8) : v >> (8 - bits);
        return value << shift;
    }
};

// Runs `request` with X protocol errors caught (Xlib's default handler
// exits the program, e.g. on the XID of a window that does not exist);
// false if the request raised one.
bool x_failed;  // only read and written while the EGL lock is held
template <class Request>
bool without_x_errors(::Display* d, Request&& request) {
    XSync(d, False);
    x_failed = false;
    auto* previous = XSetErrorHandler([](::Display*, XErrorEvent*) -> int {
        x_failed = true;
        return 0;
    });
    const bool ok = request();
    XSync(d, False);
    XSetErrorHandler(previous);
    return ok && !x_failed;
}

}  // namespace

std::unique_ptr<X11Connection> X11Connection::open(void* native_display) {
    ::Display* d = xdisplay(native_display);
    bool owned = false;
    if (!d) {
        if (!std::getenv("DISPLAY")) return nullptr;
        d = XOpenDisplay(nullptr);
        if (!d) return nullptr;
        owned = true;
    }
    std::unique_ptr<X11Connection> c(new X11Connection());
    c->display_ = d;
    c->owned_ = owned;
    XVisualInfo info;
    if (XMatchVisualInfo(d, DefaultScreen(d), 24, TrueColor, &info)) {
        c->visual_id_ = static_cast<int>(info.visualid);
        c->visual_ = info.visual;
    }
    return c;
}

X11Connection::~X11Connection() {
    if (owned_) XCloseDisplay(xdisplay(display_));
}

int X11Connection::visual_type() { return TrueColor; }

bool X11Connection::window_size(std::uintptr_t window, int& width, int& height) const {
    XWindowAttributes attributes{};
    if (!without_x_errors(xdisplay(display_), [&] {
            return XGetWindowAttributes(xdisplay(display_), static_cast<Window>(window), &attributes) != 0;
        })) {
        return false;
    }
    width = attributes.width;
    height = attributes.height;
    return true;
}

bool X11Connection::put_image(std::uintptr_t drawable, const Framebuffer& fb) {
    ::Display* d = xdisplay(display_);
    Window root;
    int x, y;
    unsigned int w, h, border, depth;
    if (!visual_) return false;
    if (!without_x_errors(d, [&] {
            return XGetGeometry(d, static_cast<Drawable>(drawable), &root, &x, &y, &w, &h, &border, &depth) != 0;
        })) {
        return false;
    }
    if (depth != 24) return false;  // the configs' TrueColor visual
    Visual* visual = static_cast<Visual*>(visual_);

    const int width = fb.width(), height = fb.height();
    XImage* image = XCreateImage(d, visual, depth, ZPixmap, 0, nullptr, static_cast<unsigned>(width),
                                 static_cast<unsigned>(height), 32, 0);
    if (!image) return false;
    std::vector<char> pixels(static_cast<std::size_t>(image->bytes_per_line) * static_cast<std::size_t>(height));
    image->data = pixels.data();
    const Channel red(visual->red_mask), green(visual->green_mask), blue(visual->blue_mask);
    for (int row = 0; row < height; ++row) {
        const std::uint8_t* src = fb.color_row(height - 1 - row);  // X rows go top down
        for (int col = 0; col < width; ++col, src += 4) {
            XPutPixel(image, col, row, red.place(src[0]) | green.place(src[1]) | blue.place(src[2]));
        }
    }
    GC gc = XCreateGC(d, static_cast<Drawable>(drawable), 0, nullptr);
    XPutImage(d, static_cast<Drawable>(drawable), gc, image, 0, 0, 0, 0, static_cast<unsigned>(width),
              static_cast<unsigned>(height));
    XFreeGC(d, gc);
    image->data = nullptr;  // ours, not Xlib's to free
    XDestroyImage(image);
    XSync(d, False);
    return true;
}

#else  // no libX11 at build time

std::unique_ptr<X11Connection> X11Connection::open(void*) { return nullptr; }
X11Connection::~X11Connection() = default;
int X11Connection::visual_type() { return 0; }
bool X11Connection::window_size(std::uintptr_t, int&, int&) const { return false; }
bool X11Connection::put_image(std::uintptr_t, const Framebuffer&) { return false; }

#endif

}  // namespace tessera::egl
