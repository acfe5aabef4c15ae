// gles_c_compare EXPECTED_DIR ACTUAL_DIR: compares two runs of a C harness
// test (harness.h). Every frame (*.pam) of the expected run must exist in
// the actual run with the same size and at most 0.1% of its pixels off by
// more than 1/255 in a channel (the scene conformance bar); every value
// line of values.txt must be equal (numbers within 1e-5, relative), except
// lines marked "impl" (implementation-dependent). Exit 0 when they agree.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgba;
};

bool read_pam(const fs::path& path, Image& image) {
    std::ifstream in(path, std::ios::binary);
    std::string token;
    if (!(in >> token) || token != "P7") return false;
    int depth = 0, maxval = 0;
    while (in >> token && token != "ENDHDR") {
        if (token == "WIDTH") in >> image.width;
        else if (token == "HEIGHT") in >> image.height;
        else if (token == "DEPTH") in >> depth;
        else if (token == "MAXVAL") in >> maxval;
        else if (token == "TUPLTYPE") in >> token;
    }
    in.get();  // the newline after ENDHDR
    if (depth != 4 || maxval != 255 || image.width <= 0 || image.height <= 0) return false;
    image.rgba.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4);
    in.read(reinterpret_cast<char*>(image.rgba.data()), static_cast<std::streamsize>(image.rgba.size()));
    return static_cast<std::size_t>(in.gcount()) == image.rgba.size();
}

bool compare_frame(const fs::path& expected_path, const fs::path& actual_path) {
    Image e, a;
    if (!read_pam(expected_path, e)) {
        std::cerr << expected_path << ": not a frame\n";
        return false;
    }
    if (!read_pam(actual_path, a)) {
        std::cerr << actual_path << ": missing or not a frame\n";
        return false;
    }
    if (e.width != a.width || e.height != a.height) {
        std::cerr << actual_path << ": " << a.width << "x" << a.height << ", expected " << e.width << "x" << e.height << "\n";
        return false;
    }
    const std::size_t pixels = e.rgba.size() / 4;
    std::size_t off = 0;
    int worst = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int d = 0;
        for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(e.rgba[p * 4 + c]) - int(a.rgba[p * 4 + c])));
        worst = std::max(worst, d);
        if (d > 1) ++off;
    }
    const double fraction = double(off) / double(pixels);
    std::printf("%s: %zu of %zu pixels off by more than 1/255 (%.4f%%), at most %d/255\n",
                expected_path.filename().c_str(), off, pixels, 100.0 * fraction, worst);
    return fraction <= 0.001;
}

std::vector<std::string> compared_lines(const fs::path& path) {
    std::vector<std::string> lines;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("impl ", 0) != 0) lines.push_back(line);
    }
    return lines;
}

bool same_value(const std::string& expected, const std::string& actual) {
    if (expected == actual) return true;
    std::istringstream e(expected), a(actual);
    std::string te, ta;
    while (true) {
        const bool more_e = static_cast<bool>(e >> te), more_a = static_cast<bool>(a >> ta);
        if (more_e != more_a) return false;
        if (!more_e) return true;
        if (te == ta) continue;
        char* end_e = nullptr;
        char* end_a = nullptr;
        const double ve = std::strtod(te.c_str(), &end_e), va = std::strtod(ta.c_str(), &end_a);
        if (*end_e || *end_a) return false;
        if (std::abs(ve - va) > 1e-5 * std::max(1.0, std::abs(ve))) return false;
    }
}

bool compare_values(const fs::path& expected_path, const fs::path& actual_path) {
    const std::vector<std::string> e = compared_lines(expected_path), a = compared_lines(actual_path);
    bool ok = true;
    for (std::size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
        const std::string& le = i < e.size() ? e[i] : std::string("(nothing)");
        const std::string& la = i < a.size() ? a[i] : std::string("(nothing)");
        if (!same_value(le, la)) {
            std::cerr << "value differs: expected \"" << le << "\", got \"" << la << "\"\n";
            ok = false;
        }
    }
    std::printf("values.txt: %zu values compared\n", e.size());
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: gles_c_compare EXPECTED_DIR ACTUAL_DIR\n";
        return 2;
    }
    const fs::path expected = argv[1], actual = argv[2];
    bool ok = compare_values(expected / "values.txt", actual / "values.txt");
    std::size_t frames = 0;
    for (const auto& entry : fs::directory_iterator(expected)) {
        if (entry.path().extension() != ".pam") continue;
        ++frames;
        ok = compare_frame(entry.path(), actual / entry.path().filename()) && ok;
    }
    std::printf("%zu frames compared: %s\n", frames, ok ? "same" : "DIFFERENT");
    return ok ? 0 : 1;
}
