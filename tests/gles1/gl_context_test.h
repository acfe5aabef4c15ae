// The fixture of the GL ES facade tests: a context over a tessera Device
// and a w x h framebuffer, current for the duration of one test.
#pragma once

#include <tessera/gles1.h>

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

namespace gles1_test {

class GlContextTest : public ::testing::Test {
protected:
    explicit GlContextTest(int width = 16, int height = 16) : fb_(width, height) {}
    void SetUp() override {
        ctx_ = tessera::gles1::create_context(device_, fb_);
        tessera::gles1::make_current(ctx_);
    }
    void TearDown() override { tessera::gles1::destroy_context(ctx_); }

    // RGBA of pixel (x, y), row 0 at the bottom.
    std::array<std::uint8_t, 4> pixel(int x, int y) const {
        const std::uint8_t* p = fb_.color_row(y) + 4 * x;
        return {p[0], p[1], p[2], p[3]};
    }
    float depth(int x, int y) const { return fb_.depth()[y * fb_.width() + x]; }
    // A quad over the whole viewport at NDC depth z (a triangle fan).
    void draw_quad(float z = 0.0f) {
        const GLfloat quad[] = {-1, -1, z, 1, -1, z, 1, 1, z, -1, 1, z};
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(3, GL_FLOAT, 0, quad);
        glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    }

    tessera::Device device_;
    tessera::Framebuffer fb_;
    tessera::gles1::Context* ctx_ = nullptr;
};

}  // namespace gles1_test
