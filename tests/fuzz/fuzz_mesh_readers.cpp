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

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    using namespace tessera::scene::detail;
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
