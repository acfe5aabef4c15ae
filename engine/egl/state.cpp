#include "state.h"

#include <vector>

namespace tessera::egl {
namespace {

struct Registry {
    std::mutex lock;
    std::vector<std::unique_ptr<Display>> displays;
};

// Leaked on purpose: contexts still alive at exit would otherwise be
// destroyed during static destruction, after the thread pools they run on.
Registry& registry() {
    static Registry* r = new Registry;
    return *r;
}

}  // namespace

std::mutex& egl_lock() { return registry().lock; }

ThreadState& thread_state() {
    thread_local ThreadState state;
    return state;
}

ThreadState::~ThreadState() {
    if (!context) return;
    std::lock_guard lock(egl_lock());
    release_current(*this);
}

Display* display_for(void* native) {
    for (const auto& d : registry().displays) {
        if (d->native_display() == native) return d.get();
    }
    registry().displays.push_back(std::make_unique<Display>(native));
    return registry().displays.back().get();
}

Display* find_display(EGLDisplay handle) {
    for (const auto& d : registry().displays) {
        if (d.get() == handle) return d.get();
    }
    return nullptr;
}

void release_current(ThreadState& thread) {
    if (!thread.context) return;
    Context& c = *thread.context;
    // eglMakeCurrent flushes the context it releases; its frames go on
    // drawing into its surfaces, which it keeps alive.
    gles1::finish(c.gl);
    gles1::make_current(nullptr);
    c.current_thread = {};
    if (c.draw) c.draw->bound = nullptr;
    if (c.read) c.read->bound = nullptr;
    thread.context.reset();
}

}  // namespace tessera::egl
