#include "report_files.h"

#include "image_io.h"
#include "plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <stdexcept>

namespace tessera::report {

namespace {

constexpr double kErrorFloor = 0.01;  // RMSE 0 (bit-exact) is drawn at 0.01/255 on the log axis

std::ofstream open_out(const std::filesystem::path& file) {
    std::ofstream out(file);
    if (!out) throw std::runtime_error("cannot write " + file.string());
    return out;
}

std::string fmt(const char* f, double v) {
    if (std::isinf(v)) return "inf";
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

std::vector<std::string> scenes_in_order(const std::vector<Measurement>& rows) {
    std::vector<std::string> s;
    for (const auto& r : rows)
        if (std::find(s.begin(), s.end(), r.scene) == s.end()) s.push_back(r.scene);
    return s;
}

const std::array<std::uint8_t, 3> kPalette[] = {
    {213, 94, 0},  {0, 114, 178},   {0, 158, 115}, {204, 121, 167}, {230, 159, 0},
    {86, 180, 233}, {120, 120, 120}, {117, 60, 160}, {150, 30, 30},  {140, 140, 0}};

// Per scene and family: the most accurate and the fastest setting, and the
// speed ratio it buys per 1/255 of RMSE given up.
struct Tradeoff {
    std::string scene, family;
    const Measurement *accurate = nullptr, *fast = nullptr;
    double speedup = 1, error_cost = 0, score = 0;
};

std::vector<Tradeoff> tradeoffs(const std::vector<Measurement>& rows) {
    std::map<std::pair<std::string, std::string>, std::vector<const Measurement*>> groups;
    std::vector<std::pair<std::string, std::string>> order;
    for (const auto& r : rows) {
        auto key = std::make_pair(r.scene, r.family);
        if (!groups.count(key)) order.push_back(key);
        groups[key].push_back(&r);
    }
    std::vector<Tradeoff> out;
    for (const auto& key : order) {
        const auto& g = groups[key];
        Tradeoff t{key.first, key.second};
        t.accurate = *std::min_element(g.begin(), g.end(), [](auto a, auto b) {
            // Among equally accurate settings the slowest: the knob's full speed range shows.
            return a->diff.rmse < b->diff.rmse || (a->diff.rmse == b->diff.rmse && a->frame_ms > b->frame_ms);
        });
        t.fast = *std::min_element(g.begin(), g.end(), [](auto a, auto b) { return a->frame_ms < b->frame_ms; });
        t.speedup = t.accurate->frame_ms / std::max(t.fast->frame_ms, 1e-6);
        t.error_cost = t.fast->diff.rmse - t.accurate->diff.rmse;
        t.score = std::log2(std::max(t.speedup, 1e-9)) / std::max(t.error_cost, 0.05);
        out.push_back(t);
    }
    return out;
}

}  // namespace

void write_csv(const std::filesystem::path& file, const std::vector<Measurement>& rows) {
    std::ofstream out = open_out(file);
    out << kCsvHeader << "\n";
    for (const auto& r : rows)
        out << r.scene << "," << r.family << "," << r.value << "," << fmt("%.4f", r.frame_ms) << "," << r.triangles
            << "," << r.diff.pixels << "," << fmt("%.4f", r.diff.rmse) << "," << r.diff.max_abs << ","
            << fmt("%.2f", r.diff.psnr) << "," << fmt("%.6f", r.diff.fraction_over_1()) << ","
            << fmt("%.6f", r.diff.fraction_over_8()) << "\n";
}

void write_plot(const std::filesystem::path& file, const std::vector<Measurement>& rows) {
    std::vector<Panel> panels;
    for (const std::string& scene : scenes_in_order(rows)) {
        Panel p{scene, "FRAME MS (MEDIAN)", "RMSE (1/255)", {}};
        for (const auto& r : rows) {
            if (r.scene != scene) continue;
            auto it = std::find_if(p.series.begin(), p.series.end(), [&](auto& s) { return s.name == r.family; });
            if (it == p.series.end()) {
                p.series.push_back({r.family, kPalette[p.series.size() % std::size(kPalette)], {}});
                it = p.series.end() - 1;
            }
            it->points.push_back({std::max(r.frame_ms, 1e-3), std::max(r.diff.rmse, kErrorFloor)});
        }
        panels.push_back(p);
    }
    apps::write_rgba8(file.string(), kPlotWidth, kPlotHeight, draw_plot(panels, kPlotWidth, kPlotHeight));
}

void write_summary(const std::filesystem::path& file, const std::vector<Measurement>& rows,
                   const SweepOptions& o) {
    std::ofstream out = open_out(file);
    out << "# tessera-report: error against frame time\n\n"
        << "Sweep: " << (o.quick ? "quick" : "full") << ", frame_ms = median of " << o.runs
        << " frames; procedural scenes " << o.procedural_size << "x" << o.procedural_size
        << " against the analytic ray caster (pixel centers, pixels both images cover); scene files against "
           "their own render with scalar kernels, one thread, smooth shading. Errors in 1/255.\n\n"
        << "Files: `report.csv` (every figure), `error_vs_time.png` (log-log, Pareto front ringed).\n\n"
        << "## Speed bought per unit of error\n\n"
        << "For each knob family: its most accurate and its fastest setting. *score* = log2(speedup) per 1/255 "
           "of RMSE given up (error cost floored at 0.05): the higher, the cheaper the speed.\n\n"
        << "| scene | knob family | most accurate | fastest | speedup | RMSE cost | score |\n"
        << "|---|---|---|---|---:|---:|---:|\n";
    auto ts = tradeoffs(rows);
    for (const auto& t : ts)
        out << "| " << t.scene << " | " << t.family << " | " << t.accurate->value << " (" << fmt("%.3f", t.accurate->frame_ms)
            << " ms, " << fmt("%.3f", t.accurate->diff.rmse) << ") | " << t.fast->value << " ("
            << fmt("%.3f", t.fast->frame_ms) << " ms, " << fmt("%.3f", t.fast->diff.rmse) << ") | "
            << fmt("%.2f", t.speedup) << "x | " << fmt("%.3f", t.error_cost) << " | " << fmt("%.2f", t.score) << " |\n";
    std::stable_sort(ts.begin(), ts.end(), [](auto& a, auto& b) { return a.score > b.score; });
    if (!ts.empty())
        out << "\nBest: **" << ts.front().family << "** on " << ts.front().scene << " ("
            << fmt("%.2f", ts.front().speedup) << "x for " << fmt("%.3f", ts.front().error_cost) << "/255 RMSE).\n";
    out << "\n## Every measurement\n\n"
        << "| scene | knob family | value | frame ms | triangles | RMSE | max | PSNR dB | > 1/255 | > 8/255 |\n"
        << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& r : rows)
        out << "| " << r.scene << " | " << r.family << " | " << r.value << " | " << fmt("%.3f", r.frame_ms) << " | "
            << r.triangles << " | " << fmt("%.3f", r.diff.rmse) << " | " << r.diff.max_abs << " | "
            << fmt("%.1f", r.diff.psnr) << " | " << fmt("%.2f%%", 100 * r.diff.fraction_over_1()) << " | "
            << fmt("%.2f%%", 100 * r.diff.fraction_over_8()) << " |\n";
}

}  // namespace tessera::report
