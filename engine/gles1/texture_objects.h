// GL ES 1.1 texture objects of a context: names, per-level images as
// uploaded by glTexImage2D, sampler parameters, and the tessera::Texture a
// draw binds (built once per change and kept alive by the frames using it).
#pragma once

#include <tessera/gles1.h>
#include <tessera/texture.h>

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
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
    int crop[4] = {0, 0, 0, 0};    // GL_TEXTURE_CROP_RECT_OES (OES_draw_texture)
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

// A buffer object (glBindBuffer, glBufferData): bytes and the usage hint.
struct BufferObject {
    std::vector<std::uint8_t> data;
    GLenum usage = GL_STATIC_DRAW;
};

// The names of one kind of object in a share group (contexts created with a
// share context see the same names). Objects are held by shared_ptr: a
// context keeps its bound objects alive after another deletes their names,
// as GL requires. Thread-safe: contexts of a group may be current on
// different threads.
template <class Object>
class ObjectNames {
public:
    void gen(GLsizei n, GLuint* names) {
        std::lock_guard lock(mutex_);
        for (GLsizei i = 0; i < n; ++i) {
            while (next_name_ == 0 || objects_.count(next_name_)) ++next_name_;
            names[i] = next_name_;
            objects_[next_name_] = std::make_shared<Object>();  // GL ES 1.1: a generated name is in use
            ++next_name_;
        }
    }
    // Names of 0 and unused names are silently ignored, as GL does.
    void remove(GLuint name) {
        std::lock_guard lock(mutex_);
        objects_.erase(name);
    }
    bool contains(GLuint name) const {
        std::lock_guard lock(mutex_);
        return name != 0 && objects_.count(name) != 0;
    }
    // The object named `name` (created on first bind, as glBind* does).
    std::shared_ptr<Object> get_or_create(GLuint name) {
        std::lock_guard lock(mutex_);
        auto& o = objects_[name];
        if (!o) o = std::make_shared<Object>();
        return o;
    }

private:
    mutable std::mutex mutex_;
    std::map<GLuint, std::shared_ptr<Object>> objects_;
    GLuint next_name_ = 1;
};

// What contexts created with a share context have in common.
struct ShareGroup {
    ObjectNames<TextureObject> textures;
    ObjectNames<BufferObject> buffers;
};

// GL's unpacking of glTexImage2D texels: format (GL_RGBA, GL_RGB,
// GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_ALPHA, GL_BGRA_EXT) with
// GL_UNSIGNED_BYTE, or the 16-bit types (GL_UNSIGNED_SHORT_5_6_5 with GL_RGB,
// 4_4_4_4 and 5_5_5_1 with GL_RGBA), rows padded to `alignment` bytes, to
// RGBA8 (luminance to RGB, missing alpha 1, an alpha texture's RGB 0). Null
// pixels give zeros.
std::vector<std::uint8_t> unpack_texels(GLenum format, GLenum type, int width, int height, int alignment,
                                        const void* pixels);
bool texture_format_of(GLenum format, TextureFormat& out);
bool texel_type_matches(GLenum format, GLenum type);  // GL_INVALID_OPERATION if not
std::size_t texel_bytes(GLenum format, GLenum type);

}  // namespace tessera::gles1
