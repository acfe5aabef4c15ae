// EGL's process-wide and per-thread state. EGL itself is global by design
// (eglGetDisplay returns one handle per native display; the current context
// and the error are per thread), so this library keeps it, the engine
// never does: one lock over every EGL object, a display registry, and each
// thread's error, bound API and current context.
#pragma once

#include "objects.h"

#include <EGL/egl.h>

#include <memory>
#include <mutex>

namespace tessera::egl {

struct ThreadState {
    EGLint error = EGL_SUCCESS;
    EGLenum api = EGL_OPENGL_ES_API;
    std::shared_ptr<Context> context;  // current on this thread
    ~ThreadState();                    // a thread that ends releases its context
};

std::mutex& egl_lock();
ThreadState& thread_state();
// The display of `native` (one per native display, never freed: EGLDisplay
// handles stay valid for the life of the process).
Display* display_for(void* native);
// Null unless `handle` is a display returned by display_for.
Display* find_display(EGLDisplay handle);

// Releases the calling thread's current context (caller holds the lock).
void release_current(ThreadState& thread);

}  // namespace tessera::egl
