// libFuzzer target: arbitrary bytes as a tessera-scene/1 document. Any
// SceneError is a correct answer; a crash, a sanitizer report, a hang or an
// exception of another type is a bug of the loader.
#include <tessera/scene/scene.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view json(reinterpret_cast<const char*>(data), size);
    // Mesh and texture paths resolve in an empty folder; device files would
    // only measure how long /dev/zero is.
    for (std::string_view banned : {"/dev", "/proc", "/sys"})
        if (json.find(banned) != std::string_view::npos) return -1;
    static const std::filesystem::path empty_dir = [] {
        auto d = std::filesystem::temp_directory_path() / "tessera_fuzz_scene_empty";
        std::filesystem::create_directories(d);
        return d;
    }();
    try {
        const tessera::scene::Scene scene = tessera::scene::parse_scene(json, empty_dir);
        (void)scene.make_frame();  // the views must be consistent with the data
    } catch (const tessera::scene::SceneError&) {
    }
    return 0;
}
