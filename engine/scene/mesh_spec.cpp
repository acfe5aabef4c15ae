#include "mesh_spec.h"

#include "file_bytes.h"
#include "inline_mesh.h"
#include "obj_reader.h"
#include "ply_reader.h"
#include "procedural.h"

#include <algorithm>
#include <cctype>

namespace tessera::scene::detail {

namespace {

// Generated meshes stay below this many vertices (the indices are 32-bit,
// and a typo such as 1e6 x 1e6 must not exhaust memory).
constexpr long long kMaxGeneratedVertices = 1ll << 24;
constexpr long long kMaxLatticeSide = 1ll << 20;

void check_vertex_count(const ObjectReader& o, long long a, long long b) {
    if ((a + 1) * (b + 1) > kMaxGeneratedVertices)
        fail(o.path(), "too many vertices (at most " + std::to_string(kMaxGeneratedVertices) + ")");
}

int get_count(const ObjectReader& o, std::string_view key, int fallback, long long min) {
    const std::optional<Value> v = o.find(key);
    return v ? static_cast<int>(as_integer_in(*v, min, kMaxLatticeSide)) : fallback;
}

double get_positive(const ObjectReader& o, std::string_view key, double fallback) {
    const std::optional<Value> v = o.find(key);
    return v ? as_positive_number(*v) : fallback;
}

SourceMesh parse_sphere(const Value& v) {
    const ObjectReader o(v, {"radius", "slices", "stacks"});
    const double radius = get_positive(o, "radius", 1);
    const int slices = get_count(o, "slices", 32, 3), stacks = get_count(o, "stacks", 16, 2);
    check_vertex_count(o, stacks, slices);
    return make_sphere(radius, slices, stacks);
}

SourceMesh parse_torus(const Value& v) {
    const ObjectReader o(v, {"major", "minor", "rings", "sides"});
    const double major = get_positive(o, "major", 1), minor = get_positive(o, "minor", 0.25);
    const int rings = get_count(o, "rings", 48, 3), sides = get_count(o, "sides", 24, 3);
    check_vertex_count(o, rings, sides);
    return make_torus(major, minor, rings, sides);
}

SourceMesh parse_grid(const Value& v) {
    const ObjectReader o(v, {"size", "divisions"});
    glm::dvec2 size(2, 2);
    glm::ivec2 divisions(1, 1);
    if (auto s = o.find("size")) {
        as_array_of_size(*s, 2, "2 numbers > 0");
        for (int i = 0; i < 2; ++i) size[i] = as_positive_number(s->element(static_cast<std::size_t>(i)));
    }
    if (auto d = o.find("divisions")) {
        as_array_of_size(*d, 2, "2 integers >= 1");
        for (int i = 0; i < 2; ++i)
            divisions[i] = static_cast<int>(as_integer_in(d->element(static_cast<std::size_t>(i)), 1, kMaxLatticeSide));
    }
    check_vertex_count(o, divisions.x, divisions.y);
    return make_grid(size, divisions);
}

SourceMesh parse_cube(const Value& v) {
    const ObjectReader o(v, {"size"});
    return make_cube(get_positive(o, "size", 2));
}

std::string lowercase(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

bool ends_with(const std::string& s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::shared_ptr<const SourceMesh> parse_file(const Value& v, MeshContext& context) {
    const std::filesystem::path path = resolve_scene_path(context.base_dir, as_string(v));
    const std::string name = lowercase(path.filename().string());
    const bool is_obj = ends_with(name, ".obj") || ends_with(name, ".obj.gz");
    const bool is_ply = ends_with(name, ".ply") || ends_with(name, ".ply.gz");
    if (!is_obj && !is_ply)
        fail(v.path, "'" + path.string() + "': unknown mesh file type (expected .obj, .ply, .obj.gz or .ply.gz)");
    if (auto it = context.files.find(path); it != context.files.end()) return it->second;
    try {
        const std::string bytes = read_file_bytes(path);
        auto mesh = std::make_shared<const SourceMesh>(is_obj ? read_obj(bytes, path.string())
                                                              : read_ply(bytes, path.string()));
        context.files.emplace(path, mesh);
        return mesh;
    } catch (const MeshFileError& e) {
        fail(v.path, e.what());
    } catch (const std::bad_alloc&) {
        fail(v.path, "'" + path.string() + "': out of memory while reading the mesh");
    }
}

}  // namespace

std::filesystem::path resolve_scene_path(const std::filesystem::path& base_dir, const std::string& path) {
    return (base_dir / std::filesystem::path(path)).lexically_normal();
}

std::shared_ptr<const SourceMesh> parse_mesh(const Value& mesh, MeshContext& context) {
    const ObjectReader o(mesh, {"file", "sphere", "torus", "grid", "cube", "inline"});
    if (mesh->size() != 1)
        fail(mesh.path, "must have exactly one of \"file\", \"sphere\", \"torus\", \"grid\", \"cube\" or \"inline\"");
    const auto member = mesh->begin();
    const std::string& key = member.key();
    const Value v{&member.value(), member_path(mesh.path, key)};
    if (key == "file") return parse_file(v, context);
    if (key == "sphere") return std::make_shared<const SourceMesh>(parse_sphere(v));
    if (key == "torus") return std::make_shared<const SourceMesh>(parse_torus(v));
    if (key == "grid") return std::make_shared<const SourceMesh>(parse_grid(v));
    if (key == "cube") return std::make_shared<const SourceMesh>(parse_cube(v));
    return std::make_shared<const SourceMesh>(parse_inline_mesh(v));
}

}  // namespace tessera::scene::detail
