#include "inline_mesh.h"

#include <cmath>
#include <numeric>

namespace tessera::scene::detail {

namespace {

// Reads an array of fixed-size number arrays. Paths are built only for
// errors: inline meshes may be large.
template <int N>
std::vector<glm::vec<N, float>> read_vectors(const Value& v, int min_size, int max_size, const char* what) {
    const Json::array_t& array = as_array(v);
    std::vector<glm::vec<N, float>> out;
    out.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
        const Json& e = array[i];
        if (!e.is_array() || e.size() < static_cast<std::size_t>(min_size) || e.size() > static_cast<std::size_t>(max_size))
            fail(element_path(v.path, i), std::string("must be ") + what);
        glm::vec<N, float> x(0.0f);
        if (N == 4) x[N - 1] = 1.0f;  // w of [x,y,z]
        for (std::size_t k = 0; k < e.size(); ++k) {
            if (!e[k].is_number() || !std::isfinite(e[k].get<double>()))
                fail(element_path(element_path(v.path, i), k), "must be a finite number");
            x[static_cast<int>(k)] = static_cast<float>(e[k].get<double>());
        }
        out.push_back(x);
    }
    return out;
}

std::vector<std::uint32_t> read_indices(const Value& v, std::size_t vertex_count) {
    const Json::array_t& array = as_array(v);
    std::vector<std::uint32_t> out;
    out.reserve(array.size());
    for (std::size_t i = 0; i < array.size(); ++i) {
        const Json& e = array[i];
        const bool is_integer = e.is_number_unsigned() || (e.is_number_integer() && e.get<long long>() >= 0) ||
                                (e.is_number_float() && e.get<double>() >= 0 && std::floor(e.get<double>()) == e.get<double>());
        const double x = e.is_number() ? e.get<double>() : -1;
        if (!is_integer || !(x < static_cast<double>(vertex_count)))
            fail(element_path(v.path, i), "must be an integer in [0, " + std::to_string(vertex_count) +
                                              ") (an index of positions)");
        out.push_back(static_cast<std::uint32_t>(x));
    }
    return out;
}

void check_per_vertex(const ObjectReader& o, std::string_view key, std::size_t got, std::size_t positions) {
    if (got != positions)
        fail(member_path(o.path(), key), "must have one entry per position (" + std::to_string(positions) + "), got " +
                                             std::to_string(got));
}

}  // namespace

SourceMesh parse_inline_mesh(const Value& v) {
    const ObjectReader o(v, {"primitive", "positions", "normals", "colors", "texcoords", "indices"});
    SourceMesh m;
    const PrimitiveKind primitive =
        as_enum<PrimitiveKind>(o.require("primitive"), {{"triangles", PrimitiveKind::Triangles},
                                                        {"triangle_strip", PrimitiveKind::TriangleStrip},
                                                        {"triangle_fan", PrimitiveKind::TriangleFan},
                                                        {"points", PrimitiveKind::Points},
                                                        {"lines", PrimitiveKind::Lines},
                                                        {"line_strip", PrimitiveKind::LineStrip},
                                                        {"line_loop", PrimitiveKind::LineLoop}});
    m.positions = read_vectors<4>(o.require("positions"), 3, 4, "[x, y, z] or [x, y, z, w]");
    const std::size_t n = m.positions.size();
    if (auto normals = o.find("normals")) {
        m.normals = read_vectors<3>(*normals, 3, 3, "[x, y, z]");
        check_per_vertex(o, "normals", m.normals.size(), n);
    }
    if (auto colors = o.find("colors")) {
        m.colors = read_vectors<4>(*colors, 4, 4, "[r, g, b, a]");
        check_per_vertex(o, "colors", m.colors.size(), n);
    }
    if (auto texcoords = o.find("texcoords")) {
        m.texcoords = read_vectors<2>(*texcoords, 2, 2, "[s, t]");
        check_per_vertex(o, "texcoords", m.texcoords.size(), n);
    }

    std::vector<std::uint32_t> sequence;
    const std::optional<Value> indices = o.find("indices");
    if (indices) sequence = read_indices(*indices, n);
    const std::size_t count = indices ? sequence.size() : n;
    const std::string count_path = indices ? indices->path : member_path(o.path(), "positions");
    const std::string counted = std::to_string(count) + (indices ? " indices" : " positions");
    switch (primitive) {
    case PrimitiveKind::Triangles:
        if (count % 3 != 0) fail(count_path, "a triangle list needs a multiple of 3 vertices, got " + counted);
        break;
    case PrimitiveKind::TriangleStrip:
    case PrimitiveKind::TriangleFan:
        if (count < 3) fail(count_path, "a triangle strip or fan needs at least 3 vertices, got " + counted);
        break;
    case PrimitiveKind::Lines:
        if (count % 2 != 0) fail(count_path, "a line list needs an even number of vertices, got " + counted);
        break;
    case PrimitiveKind::LineStrip:
    case PrimitiveKind::LineLoop:
        if (count < 2) fail(count_path, "a line strip or loop needs at least 2 vertices, got " + counted);
        break;
    case PrimitiveKind::Points:
        break;
    }

    const bool is_triangles = primitive == PrimitiveKind::Triangles || primitive == PrimitiveKind::TriangleStrip ||
                              primitive == PrimitiveKind::TriangleFan;
    if (!is_triangles) {
        m.primitive = primitive;
        m.corners = std::move(sequence);  // empty without indices: the vertices in order
        return m;
    }
    if (!indices) {
        sequence.resize(n);
        std::iota(sequence.begin(), sequence.end(), 0u);
    }
    if (primitive == PrimitiveKind::Triangles) m.corners = std::move(sequence);
    else if (primitive == PrimitiveKind::TriangleStrip) append_strip_triangles(sequence.data(), sequence.size(), m.corners);
    else append_fan_triangles(sequence.data(), sequence.size(), m.corners);
    return m;
}

}  // namespace tessera::scene::detail
