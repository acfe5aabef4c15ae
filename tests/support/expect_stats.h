// GoogleTest checks on FrameStats shared by tests that render the same
// triangles two ways (setup paths, batch budgets) and compare the counts.
#pragma once

#include <tessera/device.h>

#include <gtest/gtest.h>

namespace tessera::test {

// What setup did with the triangles: the same counts for both runs.
inline void expect_same_triangle_counts(const FrameStats& a, const FrameStats& b) {
    EXPECT_EQ(a.triangles_dropped, b.triangles_dropped);
    EXPECT_EQ(a.triangles_culled, b.triangles_culled);
    EXPECT_EQ(a.triangles_clipped, b.triangles_clipped);
    EXPECT_EQ(a.triangles_rejected, b.triangles_rejected);
    EXPECT_EQ(a.triangles_drawn, b.triangles_drawn);
}

}  // namespace tessera::test
