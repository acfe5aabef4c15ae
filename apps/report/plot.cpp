#include "plot.h"

#include "tiny_font.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tessera::report {

namespace {

using Color = std::array<std::uint8_t, 3>;
constexpr Color kBlack{0, 0, 0}, kGrid{225, 225, 225}, kAxis{60, 60, 60}, kFront{20, 20, 20};

class Canvas {
public:
    Canvas(int w, int h) : w_(w), h_(h), rgba_(std::size_t(w) * std::size_t(h) * 4, 255) {}

    void set(int x, int y, Color c) {
        if (x < 0 || y < 0 || x >= w_ || y >= h_) return;
        std::uint8_t* p = &rgba_[(std::size_t(y) * std::size_t(w_) + std::size_t(x)) * 4];
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
    }
    void line(int x0, int y0, int x1, int y1, Color c, int dash = 0) {  // Bresenham
        const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
        int err = dx + dy, step = 0;
        for (;;) {
            if (dash == 0 || (step++ / dash) % 2 == 0) set(x0, y0, c);
            if (x0 == x1 && y0 == y1) return;
            const int e2 = 2 * err;
            if (e2 >= dy) { err += dy; x0 += sx; }
            if (e2 <= dx) { err += dx; y0 += sy; }
        }
    }
    void fill(int x0, int y0, int x1, int y1, Color c) {
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) set(x, y, c);
    }
    void ring(int cx, int cy, int r, Color c) {
        for (int a = 0; a < 64; ++a) {
            const double t = a * 2 * M_PI / 64;
            set(cx + int(std::lround(r * std::cos(t))), cy + int(std::lround(r * std::sin(t))), c);
        }
    }
    // Text with its top-left corner at (x, y); `vertical` writes bottom to top.
    void text(int x, int y, const std::string& s, Color c, int scale = 2, bool vertical = false) {
        for (std::size_t i = 0; i < s.size(); ++i) {
            const char* g = glyph(s[i]);
            const int advance = int(i) * (kGlyphWidth + 1) * scale;
            for (int row = 0; g && row < kGlyphHeight; ++row)
                for (int col = 0; col < kGlyphWidth; ++col) {
                    if (g[row * kGlyphWidth + col] != '#') continue;
                    for (int a = 0; a < scale; ++a)
                        for (int b = 0; b < scale; ++b) {
                            if (vertical) set(x + row * scale + a, y - advance - col * scale - b, c);
                            else set(x + advance + col * scale + a, y + row * scale + b, c);
                        }
                }
        }
    }
    static int text_width(const std::string& s, int scale = 2) { return int(s.size()) * (kGlyphWidth + 1) * scale; }
    std::vector<std::uint8_t>& pixels() { return rgba_; }

private:
    int w_, h_;
    std::vector<std::uint8_t> rgba_;
};

struct LogAxis {
    double lo_exp, hi_exp;  // decades shown
    int p0, p1;             // pixel positions of lo and hi
    int map(double v) const {
        const double t = (std::log10(v) - lo_exp) / (hi_exp - lo_exp);
        return int(std::lround(p0 + t * (p1 - p0)));
    }
};

LogAxis make_axis(double lo, double hi, int p0, int p1) {
    double a = std::floor(std::log10(lo)), b = std::ceil(std::log10(hi));
    if (b <= a) b = a + 1;
    return {a, b, p0, p1};
}

std::string decade_label(double e) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", std::pow(10.0, e));
    return buf;
}

void draw_panel(Canvas& cv, const Panel& panel, int ox, int oy, int pw, int ph) {
    const int left = ox + 78, right = ox + pw - 16, top = oy + 34, bottom = oy + ph - 52;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const Series& s : panel.series)
        for (const PlotPoint& p : s.points) {
            xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
            ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
        }
    if (xmin > xmax) xmin = ymin = 1, xmax = ymax = 10;
    const LogAxis ax = make_axis(xmin, xmax, left, right), ay = make_axis(ymin, ymax, bottom, top);

    // Grid, minor ticks at 2..9 of each decade, labels at decades.
    for (double e = ax.lo_exp; e <= ax.hi_exp; ++e) {
        const int x = ax.map(std::pow(10.0, e));
        cv.line(x, top, x, bottom, kGrid);
        cv.line(x, bottom, x, bottom + 6, kAxis);
        const std::string l = decade_label(e);
        cv.text(x - Canvas::text_width(l) / 2, bottom + 10, l, kAxis);
        for (int m = 2; m < 10 && e < ax.hi_exp; ++m) {
            const int xm = ax.map(m * std::pow(10.0, e));
            cv.line(xm, bottom, xm, bottom + 3, kAxis);
        }
    }
    for (double e = ay.lo_exp; e <= ay.hi_exp; ++e) {
        const int y = ay.map(std::pow(10.0, e));
        cv.line(left, y, right, y, kGrid);
        cv.line(left - 6, y, left, y, kAxis);
        const std::string l = decade_label(e);
        cv.text(left - 10 - Canvas::text_width(l), y - 5, l, kAxis);
        for (int m = 2; m < 10 && e < ay.hi_exp; ++m) {
            const int ym = ay.map(m * std::pow(10.0, e));
            cv.line(left - 3, ym, left, ym, kAxis);
        }
    }
    cv.line(left, bottom, right, bottom, kAxis);
    cv.line(left, top, left, bottom, kAxis);
    cv.text(ox + (pw - Canvas::text_width(panel.title, 3)) / 2, oy + 6, panel.title, kBlack, 3);
    cv.text((left + right - Canvas::text_width(panel.x_label)) / 2, bottom + 30, panel.x_label, kBlack);
    cv.text(ox + 8, (top + bottom + Canvas::text_width(panel.y_label)) / 2, panel.y_label, kBlack, 2, true);

    // The Pareto front under the points: a dashed line through it, rings on it.
    const auto front = pareto_front(panel);
    for (std::size_t i = 1; i < front.size(); ++i) {
        const PlotPoint &a = panel.series[front[i - 1][0]].points[front[i - 1][1]],
                        &b = panel.series[front[i][0]].points[front[i][1]];
        cv.line(ax.map(a.x), ay.map(a.y), ax.map(b.x), ay.map(b.y), kFront, 4);
    }
    for (const Series& s : panel.series)
        for (const PlotPoint& p : s.points) {
            const int x = ax.map(p.x), y = ay.map(p.y);
            cv.fill(x - 3, y - 3, x + 3, y + 3, s.color);
        }
    for (const auto& f : front) {
        const PlotPoint& p = panel.series[f[0]].points[f[1]];
        cv.ring(ax.map(p.x), ay.map(p.y), 7, kFront);
    }

    // Legend, top right inside the axes.
    int ly = top + 6;
    const int lx = right - 150;
    for (const Series& s : panel.series) {
        cv.fill(lx, ly + 1, lx + 8, ly + 9, s.color);
        cv.text(lx + 14, ly, s.name, kBlack);
        ly += 14;
    }
    cv.ring(lx + 4, ly + 5, 6, kFront);
    cv.text(lx + 14, ly, "PARETO FRONT", kBlack);
}

}  // namespace

std::vector<std::array<std::size_t, 2>> pareto_front(const Panel& panel) {
    std::vector<std::array<std::size_t, 2>> all, front;
    for (std::size_t s = 0; s < panel.series.size(); ++s)
        for (std::size_t i = 0; i < panel.series[s].points.size(); ++i) all.push_back({s, i});
    auto pt = [&](const std::array<std::size_t, 2>& k) { return panel.series[k[0]].points[k[1]]; };
    std::sort(all.begin(), all.end(), [&](auto& a, auto& b) {
        return pt(a).x < pt(b).x || (pt(a).x == pt(b).x && pt(a).y < pt(b).y);
    });
    double best_y = 1e300;  // sweeping by increasing time, keep strict improvements of error
    for (const auto& k : all)
        if (pt(k).y < best_y) {
            front.push_back(k);
            best_y = pt(k).y;
        }
    return front;
}

std::vector<std::uint8_t> draw_plot(const std::vector<Panel>& panels, int width, int height) {
    Canvas cv(width, height);
    const int cols = panels.size() > 1 ? 2 : 1, rows = int((panels.size() + 1) / 2);
    const int pw = width / cols, ph = height / std::max(rows, 1);
    for (std::size_t i = 0; i < panels.size(); ++i)
        draw_panel(cv, panels[i], int(i % 2) * pw, int(i / 2) * ph, pw, ph);
    return std::move(cv.pixels());
}

}  // namespace tessera::report
