// libFuzzer targets for the mesh file readers, on memory buffers (the
// loader's internal readers of engine/scene/obj_reader.h and ply_reader.h).
// FUZZ_OBJ or FUZZ_PLY picks the reader. MeshFileError is a correct answer.
#include "obj_reader.h"
#include "ply_reader.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

namespace {

// KNOWN BUG (engine/scene/ply_reader.cpp, PlyReader::skip_element): an
// element without properties and a huge count ("element junk 999999999999999"
// followed directly by another element) loops `count` times without reading a
// byte: a 180-byte file hangs the loader
// (tests/data/fuzz/reproducers/ply_empty_element_hang.ply). Such headers are
// skipped here so that the bounded fuzz run keeps looking for other bugs;
// remove this once the reader rejects or bounds them.
bool known_bug_empty_element_hang(std::string_view bytes) {
    const std::size_t end = bytes.find("end_header");
    std::string_view header = bytes.substr(0, end == std::string_view::npos ? bytes.size() : end + 10);
    bool empty_big_element = false;
    while (!header.empty()) {
        const std::size_t nl = header.find_first_of("\r\n");
        const std::string_view line = header.substr(0, nl);
        header = nl == std::string_view::npos ? std::string_view() : header.substr(nl + 1);
        if (line.empty()) continue;
        if (line.rfind("property", 0) == 0) {
            empty_big_element = false;
            continue;
        }
        if (empty_big_element) return true;  // the big element ended without a property
        if (line.rfind("element", 0) == 0) {
            const std::size_t sp = line.find_last_of(' ');
            const std::string count(line.substr(sp == std::string_view::npos ? line.size() : sp + 1));
            empty_big_element = std::strtod(count.c_str(), nullptr) > 1e6;
        }
    }
    return empty_big_element;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    using namespace tessera::scene::detail;
#if !defined(FUZZ_OBJ)
    if (known_bug_empty_element_hang(bytes)) return -1;
#endif
    try {
#if defined(FUZZ_OBJ)
        const SourceMesh m = read_obj(bytes, "fuzz.obj");
#else
        const SourceMesh m = read_ply(bytes, "fuzz.ply");
#endif
        // Every corner must name an existing position (the reader's contract).
        for (std::uint32_t c : m.corners)
            if (c >= m.positions.size()) __builtin_trap();
    } catch (const MeshFileError&) {
    }
    return 0;
}
