/// @file
/// tessera/gles1.h: tessera's native C++ API of its OpenGL ES 1.1 context.
///
/// Existing fixed-function code moves onto tessera by changing its context
/// creation: create a context on a Device and a Framebuffer, make it current
/// on the thread, and the usual gl* calls (the Khronos <GLES/gl.h> and
/// <GLES/glext.h>, included here) record draws into frames that the device
/// renders. C programs include <GLES/gl.h> (and <EGL/egl.h>) only and link
/// libGLESv1_CM; this header adds the C++ context API on top.
/// Semantics are OpenGL ES 1.1's, including the error model: an invalid call
/// sets the context's error flag (first error wins until glGetError reads
/// it) and has no other effect. No C++ exception leaves a gl* function: a
/// call that runs out of memory (a std::bad_alloc, also while a frame it
/// waits for is drawn) sets GL_OUT_OF_MEMORY, as GL specifies, and any other
/// internal failure GL_INVALID_OPERATION; the context stays usable.
///
/// What is implemented, and the gaps, are listed in README.md (the GL ES
/// table); glGetString(GL_EXTENSIONS) lists the extensions that work.
/// Implementation-dependent values: GL_MAX_TEXTURE_UNITS 1 (the engine
/// samples one unit), point sizes and line widths 1 to 64 pixels (larger are
/// clamped), GL_MAX_TEXTURE_SIZE 16384, 8 lights, 6 clip planes, modelview
/// stack 32, projection and texture stacks 4.
///
/// Threads: a context is current on at most one thread; each thread has its
/// own current context (the one piece of thread-local state in tessera, as
/// GL's model requires). Frames are submitted to the device at glClear after
/// draws, glFlush and glFinish; glFinish waits for them.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GLES/gl.h>
#include <GLES/glext.h>

/// tessera accepts desktop OpenGL's local viewer in glLightModel[fx][v] (not
/// in GL ES 1.1; its value is desktop GL's).
#ifndef GL_LIGHT_MODEL_LOCAL_VIEWER
#define GL_LIGHT_MODEL_LOCAL_VIEWER 0x0B51
#endif

#include <tessera/device.h>
#include <tessera/export.h>
#include <tessera/framebuffer.h>

namespace tessera::gles1 {

/// A GL ES 1.1 context drawing into a target framebuffer through `device`;
/// both must outlive it (or, for the target, its next set_target).
/// Destroying a context finishes its frames.
class Context;

TESSERA_API Context* create_context(Device& device, Framebuffer& target);
/// `target` null: no default framebuffer (EGL's surfaceless context; draws
/// and clears without a target do nothing). `share` non-null: texture and
/// buffer object names are shared with it (and with every context sharing
/// with it); it must be a context on the same device.
TESSERA_API Context* create_context(Device& device, Framebuffer* target, Context* share);
TESSERA_API void destroy_context(Context* context);
/// Makes `context` current on the calling thread (null: none).
TESSERA_API void make_current(Context* context);
TESSERA_API Context* current_context();
/// Finishes the context's frames, then makes it draw into `target` (null:
/// none). The first time a context gets a target, its viewport and scissor
/// box are set to the target's size (the GL/EGL rule).
TESSERA_API void set_target(Context* context, Framebuffer* target);
/// glFinish on `context` (eglSwapBuffers, eglWaitGL), current or not.
TESSERA_API void finish(Context* context);

}  // namespace tessera::gles1
