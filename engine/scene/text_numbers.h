// Number tokens of text mesh files (OBJ, ASCII PLY).
#pragma once

#include <charconv>
#include <cstdlib>
#include <string>
#include <string_view>

namespace tessera::scene::detail {

// Parses a whole token as a float, rounded once from its decimal value.
// Accepts a leading '+', "nan" and "inf" (non-finite coordinates are not
// errors: the engine drops such triangles). A value beyond float's range
// becomes +-infinity (or zero / a denormal), as strtof rounds it.
inline bool parse_float_token(std::string_view token, float& out) {
    const char* first = token.data();
    const char* last = token.data() + token.size();
    if (last - first > 1 && *first == '+') ++first;  // from_chars takes no '+'
    const auto r = std::from_chars(first, last, out);
    if (r.ptr != last || first == last) return false;
    if (r.ec == std::errc()) return true;
    if (r.ec != std::errc::result_out_of_range) return false;
    // from_chars leaves `out` unchanged out of range; strtof rounds to
    // infinity or to a denormal / zero. The token is known to be well formed.
    const std::string copy(first, last);
    out = std::strtof(copy.c_str(), nullptr);
    return true;
}

}  // namespace tessera::scene::detail
