#include "ply_reader.h"

#include "text_numbers.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

namespace tessera::scene::detail {

namespace {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class Format { Ascii, BinaryLittleEndian, BinaryBigEndian };

std::optional<Type> type_from_name(std::string_view s) {
    if (s == "char" || s == "int8") return Type::Int8;
    if (s == "uchar" || s == "uint8") return Type::UInt8;
    if (s == "short" || s == "int16") return Type::Int16;
    if (s == "ushort" || s == "uint16") return Type::UInt16;
    if (s == "int" || s == "int32") return Type::Int32;
    if (s == "uint" || s == "uint32") return Type::UInt32;
    if (s == "float" || s == "float32") return Type::Float32;
    if (s == "double" || s == "float64") return Type::Float64;
    return std::nullopt;
}

std::size_t type_size(Type t) {
    switch (t) {
    case Type::Int8: case Type::UInt8: return 1;
    case Type::Int16: case Type::UInt16: return 2;
    case Type::Int32: case Type::UInt32: case Type::Float32: return 4;
    case Type::Float64: return 8;
    }
    return 1;
}

bool is_float(Type t) { return t == Type::Float32 || t == Type::Float64; }

// Largest value of an integer type: integer colors are normalized by it
// (uchar 255 -> 1).
double integer_max(Type t) {
    switch (t) {
    case Type::Int8: return 127;
    case Type::UInt8: return 255;
    case Type::Int16: return 32767;
    case Type::UInt16: return 65535;
    case Type::Int32: return 2147483647.0;
    case Type::UInt32: return 4294967295.0;
    default: return 1;
    }
}

struct Property {
    std::string name;
    bool is_list = false;
    Type count_type = Type::UInt8;  // lists only
    Type type = Type::Float32;
};

struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<Property> properties;
};

struct Header {
    Format format = Format::Ascii;
    std::vector<Element> elements;
    std::size_t body_offset = 0;
};

std::vector<std::string_view> split_words(std::string_view line) {
    std::vector<std::string_view> words;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        const std::size_t start = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        if (i > start) words.push_back(line.substr(start, i - start));
    }
    return words;
}

Header parse_header(std::string_view bytes, const std::string& name) {
    const auto bad = [&name](const std::string& why) -> MeshFileError {
        return MeshFileError(name + ": malformed PLY header: " + why);
    };
    Header h;
    std::size_t pos = 0, line_number = 0;
    bool have_format = false;
    for (;;) {
        const std::size_t eol = bytes.find('\n', pos);
        if (eol == std::string_view::npos) throw bad("no end_header line");
        const std::string_view line = bytes.substr(pos, eol - pos);
        pos = eol + 1;
        ++line_number;
        const std::vector<std::string_view> w = split_words(line);
        const std::string where = "line " + std::to_string(line_number) + ": ";
        if (line_number == 1) {
            if (w.size() != 1 || w[0] != "ply") throw MeshFileError(name + ": not a PLY file (no 'ply' first line)");
            continue;
        }
        if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
        if (w[0] == "end_header") break;
        if (w[0] == "format") {
            if (w.size() != 3) throw bad(where + "expected 'format <type> 1.0'");
            if (w[1] == "ascii") h.format = Format::Ascii;
            else if (w[1] == "binary_little_endian") h.format = Format::BinaryLittleEndian;
            else if (w[1] == "binary_big_endian") h.format = Format::BinaryBigEndian;
            else throw bad(where + "unknown format '" + std::string(w[1]) + "'");
            have_format = true;
        } else if (w[0] == "element") {
            unsigned long long count = 0;
            if (w.size() != 3 || std::from_chars(w[2].data(), w[2].data() + w[2].size(), count).ptr !=
                                     w[2].data() + w[2].size())
                throw bad(where + "expected 'element <name> <count>'");
            h.elements.push_back(Element{std::string(w[1]), static_cast<std::size_t>(count), {}});
        } else if (w[0] == "property") {
            if (h.elements.empty()) throw bad(where + "property before any element");
            Property p;
            if (w.size() == 5 && w[1] == "list") {
                const auto ct = type_from_name(w[2]), t = type_from_name(w[3]);
                if (!ct || !t || is_float(*ct)) throw bad(where + "bad list property types");
                p = Property{std::string(w[4]), true, *ct, *t};
            } else if (w.size() == 3) {
                const auto t = type_from_name(w[1]);
                if (!t) throw bad(where + "unknown property type '" + std::string(w[1]) + "'");
                p = Property{std::string(w[2]), false, Type::UInt8, *t};
            } else {
                throw bad(where + "expected 'property <type> <name>' or 'property list <type> <type> <name>'");
            }
            h.elements.back().properties.push_back(std::move(p));
        } else {
            throw bad(where + "unexpected '" + std::string(w[0]) + "'");
        }
    }
    if (!have_format) throw bad("no format line");
    h.body_offset = pos;
    return h;
}

// Reads the body's values one at a time, as doubles (every PLY type fits
// exactly), checking every read against the end of the data.
class BodyReader {
public:
    BodyReader(std::string_view body, Format format, const std::string& name)
        : body_(body), format_(format), name_(name) {}

    // `what` says where we are, for the truncation message.
    double read(Type t, const char* what, std::size_t index) {
        return format_ == Format::Ascii ? read_ascii(t, what, index) : read_binary(t, what, index);
    }
    std::size_t remaining() const { return body_.size() - pos_; }

private:
    [[noreturn]] void truncated(const char* what, std::size_t index) const {
        throw MeshFileError(name_ + ": truncated PLY data (in " + what + " " + std::to_string(index) + ")");
    }

    double read_binary(Type t, const char* what, std::size_t index) {
        const std::size_t n = type_size(t);
        if (remaining() < n) truncated(what, index);
        unsigned char b[8];
        std::memcpy(b, body_.data() + pos_, n);
        pos_ += n;
        const bool file_little = format_ == Format::BinaryLittleEndian;
        if (file_little != (std::endian::native == std::endian::little)) std::reverse(b, b + n);
        switch (t) {
        case Type::Int8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
        case Type::UInt8: return b[0];
        case Type::Int16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
        case Type::UInt16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
        case Type::Int32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
        case Type::UInt32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
        case Type::Float32: { float v; std::memcpy(&v, b, 4); return v; }
        case Type::Float64: { double v; std::memcpy(&v, b, 8); return v; }
        }
        return 0;
    }

    double read_ascii(Type t, const char* what, std::size_t index) {
        while (pos_ < body_.size() && is_space(body_[pos_])) ++pos_;
        if (pos_ == body_.size()) truncated(what, index);
        const char* first = body_.data() + pos_;
        std::size_t end = pos_;
        while (end < body_.size() && !is_space(body_[end])) ++end;
        const char* last = body_.data() + end;
        pos_ = end;
        const std::string_view token(first, static_cast<std::size_t>(last - first));
        const char* digits = (*first == '+' && last - first > 1) ? first + 1 : first;  // from_chars takes no '+'
        if (t == Type::Float32) {
            // Rounded once, from the decimal to float; "nan" and "inf" are
            // accepted (the engine drops such triangles).
            float f = 0;
            if (parse_float_token(token, f)) return f;
        } else if (t == Type::Float64) {
            double d = 0;
            const auto r = std::from_chars(digits, last, d);
            if (r.ec == std::errc() && r.ptr == last) return d;
        } else {
            long long i = 0;
            const auto r = std::from_chars(digits, last, i);
            if (r.ec == std::errc() && r.ptr == last) return static_cast<double>(i);
        }
        throw MeshFileError(name_ + ": bad PLY number '" + std::string(first, last) + "' (in " + what + " " +
                            std::to_string(index) + ")");
    }

    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

    std::string_view body_;
    std::size_t pos_ = 0;
    Format format_;
    const std::string& name_;
};

// A vertex index read from an integer property. Values beyond int64 (only
// possible from ASCII) become "out of range" instead of an undefined cast.
std::int64_t as_index(double v) {
    return (v > -9e18 && v < 9e18) ? static_cast<std::int64_t>(v) : std::numeric_limits<std::int64_t>::max();
}

struct VertexLayout {
    int x = -1, y = -1, z = -1, nx = -1, ny = -1, nz = -1, red = -1, green = -1, blue = -1, alpha = -1;
};

VertexLayout vertex_layout(const Element& e, const std::string& name) {
    VertexLayout l;
    for (std::size_t i = 0; i < e.properties.size(); ++i) {
        const Property& p = e.properties[i];
        int* slot = p.name == "x" ? &l.x : p.name == "y" ? &l.y : p.name == "z" ? &l.z
                  : p.name == "nx" ? &l.nx : p.name == "ny" ? &l.ny : p.name == "nz" ? &l.nz
                  : p.name == "red" ? &l.red : p.name == "green" ? &l.green : p.name == "blue" ? &l.blue
                  : p.name == "alpha" ? &l.alpha : nullptr;
        if (!slot) continue;
        if (p.is_list) throw MeshFileError(name + ": PLY vertex property '" + p.name + "' must not be a list");
        *slot = static_cast<int>(i);
    }
    if (l.x < 0 || l.y < 0 || l.z < 0) throw MeshFileError(name + ": PLY vertices need x, y and z");
    const int normals = (l.nx >= 0) + (l.ny >= 0) + (l.nz >= 0);
    if (normals != 0 && normals != 3) throw MeshFileError(name + ": PLY vertices have some of nx, ny, nz but not all");
    const int colors = (l.red >= 0) + (l.green >= 0) + (l.blue >= 0);
    if (colors != 0 && colors != 3)
        throw MeshFileError(name + ": PLY vertices have some of red, green, blue but not all");
    return l;
}

class PlyReader {
public:
    PlyReader(std::string_view bytes, const std::string& name)
        : name_(name), header_(parse_header(bytes, name)),
          body_(bytes.substr(header_.body_offset), header_.format, name) {}

    SourceMesh read() {
        const Element* vertex = nullptr;
        for (const Element& e : header_.elements)
            if (e.name == "vertex") vertex = &e;
        if (!vertex) throw MeshFileError(name_ + ": PLY file has no vertex element");
        vertex_count_ = vertex->count;

        for (const Element& e : header_.elements) {
            if (&e == vertex) read_vertices(e);
            else if (e.name == "face") read_polygons(e, "vertex_indices", "vertex_index", false);
            else if (e.name == "tristrips") read_polygons(e, "vertex_indices", "vertex_index", true);
            else skip_element(e);
        }
        return std::move(mesh_);
    }

private:
    // Never reserve more than the data could hold: a lying header must not
    // allocate gigabytes before the truncation is found.
    std::size_t plausible(std::size_t count) const { return std::min(count, body_.remaining() + 1); }

    void read_vertices(const Element& e) {
        const VertexLayout l = vertex_layout(e, name_);
        mesh_.positions.reserve(plausible(e.count));
        if (l.nx >= 0) mesh_.normals.reserve(plausible(e.count));
        if (l.red >= 0) mesh_.colors.reserve(plausible(e.count));
        std::vector<double> values(e.properties.size());
        for (std::size_t v = 0; v < e.count; ++v) {
            for (std::size_t i = 0; i < e.properties.size(); ++i) {
                const Property& p = e.properties[i];
                if (p.is_list) skip_list(p, "vertex", v);
                else values[i] = body_.read(p.type, "vertex", v);
            }
            const auto f = [&](int i) { return static_cast<float>(values[static_cast<std::size_t>(i)]); };
            mesh_.positions.emplace_back(f(l.x), f(l.y), f(l.z), 1.0f);
            if (l.nx >= 0) mesh_.normals.emplace_back(f(l.nx), f(l.ny), f(l.nz));
            if (l.red >= 0) {
                const auto channel = [&](int i) {
                    const Type t = e.properties[static_cast<std::size_t>(i)].type;
                    const double x = values[static_cast<std::size_t>(i)];
                    return static_cast<float>(is_float(t) ? x : x / integer_max(t));
                };
                mesh_.colors.emplace_back(channel(l.red), channel(l.green), channel(l.blue),
                                          l.alpha >= 0 ? channel(l.alpha) : 1.0f);
            }
        }
    }

    // `face`: each list is a polygon; `tristrips`: each list is a sequence
    // of strips separated by -1.
    void read_polygons(const Element& e, const char* list_name, const char* alt_name, bool strips) {
        const char* what = strips ? "tristrip" : "face";
        int list = -1;
        for (std::size_t i = 0; i < e.properties.size(); ++i)
            if (e.properties[i].is_list && (e.properties[i].name == list_name || e.properties[i].name == alt_name))
                list = static_cast<int>(i);
        if (list < 0)
            throw MeshFileError(name_ + ": PLY element '" + e.name + "' has no list property '" + list_name + "'");
        if (is_float(e.properties[static_cast<std::size_t>(list)].type))
            throw MeshFileError(name_ + ": PLY vertex indices of '" + e.name + "' must have an integer type");
        std::vector<std::uint32_t> sequence;
        for (std::size_t f = 0; f < e.count; ++f) {
            for (std::size_t i = 0; i < e.properties.size(); ++i) {
                const Property& p = e.properties[i];
                if (static_cast<int>(i) != list) {
                    if (p.is_list) skip_list(p, what, f);
                    else body_.read(p.type, what, f);
                    continue;
                }
                const std::size_t n = list_count(p, what, f);
                sequence.clear();
                sequence.reserve(plausible(n));
                for (std::size_t k = 0; k < n; ++k) {
                    const std::int64_t index = as_index(body_.read(p.type, what, f));
                    if (strips && index == -1) {
                        append_strip_triangles(sequence.data(), sequence.size(), mesh_.corners);
                        sequence.clear();
                        continue;
                    }
                    if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count_)
                        throw MeshFileError(name_ + ": " + what + " " + std::to_string(f) + " references vertex " +
                                            std::to_string(index) + ", but the file has " +
                                            std::to_string(vertex_count_) + " vertices");
                    sequence.push_back(static_cast<std::uint32_t>(index));
                }
                if (strips) {
                    append_strip_triangles(sequence.data(), sequence.size(), mesh_.corners);
                } else {
                    if (sequence.size() < 3)
                        throw MeshFileError(name_ + ": face " + std::to_string(f) + " has " +
                                            std::to_string(sequence.size()) + " vertices (at least 3 needed)");
                    append_fan_triangles(sequence.data(), sequence.size(), mesh_.corners);
                }
            }
        }
    }

    std::size_t list_count(const Property& p, const char* what, std::size_t index) {
        const double n = body_.read(p.count_type, what, index);  // an integer type (checked in the header)
        if (n < 0) throw MeshFileError(name_ + ": negative PLY list length in " + what + " " + std::to_string(index));
        return static_cast<std::size_t>(n);
    }

    void skip_list(const Property& p, const char* what, std::size_t index) {
        const std::size_t n = list_count(p, what, index);
        for (std::size_t k = 0; k < n; ++k) body_.read(p.type, what, index);
    }

    void skip_element(const Element& e) {
        // An element without properties has no bytes to skip, whatever its
        // count (a count of 1e15 must not loop 1e15 times: found by fuzzing).
        if (e.properties.empty()) return;
        for (std::size_t i = 0; i < e.count; ++i)
            for (const Property& p : e.properties) {
                if (p.is_list) skip_list(p, e.name.c_str(), i);
                else body_.read(p.type, e.name.c_str(), i);
            }
    }

    const std::string& name_;
    Header header_;
    BodyReader body_;
    std::size_t vertex_count_ = 0;
    SourceMesh mesh_;
};

}  // namespace

SourceMesh read_ply(std::string_view bytes, const std::string& name) { return PlyReader(bytes, name).read(); }

}  // namespace tessera::scene::detail
