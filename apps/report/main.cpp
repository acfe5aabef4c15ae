// tessera-report: error against run time over a sweep of knobs.
//
//   tessera-report [--quick] [--runs N] --out DIR
//
// Writes DIR/report.csv, DIR/error_vs_time.png and DIR/summary.md; progress
// goes to stderr. Exit codes: 0 success, 2 bad arguments, 1 other failure.
#include "report_files.h"
#include "sweep.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

namespace {

constexpr const char* kUsage = "usage: tessera-report [--quick] [--runs N] [--scenes-dir DIR] --out DIR\n";

int usage_error(const std::string& message) {
    std::fprintf(stderr, "tessera-report: %s\n%s", message.c_str(), kUsage);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace tessera::report;
    SweepOptions options;
    std::string out_dir, scenes_dir = TESSERA_REPORT_SCENES_DIR;
    int runs = -1;
    for (int i = 1; i < argc; ++i) {
        const std::string_view a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw std::invalid_argument(std::string(a) + ": missing value");
            return argv[++i];
        };
        try {
            if (a == "--quick") options.quick = true;
            else if (a == "--out") out_dir = value();
            else if (a == "--scenes-dir") scenes_dir = value();
            else if (a == "--runs") runs = std::stoi(value());
            else if (a == "-h" || a == "--help") { std::fputs(kUsage, stdout); return 0; }
            else return usage_error("unknown argument '" + std::string(a) + "'");
        } catch (const std::exception& e) {
            return usage_error(e.what());
        }
    }
    if (out_dir.empty()) return usage_error("no output folder given (--out DIR)");
    if (options.quick) {
        options.runs = 5;
        options.procedural_size = 256;
        options.file_scale = 0.5;
    }
    if (runs > 0) options.runs = runs;

    try {
        std::filesystem::create_directories(out_dir);
        const auto rows = run_sweep(scene_cases(scenes_dir), knob_families(options.quick), options,
                                    [](std::size_t done, std::size_t total, const Measurement& m) {
                                        std::fprintf(stderr, "[%zu/%zu] %s %s=%s: %.3f ms, RMSE %.3f/255\n", done,
                                                     total, m.scene.c_str(), m.family.c_str(), m.value.c_str(),
                                                     m.frame_ms, m.diff.rmse);
                                    });
        const std::filesystem::path dir(out_dir);
        write_csv(dir / "report.csv", rows);
        write_plot(dir / "error_vs_time.png", rows);
        write_summary(dir / "summary.md", rows, options);
        std::fprintf(stderr, "tessera-report: %zu measurements written to %s\n", rows.size(), out_dir.c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tessera-report: %s\n", e.what());
        return 1;
    }
    return 0;
}
