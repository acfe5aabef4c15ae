/// @file
/// tessera: a tile-based, SIMD, multithreaded software rasterizer of the
/// OpenGL ES 1.1 fixed-function pipeline. Include this for the whole API.
#pragma once

#include <tessera/device.h>
#include <tessera/error.h>
#include <tessera/framebuffer.h>
#include <tessera/mesh.h>
#include <tessera/state.h>
#include <tessera/texture.h>
