// libFuzzer target: arbitrary bytes as a sequence of EGL calls (and a few GL
// calls on whatever is current) with arguments taken from the bytes:
// handles from the ones created so far, EGL_NO_*, or arbitrary values;
// attribute lists of known and arbitrary attributes. Any EGL error is a
// correct answer; a crash, a sanitizer report, a hang or an exception is a
// bug. Every input ends by releasing the thread and terminating the display.
#include <EGL/egl.h>
#include <GLES/gl.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace {

class Bytes {
public:
    Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    bool empty() const { return pos_ >= size_; }
    std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
    EGLint value() {
        std::uint32_t v = 0;
        for (int i = 0; i < 4; ++i) v = (v << 8) | byte();
        return static_cast<EGLint>(v);
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

constexpr std::array kAttributes{
    EGL_BUFFER_SIZE, EGL_RED_SIZE, EGL_GREEN_SIZE, EGL_BLUE_SIZE, EGL_ALPHA_SIZE, EGL_DEPTH_SIZE,
    EGL_STENCIL_SIZE, EGL_CONFIG_ID, EGL_SURFACE_TYPE, EGL_RENDERABLE_TYPE, EGL_LEVEL, EGL_CONFIG_CAVEAT,
    EGL_MATCH_NATIVE_PIXMAP, EGL_WIDTH, EGL_HEIGHT, EGL_LARGEST_PBUFFER, EGL_TEXTURE_FORMAT,
    EGL_TEXTURE_TARGET, EGL_MIPMAP_TEXTURE, EGL_CONTEXT_CLIENT_VERSION, EGL_SWAP_BEHAVIOR,
    EGL_MULTISAMPLE_RESOLVE, EGL_MIPMAP_LEVEL, EGL_RENDER_BUFFER, EGL_TRANSPARENT_TYPE, EGL_NATIVE_VISUAL_ID};

// A value for an attribute: small sizes mostly, sometimes an arbitrary one
// (pbuffer sizes stay small unless arbitrary: over 16384 is EGL_BAD_ALLOC).
EGLint attribute_value(Bytes& in) {
    const std::uint8_t kind = in.byte();
    if (kind < 160) return kind % 70;
    if (kind < 200) return EGL_DONT_CARE;
    if (kind < 230) return 0x3000 + in.byte();  // the EGL enum range
    return in.value();
}

std::vector<EGLint> attribute_list(Bytes& in) {
    std::vector<EGLint> list;
    const int pairs = in.byte() % 6;
    for (int i = 0; i < pairs; ++i) {
        const std::uint8_t a = in.byte();
        list.push_back(a < 240 ? kAttributes[a % kAttributes.size()] : in.value());
        list.push_back(attribute_value(in));
    }
    list.push_back(EGL_NONE);
    return list;
}

template <class Handle>
Handle pick(Bytes& in, const std::vector<Handle>& made, Handle none) {
    const std::uint8_t b = in.byte();
    if (b < 16) return none;
    if (b < 24) return reinterpret_cast<Handle>(static_cast<std::uintptr_t>(in.value()) | 0x1000);  // never created
    return made.empty() ? none : made[b % made.size()];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Bytes in(data, size);
    const EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    std::vector<EGLConfig> configs;
    std::vector<EGLSurface> surfaces;
    std::vector<EGLContext> contexts;
    int contexts_made = 0;  // each context has its own worker threads: a few per input
    for (int step = 0; step < 64 && !in.empty(); ++step) {
        EGLint v = 0;
        switch (in.byte() % 20) {
        case 0: eglInitialize(in.byte() < 16 ? EGL_NO_DISPLAY : display, &v, &v); break;
        case 1: eglTerminate(display); break;
        case 2: {
            const std::vector<EGLint> list = attribute_list(in);
            std::array<EGLConfig, 8> found{};
            EGLint n = 0;
            if (eglChooseConfig(display, list.data(), found.data(), static_cast<EGLint>(in.byte() % 9), &n)) {
                configs.insert(configs.end(), found.begin(), found.begin() + n);
            }
            break;
        }
        case 3: {
            const std::vector<EGLint> list = attribute_list(in);
            const EGLSurface s = eglCreatePbufferSurface(display, pick(in, configs, EGLConfig{}), list.data());
            if (s != EGL_NO_SURFACE) surfaces.push_back(s);
            break;
        }
        case 4: {
            if (contexts_made >= 3) break;
            const std::vector<EGLint> list = attribute_list(in);
            const EGLContext c = eglCreateContext(display, pick(in, configs, EGLConfig{}),
                                                  pick(in, contexts, EGL_NO_CONTEXT), list.data());
            if (c != EGL_NO_CONTEXT) {
                contexts.push_back(c);
                ++contexts_made;
            }
            break;
        }
        case 5: {
            const EGLSurface draw = pick(in, surfaces, EGL_NO_SURFACE);
            const EGLSurface read = in.byte() < 200 ? draw : pick(in, surfaces, EGL_NO_SURFACE);
            eglMakeCurrent(display, draw, read, pick(in, contexts, EGL_NO_CONTEXT));
            break;
        }
        case 6: eglDestroySurface(display, pick(in, surfaces, EGL_NO_SURFACE)); break;
        case 7: eglDestroyContext(display, pick(in, contexts, EGL_NO_CONTEXT)); break;
        case 8: eglQuerySurface(display, pick(in, surfaces, EGL_NO_SURFACE), attribute_list(in)[0], &v); break;
        case 9: eglQueryContext(display, pick(in, contexts, EGL_NO_CONTEXT), attribute_list(in)[0], &v); break;
        case 10: eglSwapBuffers(display, pick(in, surfaces, EGL_NO_SURFACE)); break;
        case 11: eglGetConfigAttrib(display, pick(in, configs, EGLConfig{}), attribute_list(in)[0], &v); break;
        case 12:
            glClearColor(in.byte() / 255.0f, in.byte() / 255.0f, in.byte() / 255.0f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            break;
        case 13: eglReleaseThread(); break;
        case 14: eglQueryString(display, 0x3050 + in.byte() % 8); break;
        case 15:
            eglSurfaceAttrib(display, pick(in, surfaces, EGL_NO_SURFACE), attribute_list(in)[0], attribute_value(in));
            break;
        case 16: eglSwapInterval(display, attribute_value(in)); break;
        case 17: eglBindAPI(static_cast<EGLenum>(0x30A0 + in.byte() % 4)); break;
        case 18: eglWaitGL(); break;
        case 19: {
            EGLint n = 0;
            std::array<EGLConfig, 4> all{};
            if (eglGetConfigs(display, all.data(), static_cast<EGLint>(in.byte() % 5), &n)) {
                configs.insert(configs.end(), all.begin(), all.begin() + n);
            }
            break;
        }
        }
        eglGetError();
    }
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglReleaseThread();
    eglTerminate(display);
    return 0;
}
