// Running out of memory (support/allocation_limit.h makes large allocations
// fail): a frame that cannot be drawn is reported by its fence and by
// Device::finish(), and the GL facade turns a std::bad_alloc into
// GL_OUT_OF_MEMORY instead of letting it leave an extern "C" function; the
// device and the context keep working afterwards.
#include "gles1/gl_context_test.h"
#include "support/allocation_limit.h"

#include <tessera/device.h>
#include <tessera/framebuffer.h>

#include <gtest/gtest.h>

#include <new>
#include <vector>

namespace tessera::test {
namespace {

// The vertex stage of a 1M-vertex draw asks for 4 MiB per attribute array;
// nothing that submit() or a GL call on a small draw allocates comes near.
constexpr std::size_t kLimit = std::size_t(2) << 20;
constexpr std::size_t kBigVertexCount = std::size_t(1) << 20;

Frame frame_of_points(const std::vector<glm::vec4>& positions) {
    Frame frame;
    Draw d;
    d.mesh.primitive = Primitive::Points;
    d.mesh.positions = positions.data();
    d.mesh.vertex_count = positions.size();
    d.state.lighting = false;
    d.state.color = {1, 0, 0, 1};
    frame.draws.push_back(d);
    return frame;
}

TEST(OutOfMemory, FinishReportsAFailedFrameAsItsFenceDoes) {
    Device device;
    Framebuffer fb(16, 16);
    const std::vector<glm::vec4> big(kBigVertexCount, glm::vec4(0, 0, 0, 1));
    const Frame frame = frame_of_points(big);
    {
        const std::size_t refused = refused_allocations();
        AllocationLimit limit(kLimit);
        Fence fence = device.submit(frame, fb);
        EXPECT_THROW(device.finish(), std::bad_alloc);
        EXPECT_THROW(fence.wait(), std::bad_alloc);
        EXPECT_GT(refused_allocations(), refused);
    }
    EXPECT_NO_THROW(device.finish());  // reported once

    // The device draws the next frame.
    const std::vector<glm::vec4> one(1, glm::vec4(0, 0, 0, 1));
    const Frame small = frame_of_points(one);
    device.submit(small, fb).wait();
    EXPECT_EQ(fb.color_row(8)[4 * 8], 255);
    EXPECT_NO_THROW(device.finish());
}

TEST(OutOfMemory, FinishReportsTheFirstOfSeveralFailedFrames) {
    Device device;
    Framebuffer fb(16, 16);
    const std::vector<glm::vec4> big(kBigVertexCount, glm::vec4(0, 0, 0, 1));
    const Frame frame = frame_of_points(big);
    AllocationLimit limit(kLimit);
    Fence a = device.submit(frame, fb), b = device.submit(frame, fb);
    EXPECT_THROW(device.finish(), std::bad_alloc);
    EXPECT_NO_THROW(device.finish());
    EXPECT_THROW(a.wait(), std::bad_alloc);
    EXPECT_THROW(b.wait(), std::bad_alloc);
}

class GlOutOfMemory : public gles1_test::GlContextTest {};

// The copy of a big vertex array at glDrawArrays fails: GL_OUT_OF_MEMORY,
// nothing drawn, and the next draw works.
TEST_F(GlOutOfMemory, AFailedCopyAtTheDrawIsGlOutOfMemory) {
    const std::vector<GLfloat> big(3 * kBigVertexCount, 0.0f);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor4f(1, 0, 0, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, big.data());
    {
        AllocationLimit limit(kLimit);
        glDrawArrays(GL_POINTS, 0, GLsizei(kBigVertexCount));  // 16 MiB of positions
        EXPECT_EQ(glGetError(), GLenum(GL_OUT_OF_MEMORY));
    }
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(pixel(8, 8), (std::array<std::uint8_t, 4>{0, 0, 255, 255}));  // the failed draw drew nothing

    draw_quad();
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(pixel(8, 8), (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
}

// The draw is recorded, but the frame fails in the device (its vertex
// stage): glFinish sets GL_OUT_OF_MEMORY once, and the context goes on.
TEST_F(GlOutOfMemory, AFrameThatFailsInTheDeviceIsGlOutOfMemoryOnce) {
    const std::vector<GLfloat> big(3 * kBigVertexCount, 0.0f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, big.data());
    glDrawArrays(GL_POINTS, 0, GLsizei(kBigVertexCount));
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    {
        AllocationLimit limit(kLimit);
        glFinish();
        EXPECT_EQ(glGetError(), GLenum(GL_OUT_OF_MEMORY));
    }
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));

    glColor4f(0, 1, 0, 1);
    draw_quad();
    glFinish();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
    EXPECT_EQ(pixel(3, 3), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
}

}  // namespace
}  // namespace tessera::test
