// JSON reading for the scene loader: strict parsing (duplicate keys are
// errors), and typed accessors that report errors by JSON path.
//
// Every error is a SceneError whose message starts with the JSON path of the
// offending value ("objects[2].material.shininess: must be ...").
#pragma once

#include <tessera/scene/scene.h>

#include <nlohmann/json.hpp>

#include <glm/glm.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tessera::scene::detail {

// ordered_json keeps the document's key order, so "unknown key" errors name
// the first offending key as written.
using Json = nlohmann::ordered_json;

// Parses `text`; `source_name` (usually the file name) prefixes syntax
// errors, which carry the line and column. Duplicate keys are errors naming
// their JSON path.
Json parse_json_text(std::string_view text, const std::string& source_name);

[[noreturn]] void fail(const std::string& path, const std::string& message);

// Path of the root value, as printed in messages.
inline constexpr const char* kRootPath = "(root)";
std::string member_path(const std::string& parent, std::string_view key);
std::string element_path(const std::string& parent, std::size_t index);

// A JSON value and the path that names it in error messages.
struct Value {
    const Json* json = nullptr;
    std::string path;

    const Json& operator*() const { return *json; }
    const Json* operator->() const { return json; }
    Value member(std::string_view key) const;  // json must be an object holding key
    Value element(std::size_t index) const;    // json must be an array
};

// An object whose keys are checked, at construction, against the allowed
// ones: a key not in `allowed` is an error.
class ObjectReader {
public:
    ObjectReader(const Value& value, std::initializer_list<std::string_view> allowed);

    const std::string& path() const { return value_.path; }
    bool has(std::string_view key) const;
    std::optional<Value> find(std::string_view key) const;
    Value require(std::string_view key) const;  // error if missing

    // Typed shortcuts: the default when the key is missing.
    bool get_bool(std::string_view key, bool fallback) const;
    double get_number(std::string_view key, double fallback) const;  // any finite number
    glm::vec4 get_color(std::string_view key, glm::vec4 fallback) const;

private:
    Value value_;
};

// Typed conversions; each reports a wrong type or value at v.path.
bool as_bool(const Value& v);
const std::string& as_string(const Value& v);
double as_number(const Value& v);  // finite
double as_number_in(const Value& v, double lo, double hi);  // finite, lo <= x <= hi
double as_number_at_least(const Value& v, double lo);       // finite, x >= lo
double as_positive_number(const Value& v);                  // finite, x > 0
long long as_integer_in(const Value& v, long long lo, long long hi);
const Json::array_t& as_array(const Value& v);
const Json::array_t& as_array_of_size(const Value& v, std::size_t size, const char* what);
glm::vec4 as_color(const Value& v);    // 4 finite numbers
glm::dvec2 as_dvec2(const Value& v);   // 2 finite numbers
glm::dvec3 as_dvec3(const Value& v);   // 3 finite numbers
glm::dvec4 as_dvec4(const Value& v);   // 4 finite numbers
glm::dmat4 as_matrix(const Value& v);  // 16 finite numbers, column-major

// Enumerations given by their names in the format.
template <class E>
using EnumNames = std::initializer_list<std::pair<std::string_view, E>>;

std::string quoted_list(const std::vector<std::string_view>& names);

template <class E>
E as_enum(const Value& v, EnumNames<E> names) {
    std::vector<std::string_view> all;
    if (v->is_string()) {
        const std::string& s = v->template get_ref<const std::string&>();
        for (const auto& [name, e] : names)
            if (name == s) return e;
    }
    for (const auto& [name, e] : names) all.push_back(name);
    fail(v.path, "must be one of " + quoted_list(all));
}

template <class E>
E get_enum(const ObjectReader& obj, std::string_view key, EnumNames<E> names, E fallback) {
    const std::optional<Value> v = obj.find(key);
    return v ? as_enum(*v, names) : fallback;
}

// The comparison names shared by depth_func and alpha_test.func.
CompareFunc as_compare_func(const Value& v);

// Number formatting for messages: shortest form that reads back the same.
std::string format_number(double x);

}  // namespace tessera::scene::detail
