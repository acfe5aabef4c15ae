#include "mesh_builder.h"

#include "json_reader.h"
#include "normals.h"

#include <bit>
#include <unordered_map>

namespace tessera::scene::detail {

namespace {

using Mode = NormalsSpec::Mode;

// Identity of an output vertex: position index, texture coordinate index
// (per-corner layout only) and either a normal index or a normal's value.
struct VertexKey {
    std::uint32_t position, texcoord, n0, n1, n2;
    bool operator==(const VertexKey&) const = default;
};

struct VertexKeyHash {
    std::size_t operator()(const VertexKey& k) const {
        std::uint64_t h = 0x9e3779b97f4a7c15ull;
        for (std::uint32_t x : {k.position, k.texcoord, k.n0, k.n1, k.n2}) h = (h ^ x) * 0x100000001b3ull + (h >> 29);
        return static_cast<std::size_t>(h);
    }
};

std::uint32_t bits(float x) { return std::bit_cast<std::uint32_t>(x + 0.0f); }  // +0.0f: -0 and +0 are one value

// Builds the vertices corner by corner, in order of first use.
class VertexWelder {
public:
    VertexWelder(const SourceMesh& s, MeshData& out) : s_(s), out_(out) {}

    // `normal`: the corner's normal; k0..k2: what identifies it (a normal
    // index, a normal's bits, or nothing).
    void add_corner(std::size_t corner, const glm::vec3& normal, std::uint32_t k0, std::uint32_t k1, std::uint32_t k2) {
        const std::uint32_t p = s_.corners[corner];
        const std::uint32_t t = texcoord_index(corner);
        const VertexKey key{p, t, k0, k1, k2};
        const auto [it, inserted] = map_.try_emplace(key, static_cast<std::uint32_t>(out_.positions.size()));
        if (inserted) {
            out_.positions.push_back(s_.positions[p]);
            out_.normals.push_back(normal);
            if (!s_.colors.empty()) out_.colors.push_back(s_.colors[p]);
            if (t != kNoIndex) out_.texcoords.push_back(s_.texcoords[t]);
        }
        out_.indices.push_back(it->second);
    }

private:
    std::uint32_t texcoord_index(std::size_t corner) const {
        if (!s_.has_texcoords()) return kNoIndex;
        return s_.per_corner_attributes ? s_.texcoord_of_corner[corner] : s_.corners[corner];
    }

    const SourceMesh& s_;
    MeshData& out_;
    std::unordered_map<VertexKey, std::uint32_t, VertexKeyHash> map_;
};

// Points and lines: the data as given; generated normals are (0,0,1), since
// no triangle contributes to any vertex.
MeshData build_points_or_lines(const SourceMesh& s, bool use_file_normals) {
    MeshData out;
    out.primitive = s.primitive;
    out.positions = s.positions;
    out.colors = s.colors;
    out.texcoords = s.texcoords;
    out.indices = s.corners;
    out.normals = use_file_normals ? s.normals : std::vector<glm::vec3>(s.positions.size(), glm::vec3(0, 0, 1));
    return out;
}

}  // namespace

MeshData build_mesh(const SourceMesh& s, const NormalsSpec& spec, const std::string& normals_path) {
    Mode mode = spec.mode;
    if (mode == Mode::Auto) mode = s.has_normals() ? Mode::File : Mode::AreaWeighted;
    if (mode == Mode::File && !s.has_normals())
        fail(normals_path, s.some_corners_lack_normals ? "\"file\": not every face corner of the mesh has a normal"
                                                       : "\"file\": the mesh has no normals");

    if (s.primitive != PrimitiveKind::Triangles) return build_points_or_lines(s, mode == Mode::File);

    // Per-position layout with one normal per position: the arrays as they
    // are, the triangles as indices.
    if (!s.per_corner_attributes && mode != Mode::Faceted && mode != Mode::Crease) {
        MeshData out;
        out.positions = s.positions;
        out.colors = s.colors;
        out.texcoords = s.texcoords;
        out.indices = s.corners;
        if (mode == Mode::File) out.normals = s.normals;
        else
            out.normals = smooth_normals(s.positions, s.corners,
                                         mode == Mode::Average ? NormalWeighting::Unweighted : NormalWeighting::Area);
        return out;
    }

    MeshData out;
    out.indices.reserve(s.corners.size());
    VertexWelder welder(s, out);
    if (mode == Mode::File) {  // per-corner layout (OBJ): distinct per (v, vt, vn)
        for (std::size_t c = 0; c < s.corners.size(); ++c) {
            const std::uint32_t n = s.normal_of_corner[c];
            welder.add_corner(c, s.normals[n], n, 0, 0);
        }
    } else if (mode == Mode::Average || mode == Mode::AreaWeighted) {  // per v: distinct per (v, vt)
        const std::vector<glm::vec3> normals = smooth_normals(
            s.positions, s.corners, mode == Mode::Average ? NormalWeighting::Unweighted : NormalWeighting::Area);
        for (std::size_t c = 0; c < s.corners.size(); ++c) welder.add_corner(c, normals[s.corners[c]], 0, 0, 0);
    } else {  // per corner: corners of one position with equal normals share a vertex
        const std::vector<glm::vec3> normals = mode == Mode::Faceted
                                                   ? faceted_normals(s.positions, s.corners)
                                                   : crease_normals(s.positions, s.corners, spec.crease_deg);
        for (std::size_t c = 0; c < s.corners.size(); ++c) {
            const glm::vec3& n = normals[c];
            welder.add_corner(c, n, bits(n.x), bits(n.y), bits(n.z));
        }
    }
    return out;
}

}  // namespace tessera::scene::detail
