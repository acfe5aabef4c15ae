#include "obj_reader.h"

#include "text_numbers.h"

#include <tiny_obj_loader.h>

#include <istream>
#include <streambuf>

namespace tessera::scene::detail {

namespace {

// An istream over the bytes we already hold (no copy for tinyobjloader).
class ViewStreamBuf : public std::streambuf {
public:
    explicit ViewStreamBuf(std::string_view text) {
        char* p = const_cast<char*>(text.data());  // only ever read
        setg(p, p, p + text.size());
    }
};

// The numbers of the v, vt and vn lines. tinyobjloader's own number parser
// reads "nan"/"inf" as 0 and is not correctly rounded, so these lines are
// read again here with from_chars; tinyobjloader still parses the faces
// (relative indices, v/vt/vn forms, groups).
struct ObjNumbers {
    std::vector<glm::vec4> positions;
    std::vector<glm::vec4> colors;  // white where a v line has no color
    bool any_color = false;
    std::vector<glm::vec3> normals;
    std::vector<glm::vec2> texcoords;
};

ObjNumbers read_obj_numbers(std::string_view text, const std::string& name) {
    ObjNumbers out;
    std::size_t pos = 0, line_number = 0;
    float values[8];
    while (pos < text.size()) {
        // Lines end at "\n", "\r\n" or "\r", as tinyobjloader splits them.
        std::size_t end = text.find_first_of("\r\n", pos);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(pos, end - pos);
        pos = end + ((end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n') ? 2 : 1);
        ++line_number;

        std::size_t i = line.find_first_not_of(" \t");
        if (i == std::string_view::npos || line[i] != 'v') continue;
        char kind = ' ';
        if (i + 1 < line.size() && (line[i + 1] == 't' || line[i + 1] == 'n')) kind = line[++i];
        if (i + 1 >= line.size() || (line[i + 1] != ' ' && line[i + 1] != '\t')) continue;  // e.g. "vp", "vw"
        ++i;

        int count = 0;
        while (count < 8) {
            i = line.find_first_not_of(" \t", i);
            if (i == std::string_view::npos || line[i] == '#') break;
            std::size_t token_end = line.find_first_of(" \t", i);
            if (token_end == std::string_view::npos) token_end = line.size();
            const std::string_view token = line.substr(i, token_end - i);
            if (!parse_float_token(token, values[count]))
                throw MeshFileError(name + ": line " + std::to_string(line_number) + ": bad number '" +
                                    std::string(token) + "'");
            ++count;
            i = token_end;
        }
        const auto too_few = [&](const char* what) {
            return MeshFileError(name + ": line " + std::to_string(line_number) + ": " + what);
        };
        if (kind == ' ') {
            if (count < 3) throw too_few("a vertex needs x, y and z");
            // "v x y z [w]" or "v x y z r g b": w is ignored (scene-format.md).
            out.positions.emplace_back(values[0], values[1], values[2], 1.0f);
            const bool colored = count >= 6;
            out.colors.push_back(colored ? glm::vec4(values[3], values[4], values[5], 1.0f) : glm::vec4(1.0f));
            out.any_color = out.any_color || colored;
        } else if (kind == 'n') {
            if (count < 3) throw too_few("a normal needs x, y and z");
            out.normals.emplace_back(values[0], values[1], values[2]);
        } else {
            if (count < 1) throw too_few("a texture coordinate needs u");
            out.texcoords.emplace_back(values[0], count >= 2 ? values[1] : 0.0f);
        }
    }
    if (!out.any_color) out.colors.clear();
    return out;
}

}  // namespace

SourceMesh read_obj(std::string_view text, const std::string& name) {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warn, err;
    ViewStreamBuf buffer(text);
    std::istream stream(&buffer);
    // No material reader: mtllib lines are ignored (the format has no use
    // for them). No triangulation: polygons are fanned here, from corner 0.
    const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream, nullptr,
                                     /*triangulate=*/false, /*default_vcols_fallback=*/false);
    if (!ok) throw MeshFileError(name + ": malformed OBJ: " + err);
    // tinyobjloader drops faces of fewer than 3 corners with only a warning.
    if (warn.find("Degenerated face") != std::string::npos)
        throw MeshFileError(name + ": a face has fewer than 3 vertices");

    ObjNumbers numbers = read_obj_numbers(text, name);
    if (numbers.positions.size() * 3 != attrib.vertices.size() || numbers.normals.size() * 3 != attrib.normals.size() ||
        numbers.texcoords.size() * 2 != attrib.texcoords.size())
        throw MeshFileError(name + ": OBJ v/vt/vn line counts disagree with tinyobjloader's");

    SourceMesh m;
    m.per_corner_attributes = true;
    m.positions = std::move(numbers.positions);
    m.colors = std::move(numbers.colors);
    m.normals = std::move(numbers.normals);
    m.texcoords = std::move(numbers.texcoords);

    std::vector<std::uint32_t> face_v, face_vt, face_vn;
    std::vector<std::uint32_t> corner_vt, corner_vn;
    bool any_vt = false, all_vt = true, any_vn = false, all_vn = true;
    std::size_t face_number = 0;
    const auto check = [&](int index, std::size_t count, const char* what) -> std::uint32_t {
        if (index < 0 || static_cast<std::size_t>(index) >= count)
            throw MeshFileError(name + ": face " + std::to_string(face_number) + " references " + what + " " +
                                std::to_string(static_cast<long long>(index) + 1) + ", but the file has " +
                                std::to_string(count));
        return static_cast<std::uint32_t>(index);
    };
    for (const tinyobj::shape_t& shape : shapes) {
        const tinyobj::mesh_t& mesh = shape.mesh;
        std::size_t offset = 0;
        for (unsigned char corners_in_face : mesh.num_face_vertices) offset += corners_in_face;
        // num_face_vertices is an unsigned char: a longer polygon wraps.
        if (offset != mesh.indices.size()) throw MeshFileError(name + ": a face has more than 255 vertices");
        offset = 0;
        for (unsigned char corners_in_face : mesh.num_face_vertices) {
            ++face_number;
            face_v.clear();
            face_vt.clear();
            face_vn.clear();
            for (std::size_t k = 0; k < corners_in_face; ++k) {
                const tinyobj::index_t& idx = mesh.indices[offset + k];
                face_v.push_back(check(idx.vertex_index, m.positions.size(), "vertex"));
                const bool has_vt = idx.texcoord_index != -1, has_vn = idx.normal_index != -1;
                any_vt = any_vt || has_vt;
                all_vt = all_vt && has_vt;
                any_vn = any_vn || has_vn;
                all_vn = all_vn && has_vn;
                face_vt.push_back(has_vt ? check(idx.texcoord_index, m.texcoords.size(), "texture coordinate")
                                         : kNoIndex);
                face_vn.push_back(has_vn ? check(idx.normal_index, m.normals.size(), "normal") : kNoIndex);
            }
            offset += corners_in_face;
            append_fan_triangles(face_v.data(), face_v.size(), m.corners);
            append_fan_triangles(face_vt.data(), face_vt.size(), corner_vt);
            append_fan_triangles(face_vn.data(), face_vn.size(), corner_vn);
        }
    }
    // Normals and texture coordinates count only if every corner has one.
    if (any_vn && all_vn) m.normal_of_corner = std::move(corner_vn);
    if (any_vt && all_vt) m.texcoord_of_corner = std::move(corner_vt);
    m.some_corners_lack_normals = any_vn && !all_vn;
    m.some_corners_lack_texcoords = any_vt && !all_vt;
    return m;
}

}  // namespace tessera::scene::detail
