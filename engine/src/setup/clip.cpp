#include "setup/clip.h"

#include <utility>

namespace tessera::detail {

// In double: clip-space coordinates of huge triangles reach 1e7 and more,
// where float distances and float interpolation cancel to garbage at the
// near plane (w of a new vertex off by whole units, even negative). Inputs
// are floats, so z + w and g * w - x are exact or nearly so in double.
double plane_distance(const ClipVertex& c, int plane, const ClipSpace& cs) {
    const double x = c.v[0], y = c.v[1], z = c.v[2], w = c.v[3];
    switch (plane) {
        case kClipNear: return z + w;
        case kClipFar: return w - z;
        case kClipEye: return w - double(kMinW);
        case kClipGuardLeft: return x + double(cs.guard_x) * w;
        case kClipGuardRight: return double(cs.guard_x) * w - x;
        case kClipGuardBottom: return y + double(cs.guard_y) * w;
        case kClipGuardTop: return double(cs.guard_y) * w - y;
        case kClipLeft: return x + w;
        case kClipRight: return w - x;
        case kClipBottom: return y + w;
        case kClipTop: return w - y;
        default: return c.v[ClipVertex::kDist + plane];  // user plane: p . v_e >= 0 is kept
    }
}

std::uint32_t clip_outcode(const ClipVertex& c, const ClipSpace& cs) {
    std::uint32_t code = 0;
    for (int p = 0; p < cs.user_planes; ++p)
        if (c.v[ClipVertex::kDist + p] < 0.0f) code |= 1u << p;
    for (int p = kClipNear; p <= int(kClipTop); ++p)
        if (plane_distance(c, p, cs) < 0.0) code |= 1u << p;
    return code;
}

int clip_polygon(ClipVertex* poly, int n, std::uint32_t planes, const ClipSpace& cs, ClipVertex* scratch) {
    ClipVertex* in = poly;
    ClipVertex* out = scratch;
    double dist[kMaxClipVertices];
    for (int plane = 0; planes != 0 && n > 0; ++plane, planes >>= 1) {
        if (!(planes & 1u)) continue;
        for (int i = 0; i < n; ++i) dist[i] = plane_distance(in[i], plane, cs);
        int m = 0;
        for (int i = 0; i < n; ++i) {
            const int j = i + 1 == n ? 0 : i + 1;
            const bool inside_i = dist[i] >= 0.0, inside_j = dist[j] >= 0.0;
            if (inside_i) out[m++] = in[i];
            if (inside_i != inside_j) {
                // Always interpolate from the inside vertex towards the outside
                // one: the same edge in a neighbouring triangle gives the same
                // bits whichever direction it is walked in.
                const ClipVertex& a = inside_i ? in[i] : in[j];
                const ClipVertex& b = inside_i ? in[j] : in[i];
                const double da = inside_i ? dist[i] : dist[j];
                const double db = inside_i ? dist[j] : dist[i];
                const double t = da / (da - db);
                ClipVertex& r = out[m++];
                const int floats = ClipVertex::kVary + cs.varyings;
                for (int k = 0; k < floats; ++k)
                    r.v[k] = float(double(a.v[k]) + t * (double(b.v[k]) - double(a.v[k])));
            }
        }
        n = m;
        std::swap(in, out);
    }
    if (in != poly)
        for (int i = 0; i < n; ++i) poly[i] = in[i];
    return n;
}

}  // namespace tessera::detail
