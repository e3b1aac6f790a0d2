#include "core/eval/eval_chart.h"

// stb_easy_font defines static helpers this file does not use.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop
#include <stb_image_write.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/base/atomic_file.h"

namespace manimo {

namespace {

using Rgb = std::array<unsigned char, 3>;
// Synthesis, nearest clip, nearest sample, no resampling.
constexpr Rgb kSeries[4] = {{{31, 119, 180}}, {{214, 39, 40}}, {{255, 127, 14}}, {{127, 127, 127}}};
constexpr const char* kSeriesNames[4] = {"synthesis", "nearest clip", "nearest sample",
                                         "no resampling"};

void fill(ChartImage& img, int x0, int y0, int x1, int y1, const Rgb& c) {
  x0 = std::clamp(x0, 0, img.width), x1 = std::clamp(x1, 0, img.width);
  y0 = std::clamp(y0, 0, img.height), y1 = std::clamp(y1, 0, img.height);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      std::copy(c.begin(), c.end(), img.rgb.begin() + (static_cast<size_t>(y) * img.width + x) * 3);
}

// stb_easy_font gives axis-aligned quads (4 vertices of 16 bytes each).
void text(ChartImage& img, int x, int y, const std::string& s, const Rgb& c) {
  static char buffer[99999];
  const int quads =
      stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, buffer, sizeof buffer);
  for (int q = 0; q < quads; ++q) {
    const float* v = reinterpret_cast<const float*>(buffer + q * 64);
    fill(img, x + int(v[0]), y + int(v[1]), x + int(v[8]), y + int(v[9]), c);
  }
}

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<size_t>(size));
}

}  // namespace

ChartImage render_error_chart(const EvalReport& report) {
  const EvalTotals totals = eval_totals(report);
  std::vector<std::array<double, 4>> groups;
  for (const HeldOutResult& r : report.held_out)
    groups.push_back(
        {r.synthesis_error, r.nearest_clip_error, r.nearest_sample_error, r.no_resampling_error});
  groups.push_back({totals.synthesis_error, totals.nearest_clip_error, totals.nearest_sample_error,
                    totals.no_resampling_error});
  double top = 0;
  for (const auto& g : groups)
    for (double v : g)
      if (std::isfinite(v)) top = std::max(top, v);
  top = top > 0 ? top * 1.1 : 1.0;

  const int bar = 6, group_w = 4 * bar + 8, left = 60, right = 20, plot_top = 50, plot_h = 300;
  ChartImage img;
  img.width = std::max(640, left + right + static_cast<int>(groups.size()) * group_w);
  img.height = plot_top + plot_h + 40;
  img.rgb.assign(static_cast<size_t>(img.width) * img.height * 3, 255);
  const Rgb ink{{40, 40, 40}}, grid{{225, 225, 225}};
  const int base = plot_top + plot_h;
  for (int t = 0; t <= 4; ++t) {
    const int y = base - plot_h * t / 4;
    fill(img, left, y, img.width - right, y + 1, grid);
    char label[32];
    std::snprintf(label, sizeof label, "%.2f", top * t / 4);
    text(img, 8, y - 4, label, ink);
  }
  text(img, 8, 8, "DTW joint error per held-out clip (data units); last group: mean", ink);
  for (int s = 0; s < 4; ++s) {
    fill(img, left + s * 130, 28, left + s * 130 + 10, 38, kSeries[s]);
    text(img, left + s * 130 + 14, 29, kSeriesNames[s], ink);
  }
  for (size_t g = 0; g < groups.size(); ++g) {
    const int x = left + static_cast<int>(g) * group_w + 4;
    for (int s = 0; s < 4; ++s) {
      const double v = std::isfinite(groups[g][s]) ? groups[g][s] : 0.0;
      const int h = static_cast<int>(std::lround(plot_h * v / top));
      fill(img, x + s * bar, base - h, x + (s + 1) * bar - 1, base, kSeries[s]);
    }
    const bool last = g + 1 == groups.size();
    text(img, x + 4, base + 6, last ? "mean" : std::to_string(g + 1), ink);
  }
  fill(img, left, base, img.width - right, base + 1, ink);
  return img;
}

Status write_error_chart(const std::string& path, const EvalReport& report) {
  if (report.held_out.empty()) return Error{"the evaluation held out no clip; nothing to chart"};
  const ChartImage img = render_error_chart(report);
  std::string png;
  if (!stbi_write_png_to_func(append_bytes, &png, img.width, img.height, 3, img.rgb.data(),
                              img.width * 3))
    return Error{path + ": cannot encode the chart as PNG"};
  return write_file_atomically(path, png);
}

}  // namespace manimo
