// The three files of tessera-report: CSV of every measurement, the log-log
// plot (PNG) and a Markdown summary.
#pragma once

#include "sweep.h"

#include <filesystem>
#include <vector>

namespace tessera::report {

inline constexpr int kPlotWidth = 1200, kPlotHeight = 800;
inline constexpr const char* kCsvHeader =
    "scene,knob_family,knob_value,frame_ms,triangles,pixels_compared,rmse,max_abs,psnr_db,frac_over_1,frac_over_8";

void write_csv(const std::filesystem::path& file, const std::vector<Measurement>& rows);
void write_plot(const std::filesystem::path& file, const std::vector<Measurement>& rows);
void write_summary(const std::filesystem::path& file, const std::vector<Measurement>& rows,
                   const SweepOptions& options);

}  // namespace tessera::report
