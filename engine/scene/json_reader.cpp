#include "json_reader.h"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <unordered_set>

namespace tessera::scene::detail {

void fail(const std::string& path, const std::string& message) {
    throw SceneError((path.empty() ? std::string(kRootPath) : path) + ": " + message);
}

std::string member_path(const std::string& parent, std::string_view key) {
    if (parent.empty()) return std::string(key);
    std::string p = parent;
    p += '.';
    p += key;
    return p;
}

std::string element_path(const std::string& parent, std::size_t index) {
    return parent + "[" + std::to_string(index) + "]";
}

std::string format_number(double x) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, x);
    return std::string(buf, r.ptr);
}

std::string quoted_list(const std::vector<std::string_view>& names) {
    std::string s;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) s += (i + 1 == names.size()) ? " or " : ", ";
        s += '"';
        s += names[i];
        s += '"';
    }
    return s;
}

namespace {

// nlohmann's parser keeps the last of duplicate keys silently; this parser
// callback sees every key and tracks where it is, so a duplicate is reported
// with its JSON path. (The callback keeps every value: it always returns true.)
class DuplicateKeyCheck {
public:
    bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, Json& parsed) {
        using E = nlohmann::json::parse_event_t;
        switch (event) {
        case E::object_start:
            begin_element();
            stack_.push_back(Container{false});
            break;
        case E::array_start:
            begin_element();
            stack_.push_back(Container{true});
            break;
        case E::object_end:
        case E::array_end:
            stack_.pop_back();
            break;
        case E::key: {
            Container& top = stack_.back();
            std::string key = parsed.get<std::string>();
            if (!top.keys.insert(key).second) fail(member_path(container_path(), key), "duplicate key");
            top.key = std::move(key);
            break;
        }
        case E::value:
            begin_element();
            break;
        }
        return true;
    }

private:
    struct Container {
        bool is_array = false;
        std::size_t next_index = 0;  // arrays: index of the next element
        std::string key;             // objects: the member being parsed
        std::unordered_set<std::string> keys;
    };

    // A value starts: inside an array, it is the next element.
    void begin_element() {
        if (!stack_.empty() && stack_.back().is_array) ++stack_.back().next_index;
    }

    // Path of the innermost open container.
    std::string container_path() const {
        std::string p;
        for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {
            const Container& c = stack_[i];
            p = c.is_array ? element_path(p, c.next_index - 1) : member_path(p, c.key);
        }
        return p;
    }

    std::vector<Container> stack_;
};

// nlohmann's messages look like "[json.exception.parse_error.101] parse
// error at line 2, column 7: syntax error ..."; keep what follows the tag.
std::string without_exception_tag(const std::string& what) {
    const std::size_t close = what.find("] ");
    std::string s = (what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) ? what.substr(close + 2)
                                                                                            : what;
    const std::string parse_error_at = "parse error at ";
    if (s.rfind(parse_error_at, 0) == 0) s = "at " + s.substr(parse_error_at.size());
    return s;
}

}  // namespace

Json parse_json_text(std::string_view text, const std::string& source_name) {
    DuplicateKeyCheck check;
    const Json::parser_callback_t callback = [&check](int depth, nlohmann::json::parse_event_t event,
                                                      Json& parsed) { return check(depth, event, parsed); };
    try {
        return Json::parse(text.begin(), text.end(), callback, /*allow_exceptions=*/true,
                           /*ignore_comments=*/false);
    } catch (const Json::parse_error& e) {
        throw SceneError(source_name + ": malformed JSON " + without_exception_tag(e.what()));
    } catch (const Json::exception& e) {  // e.g. a number too large for a double
        throw SceneError(source_name + ": malformed JSON: " + without_exception_tag(e.what()));
    }
}

Value Value::member(std::string_view key) const {
    return Value{&json->at(std::string(key)), member_path(path, key)};
}

Value Value::element(std::size_t index) const { return Value{&json->at(index), element_path(path, index)}; }

ObjectReader::ObjectReader(const Value& value, std::initializer_list<std::string_view> allowed) : value_(value) {
    if (!value->is_object()) fail(value.path, "must be an object");
    for (const auto& [key, member] : value->items()) {
        bool known = false;
        for (std::string_view a : allowed) known = known || (a == key);
        if (!known) {
            std::vector<std::string_view> names(allowed);
            fail(member_path(value.path, key), names.empty() ? "unknown key (this object takes no keys)"
                                                             : "unknown key (expected " + quoted_list(names) + ")");
        }
    }
}

bool ObjectReader::has(std::string_view key) const { return value_->contains(std::string(key)); }

std::optional<Value> ObjectReader::find(std::string_view key) const {
    const auto it = value_->find(std::string(key));
    if (it == value_->end()) return std::nullopt;
    return Value{&*it, member_path(value_.path, key)};
}

Value ObjectReader::require(std::string_view key) const {
    std::optional<Value> v = find(key);
    if (!v) fail(member_path(value_.path, key), "missing (required)");
    return *v;
}

bool ObjectReader::get_bool(std::string_view key, bool fallback) const {
    const std::optional<Value> v = find(key);
    return v ? as_bool(*v) : fallback;
}

double ObjectReader::get_number(std::string_view key, double fallback) const {
    const std::optional<Value> v = find(key);
    return v ? as_number(*v) : fallback;
}

glm::vec4 ObjectReader::get_color(std::string_view key, glm::vec4 fallback) const {
    const std::optional<Value> v = find(key);
    return v ? as_color(*v) : fallback;
}

bool as_bool(const Value& v) {
    if (!v->is_boolean()) fail(v.path, "must be true or false");
    return v->get<bool>();
}

const std::string& as_string(const Value& v) {
    if (!v->is_string()) fail(v.path, "must be a string");
    return v->get_ref<const std::string&>();
}

double as_number(const Value& v) {
    if (!v->is_number()) fail(v.path, "must be a finite number");
    const double x = v->get<double>();
    if (!std::isfinite(x)) fail(v.path, "must be a finite number");
    return x;
}

double as_number_in(const Value& v, double lo, double hi) {
    const std::string message = "must be a finite number in [" + format_number(lo) + ", " + format_number(hi) + "]";
    if (!v->is_number()) fail(v.path, message);
    const double x = v->get<double>();
    if (!(x >= lo && x <= hi)) fail(v.path, message);  // also rejects NaN
    return x;
}

double as_number_at_least(const Value& v, double lo) {
    const std::string message = "must be a finite number >= " + format_number(lo);
    if (!v->is_number()) fail(v.path, message);
    const double x = v->get<double>();
    if (!(x >= lo) || !std::isfinite(x)) fail(v.path, message);
    return x;
}

double as_positive_number(const Value& v) {
    if (!v->is_number()) fail(v.path, "must be a finite number > 0");
    const double x = v->get<double>();
    if (!(x > 0) || !std::isfinite(x)) fail(v.path, "must be a finite number > 0");
    return x;
}

long long as_integer_in(const Value& v, long long lo, long long hi) {
    const std::string message = hi == std::numeric_limits<long long>::max()
                                    ? "must be an integer >= " + std::to_string(lo)
                                    : "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    const Json& j = *v;
    if (j.is_number_integer() && !j.is_number_unsigned()) {
        const long long x = j.get<long long>();
        if (x < lo || x > hi) fail(v.path, message);
        return x;
    }
    if (j.is_number_unsigned()) {
        const unsigned long long x = j.get<unsigned long long>();
        if (hi < 0 || x > static_cast<unsigned long long>(hi)) fail(v.path, message);
        const long long s = static_cast<long long>(x);
        if (s < lo) fail(v.path, message);
        return s;
    }
    if (j.is_number_float()) {
        // 64.0 is accepted as the integer 64; 64.5 is not an integer.
        const double x = j.get<double>();
        if (!std::isfinite(x) || std::floor(x) != x) fail(v.path, message);
        if (x < static_cast<double>(lo) || x > static_cast<double>(hi)) fail(v.path, message);
        return static_cast<long long>(x);
    }
    fail(v.path, message);
}

const Json::array_t& as_array(const Value& v) {
    if (!v->is_array()) fail(v.path, "must be an array");
    return v->get_ref<const Json::array_t&>();
}

const Json::array_t& as_array_of_size(const Value& v, std::size_t size, const char* what) {
    if (!v->is_array() || v->size() != size) fail(v.path, std::string("must be an array of ") + what);
    return v->get_ref<const Json::array_t&>();
}

namespace {

template <int N>
glm::vec<N, double> as_dvec(const Value& v, const char* what) {
    as_array_of_size(v, N, what);
    glm::vec<N, double> r;
    for (int i = 0; i < N; ++i) r[i] = as_number(v.element(static_cast<std::size_t>(i)));
    return r;
}

}  // namespace

glm::vec4 as_color(const Value& v) { return glm::vec4(as_dvec<4>(v, "4 finite numbers (RGBA)")); }
glm::dvec2 as_dvec2(const Value& v) { return as_dvec<2>(v, "2 finite numbers"); }
glm::dvec3 as_dvec3(const Value& v) { return as_dvec<3>(v, "3 finite numbers"); }
glm::dvec4 as_dvec4(const Value& v) { return as_dvec<4>(v, "4 finite numbers"); }

glm::dmat4 as_matrix(const Value& v) {
    as_array_of_size(v, 16, "16 finite numbers (a column-major matrix)");
    glm::dmat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = as_number(v.element(static_cast<std::size_t>(i)));
    return m;
}

CompareFunc as_compare_func(const Value& v) {
    return as_enum<CompareFunc>(v, {{"never", CompareFunc::Never},
                                    {"less", CompareFunc::Less},
                                    {"equal", CompareFunc::Equal},
                                    {"lequal", CompareFunc::LEqual},
                                    {"greater", CompareFunc::Greater},
                                    {"notequal", CompareFunc::NotEqual},
                                    {"gequal", CompareFunc::GEqual},
                                    {"always", CompareFunc::Always}});
}

}  // namespace tessera::scene::detail
