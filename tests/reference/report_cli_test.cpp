// tessera-report --quick: the three files exist and are well formed.
#include <OpenImageIO/imageio.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::vector<std::string> lines_of(const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    return lines;
}

std::size_t count(const std::string& s, char c) { return std::size_t(std::count(s.begin(), s.end(), c)); }

TEST(ReportCli, QuickSweepWritesCsvPlotAndSummary) {
    const fs::path out = fs::temp_directory_path() / ("tessera_report_test_" + std::to_string(::getpid()));
    fs::remove_all(out);
    const std::string cmd = std::string(TESSERA_REPORT_EXE) + " --quick --out " + out.string() + " 2> " +
                            (out.string() + ".log");
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

    // CSV: the header, then one row per measurement with as many fields.
    const auto csv = lines_of(out / "report.csv");
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(csv[0], "scene,knob_family,knob_value,frame_ms,triangles,pixels_compared,rmse,max_abs,psnr_db,"
                      "frac_over_1,frac_over_8");
    EXPECT_GE(csv.size(), 1u + 20u);
    bool sphere = false, torus = false, bunny = false;
    for (std::size_t i = 1; i < csv.size(); ++i) {
        EXPECT_EQ(count(csv[i], ','), count(csv[0], ',')) << csv[i];
        sphere |= csv[i].rfind("sphere,tessellation,", 0) == 0;
        torus |= csv[i].rfind("torus,shade_model,", 0) == 0;
        bunny |= csv[i].rfind("bunny,simd,", 0) == 0;
    }
    EXPECT_TRUE(sphere && torus && bunny);

    // PNG: readable, 1200 x 800, RGBA, not blank.
    auto in = OIIO::ImageInput::open((out / "error_vs_time.png").string());
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    EXPECT_EQ(spec.width, 1200);
    EXPECT_EQ(spec.height, 800);
    std::vector<unsigned char> px(std::size_t(spec.width) * std::size_t(spec.height) * std::size_t(spec.nchannels));
    ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, px.data()));
    std::size_t dark = 0;
    for (std::size_t i = 0; i < px.size(); i += std::size_t(spec.nchannels)) dark += px[i] < 128;
    EXPECT_GT(dark, 2000u) << "axes, text and points";

    // Markdown: both tables, one row per CSV row in the second.
    const auto md = lines_of(out / "summary.md");
    std::size_t table_rows = 0, headers = 0;
    bool in_all = false;
    for (const auto& l : md) {
        if (l.rfind("| scene |", 0) == 0) ++headers;
        if (l == "## Every measurement") in_all = true;
        if (in_all && l.rfind("| ", 0) == 0 && l.rfind("| scene |", 0) != 0) ++table_rows;
    }
    EXPECT_EQ(headers, 2u);
    EXPECT_EQ(table_rows, csv.size() - 1);
    fs::remove_all(out);
    fs::remove(out.string() + ".log");
}

}  // namespace
