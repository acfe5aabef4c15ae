// Vertex arrays, buffer objects and the draw calls: the arrays are read at
// the draw call (GL's rule), converted from their GL type to the engine's
// floats, and kept alive with the frame (DrawStorage).
#include "context.h"

#include <algorithm>
#include <cstring>

namespace tessera::gles1 {

namespace {

std::size_t type_size(GLenum type) {
    switch (type) {
        case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
        case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
        default: return 4;  // GL_FIXED, GL_FLOAT
    }
}

// How a GL component becomes a float: as is, 16.16, or normalized
// (OpenGL ES 1.1 table 2.7: colors and normals).
template <class T, bool kFixed, bool kNormalized>
float component(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    if constexpr (kFixed) return float(v) * (1.0f / 65536.0f);
    else if constexpr (kNormalized && std::is_same_v<T, std::uint8_t>) return float(v) * (1.0f / 255.0f);
    else if constexpr (kNormalized && std::is_same_v<T, std::int8_t>) return (2.0f * float(v) + 1.0f) * (1.0f / 255.0f);
    else if constexpr (kNormalized && std::is_same_v<T, std::int16_t>)
        return (2.0f * float(v) + 1.0f) * (1.0f / 65535.0f);
    else return float(v);
}

// Elements [first, first + count) of `size` components into out[i] (N
// floats each); components beyond `size` keep out's values.
template <int N, class T, bool kFixed, bool kNormalized>
void gather_typed(const std::uint8_t* base, std::size_t stride, int size, std::size_t first, std::size_t count,
                  float* out) {
    const int n = std::min(size, N);
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint8_t* src = base + (first + i) * stride;
        float* dst = out + i * N;
        for (int k = 0; k < n; ++k) dst[k] = component<T, kFixed, kNormalized>(src + k * sizeof(T));
    }
}

template <int N>
void gather(GLenum type, bool normalized, const std::uint8_t* base, std::size_t stride, int size, std::size_t first,
            std::size_t count, float* out) {
    switch (type) {
        case GL_FLOAT: return gather_typed<N, float, false, false>(base, stride, size, first, count, out);
        case GL_FIXED: return gather_typed<N, std::int32_t, true, false>(base, stride, size, first, count, out);
        case GL_UNSIGNED_BYTE:
            return gather_typed<N, std::uint8_t, false, true>(base, stride, size, first, count, out);
        case GL_BYTE:
            if (normalized) return gather_typed<N, std::int8_t, false, true>(base, stride, size, first, count, out);
            return gather_typed<N, std::int8_t, false, false>(base, stride, size, first, count, out);
        default:  // GL_SHORT
            if (normalized) return gather_typed<N, std::int16_t, false, true>(base, stride, size, first, count, out);
            return gather_typed<N, std::int16_t, false, false>(base, stride, size, first, count, out);
    }
}

bool one_of(GLenum type, std::initializer_list<GLenum> types) {
    return std::find(types.begin(), types.end(), type) != types.end();
}

}  // namespace

std::shared_ptr<BufferObject>* Context::buffer_binding(GLenum target) {
    if (target == GL_ARRAY_BUFFER) return &array_buffer_;
    if (target == GL_ELEMENT_ARRAY_BUFFER) return &element_array_buffer_;
    return nullptr;
}

void Context::set_array(ArrayPointer& a, GLint size, GLenum type, GLsizei stride, const void* p) {
    a.size = size;
    a.type = type;
    a.stride = stride;
    a.pointer = p;
    a.buffer = array_buffer_;  // GL: the array reads from the buffer bound now
    a.buffer_name = array_buffer_name_;
}

const std::uint8_t* Context::array_base(const ArrayPointer& a, std::size_t& stride, std::size_t count) const {
    const std::size_t element = a.size * type_size(a.type);
    stride = a.stride ? std::size_t(a.stride) : element;
    if (!a.buffer) return static_cast<const std::uint8_t*>(a.pointer);
    // A buffer's array is checked against its size: reading past it is undefined in GL; tessera skips the draw.
    const auto offset = reinterpret_cast<std::uintptr_t>(a.pointer);
    if (count == 0 || offset > a.buffer->data.size()) return nullptr;
    if ((count - 1) * stride + element > a.buffer->data.size() - offset) return nullptr;
    return a.buffer->data.data() + offset;
}

void Context::vertex_pointer(GLint size, GLenum type, GLsizei stride, const void* p) {
    if (size < 2 || size > 4 || stride < 0) return set_error(GL_INVALID_VALUE);
    if (!one_of(type, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT})) return set_error(GL_INVALID_ENUM);
    set_array(vertex_array_, size, type, stride, p);
}

void Context::normal_pointer(GLenum type, GLsizei stride, const void* p) {
    if (stride < 0) return set_error(GL_INVALID_VALUE);
    if (!one_of(type, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT})) return set_error(GL_INVALID_ENUM);
    set_array(normal_array_, 3, type, stride, p);
}

void Context::color_pointer(GLint size, GLenum type, GLsizei stride, const void* p) {
    if (size != 4 || stride < 0) return set_error(GL_INVALID_VALUE);
    if (!one_of(type, {GL_UNSIGNED_BYTE, GL_FIXED, GL_FLOAT})) return set_error(GL_INVALID_ENUM);
    set_array(color_array_, size, type, stride, p);
}

void Context::texcoord_pointer(GLint size, GLenum type, GLsizei stride, const void* p) {
    if (size < 2 || size > 4 || stride < 0) return set_error(GL_INVALID_VALUE);
    if (!one_of(type, {GL_BYTE, GL_SHORT, GL_FIXED, GL_FLOAT})) return set_error(GL_INVALID_ENUM);
    set_array(texcoord_array_, size, type, stride, p);
}

bool Context::copy_vertices(std::size_t first, std::size_t count, DrawStorage& out) {
    if (!vertex_array_.enabled) return false;
    std::size_t stride = 0;
    const std::uint8_t* base = array_base(vertex_array_, stride, first + count);
    if (!base) return false;
    out.positions.assign(count, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    gather<4>(vertex_array_.type, false, base, stride, vertex_array_.size, first, count, &out.positions[0].x);
    if (normal_array_.enabled && (base = array_base(normal_array_, stride, first + count))) {
        out.normals.resize(count);
        gather<3>(normal_array_.type, true, base, stride, 3, first, count, &out.normals[0].x);
    } else if (current_normal_ != glm::vec3(0.0f, 0.0f, 1.0f)) {
        out.normals.assign(count, current_normal_);  // the engine's default normal is (0,0,1)
    }
    if (color_array_.enabled && (base = array_base(color_array_, stride, first + count))) {
        out.colors.resize(count);
        gather<4>(color_array_.type, true, base, stride, 4, first, count, &out.colors[0].x);
    }
    if (texture_2d_) {
        const glm::mat4& tm = texture_matrix_.back();
        const bool identity = tm == glm::mat4(1.0f);
        const bool array = texcoord_array_.enabled && (base = array_base(texcoord_array_, stride, first + count));
        if (identity && array && texcoord_array_.size < 4) {  // the usual case: (s, t) as given, no copy between
            out.texcoords.resize(count);
            gather<2>(texcoord_array_.type, false, base, stride, 2, first, count, &out.texcoords[0].x);
            return true;
        }
        std::vector<glm::vec4> stqr;
        if (array) {
            stqr.assign(count, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
            gather<4>(texcoord_array_.type, false, base, stride, texcoord_array_.size, first, count, &stqr[0].x);
        } else {
            stqr.assign(count, current_texcoord_);  // GL's current texture coordinate
        }
        // The engine interpolates (s, t): the texture matrix and the division by q
        // are applied per vertex (exact for affine texture matrices and q = 1).
        out.texcoords.resize(count);
        for (std::size_t i = 0; i < count; ++i) {
            glm::vec4 c = identity ? stqr[i] : tm * stqr[i];
            if (c.w != 1.0f && c.w != 0.0f) c /= c.w;
            out.texcoords[i] = {c.x, c.y};
        }
    }
    return true;
}

std::vector<float> Context::point_sizes(std::size_t first, std::size_t count) {
    std::size_t stride = 0;
    const std::uint8_t* base = array_base(point_size_array_, stride, first + count);
    std::vector<float> sizes(count, requested_point_size_);
    if (base) gather<1>(point_size_array_.type, false, base, stride, 1, first, count, sizes.data());
    return sizes;
}

void Context::draw_arrays(GLenum mode, GLint first, GLsizei count) {
    if (mode > GL_TRIANGLE_FAN) return set_error(GL_INVALID_ENUM);
    if (first < 0 || count < 0) return set_error(GL_INVALID_VALUE);
    auto storage = std::make_unique<DrawStorage>();
    if (count == 0 || !copy_vertices(std::size_t(first), std::size_t(count), *storage)) return;
    if (mode == GL_POINTS && point_size_array_.enabled)
        return draw_points_with_sizes(std::move(storage), point_sizes(std::size_t(first), std::size_t(count)));
    record(mode, std::move(storage));
}

void Context::draw_elements(GLenum mode, GLsizei count, GLenum type, const void* indices) {
    if (mode > GL_TRIANGLE_FAN) return set_error(GL_INVALID_ENUM);
    if (type != GL_UNSIGNED_BYTE && type != GL_UNSIGNED_SHORT && type != GL_UNSIGNED_INT)
        return set_error(GL_INVALID_ENUM);
    if (count < 0) return set_error(GL_INVALID_VALUE);
    if (count == 0) return;
    const std::uint8_t* source = static_cast<const std::uint8_t*>(indices);
    if (element_array_buffer_) {  // `indices` is an offset into the bound GL_ELEMENT_ARRAY_BUFFER
        const auto offset = reinterpret_cast<std::uintptr_t>(indices);
        const auto& data = element_array_buffer_->data;
        if (offset > data.size() || std::size_t(count) * type_size(type) > data.size() - offset) return;
        source = data.data() + offset;
    }
    if (!source) return;
    auto storage = std::make_unique<DrawStorage>();
    storage->indices.resize(std::size_t(count));
    switch (type) {
        case GL_UNSIGNED_BYTE: std::copy(source, source + count, storage->indices.begin()); break;
        case GL_UNSIGNED_SHORT:
            for (GLsizei i = 0; i < count; ++i) {
                std::uint16_t v;
                std::memcpy(&v, source + 2 * i, 2);
                storage->indices[i] = v;
            }
            break;
        default: std::memcpy(storage->indices.data(), source, 4 * std::size_t(count)); break;
    }
    const std::uint32_t max_index = *std::max_element(storage->indices.begin(), storage->indices.end());
    if (!copy_vertices(0, std::size_t(max_index) + 1, *storage)) return;
    if (mode == GL_POINTS && point_size_array_.enabled) {
        // One point per index, in order, each at its own vertex's size.
        std::vector<float> by_vertex = point_sizes(0, std::size_t(max_index) + 1), sizes(storage->indices.size());
        for (std::size_t i = 0; i < sizes.size(); ++i) sizes[i] = by_vertex[storage->indices[i]];
        return draw_points_with_sizes(std::move(storage), std::move(sizes));
    }
    record(mode, std::move(storage));
}

// Points with a size array (OES_point_size_array): the engine's point size is
// per draw, so each run of equal sizes is one draw (in order: blending and
// depth see the points as GL draws them). sizes[i] is point i's (index i's
// with indices) size.
void Context::draw_points_with_sizes(std::unique_ptr<DrawStorage> storage, std::vector<float> sizes) {
    const float saved = point_size_;
    const bool indexed = !storage->indices.empty();
    std::vector<std::uint32_t> all = indexed ? storage->indices : std::vector<std::uint32_t>();
    if (!indexed) {
        all.resize(storage->positions.size());
        for (std::size_t i = 0; i < all.size(); ++i) all[i] = std::uint32_t(i);
    }
    auto shared_vertices = std::move(storage);
    for (std::size_t start = 0; start < all.size();) {
        std::size_t end = start + 1;
        while (end < all.size() && sizes[end] == sizes[start]) ++end;
        float clamped = 1.0f;
        if (sizes[start] > 0.0f) {  // GL: a point of size <= 0 in the array is undefined; tessera skips it
            auto run = std::make_unique<DrawStorage>(*shared_vertices);
            run->indices.assign(all.begin() + std::ptrdiff_t(start), all.begin() + std::ptrdiff_t(end));
            clamped = std::clamp(sizes[start], 1.0f, 64.0f);
            point_size_ = clamped;
            record(GL_POINTS, std::move(run));
        }
        start = end;
    }
    point_size_ = saved;
}

void Context::gen_buffers(GLsizei n, GLuint* names) {
    if (n < 0) return set_error(GL_INVALID_VALUE);
    if (names) share_->buffers.gen(n, names);
}

void Context::delete_buffers(GLsizei n, const GLuint* names) {
    if (n < 0) return set_error(GL_INVALID_VALUE);
    if (!names) return;
    for (GLsizei i = 0; i < n; ++i) {
        const GLuint name = names[i];
        if (name == 0) continue;
        share_->buffers.remove(name);
        // GL: deleting a bound buffer unbinds it from this context's binding points
        // (arrays set from it keep reading it until they are set again).
        if (array_buffer_name_ == name) array_buffer_.reset(), array_buffer_name_ = 0;
        if (element_array_buffer_name_ == name) element_array_buffer_.reset(), element_array_buffer_name_ = 0;
        for (ArrayPointer* a : {&vertex_array_, &normal_array_, &color_array_, &texcoord_array_, &point_size_array_})
            if (a->buffer_name == name) a->buffer_name = 0;
    }
}

void Context::bind_buffer(GLenum target, GLuint name) {
    std::shared_ptr<BufferObject>* binding = buffer_binding(target);
    if (!binding) return set_error(GL_INVALID_ENUM);
    *binding = name ? share_->buffers.get_or_create(name) : nullptr;
    (target == GL_ARRAY_BUFFER ? array_buffer_name_ : element_array_buffer_name_) = name;
}

void Context::buffer_data(GLenum target, GLsizeiptr size, const void* data, GLenum usage) {
    std::shared_ptr<BufferObject>* binding = buffer_binding(target);
    if (!binding || (usage != GL_STATIC_DRAW && usage != GL_DYNAMIC_DRAW)) return set_error(GL_INVALID_ENUM);
    if (size < 0) return set_error(GL_INVALID_VALUE);
    if (!*binding) return set_error(GL_INVALID_OPERATION);  // buffer 0 bound
    // A frame in flight copied its vertices at the draw: the buffer can change now.
    BufferObject& b = **binding;
    try {
        std::vector<std::uint8_t> bytes(std::size_t(size), 0);
        if (data) std::memcpy(bytes.data(), data, std::size_t(size));
        b.data = std::move(bytes);
    } catch (const std::bad_alloc&) {
        return set_error(GL_OUT_OF_MEMORY);
    }
    b.usage = usage;
}

void Context::buffer_sub_data(GLenum target, GLintptr offset, GLsizeiptr size, const void* data) {
    std::shared_ptr<BufferObject>* binding = buffer_binding(target);
    if (!binding) return set_error(GL_INVALID_ENUM);
    if (offset < 0 || size < 0) return set_error(GL_INVALID_VALUE);
    if (!*binding) return set_error(GL_INVALID_OPERATION);
    BufferObject& b = **binding;
    if (std::size_t(offset) > b.data.size() || std::size_t(size) > b.data.size() - std::size_t(offset))
        return set_error(GL_INVALID_VALUE);
    if (data && size) std::memcpy(b.data.data() + offset, data, std::size_t(size));
}

void Context::get_buffer_parameter(GLenum target, GLenum pname, GLint* params) {
    std::shared_ptr<BufferObject>* binding = buffer_binding(target);
    if (!binding || (pname != GL_BUFFER_SIZE && pname != GL_BUFFER_USAGE)) return set_error(GL_INVALID_ENUM);
    if (!*binding) return set_error(GL_INVALID_OPERATION);
    if (params) *params = pname == GL_BUFFER_SIZE ? GLint((*binding)->data.size()) : GLint((*binding)->usage);
}

}  // namespace tessera::gles1
