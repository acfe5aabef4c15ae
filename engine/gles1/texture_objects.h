// GL ES 1.1 texture objects of a context: names, per-level images as
// uploaded by glTexImage2D, sampler parameters, and the tessera::Texture a
// draw binds (built once per change and kept alive by the frames using it).
#pragma once

#include <tessera/gles1.h>
#include <tessera/texture.h>

#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace tessera::gles1 {

struct TextureObject {
    struct Image {
        bool defined = false;
        int width = 0, height = 0;
        TextureFormat format = TextureFormat::RGBA;
        std::vector<std::uint8_t> rgba;  // expanded to RGBA8, bottom row first
    };
    std::vector<Image> levels;  // by level number
    TextureFilter min_filter = TextureFilter::NearestMipmapLinear;
    TextureFilter mag_filter = TextureFilter::Linear;
    TextureWrap wrap_s = TextureWrap::Repeat, wrap_t = TextureWrap::Repeat;
    bool generate_mipmap = false;  // GL_GENERATE_MIPMAP
    // What draws sample; rebuilt when an image or the completeness changes.
    std::shared_ptr<const Texture> built;
    bool built_valid = false;

    // The texture a draw samples, or null if this object is incomplete
    // (OpenGL ES 1.1 3.8.10: then texturing is as if disabled). Level 0 is
    // always needed; a mipmapped min filter also needs every level down to
    // 1x1 of the right sizes and level 0's format, unless generate_mipmap
    // made them from level 0.
    std::shared_ptr<const Texture> complete_texture();
};

class TextureObjects {
public:
    TextureObjects() { objects_[0];  }  // object 0: the default texture

    void gen(GLsizei n, GLuint* names);
    void remove(GLsizei n, const GLuint* names);  // the bound name falls back to 0
    bool is_texture(GLuint name) const { return name != 0 && objects_.count(name) != 0; }
    void bind(GLuint name);  // creates the object on first bind
    TextureObject& bound() { return objects_.at(bound_); }
    GLuint bound_name() const { return bound_; }

private:
    std::map<GLuint, TextureObject> objects_;
    GLuint bound_ = 0;
    GLuint next_name_ = 1;
};

// GL's unpacking of glTexImage2D texels: format (GL_RGBA, GL_RGB,
// GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA) with GL_UNSIGNED_BYTE, rows
// padded to `alignment` bytes, to RGBA8 (luminance to RGB, missing alpha 1,
// an alpha texture's RGB 0). Null pixels give zeros.
std::vector<std::uint8_t> unpack_texels(GLenum format, int width, int height, int alignment, const void* pixels);
bool texture_format_of(GLenum format, TextureFormat& out);

}  // namespace tessera::gles1
