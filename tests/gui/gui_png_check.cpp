// Checks a screenshot the way a person glancing at it would: it is not blank, and given
// regions hold content. Used by the real-window tests (scripts/gui_test_*.sh).
//
//   gui_png_check PNG [CHECK...]
//     size W H                         the image is W x H pixels
//     busy NAME X0 Y0 X1 Y1 FRACTION   >= FRACTION of the region's pixels differ from
//                                      its most common colour (coordinates are 0..1)
//     hue NAME X0 Y0 X1 Y1 LO HI FRACTION
//                                      >= FRACTION of the region's pixels are saturated
//                                      (S > 0.35, V > 0.25) with hue in [LO, HI] degrees
//     match NAME OTHER X0 Y0 X1 Y1 TOLERANCE FRACTION
//                                      OTHER (a PNG of the same size) is the same picture
//                                      in the region: >= FRACTION of its pixels differ by
//                                      at most TOLERANCE (0..255) in every channel
// Prints one line per check and exits 1 if any fails.
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

namespace {
struct Image {
  int w = 0, h = 0;
  unsigned char* rgb = nullptr;
  const unsigned char* at(int x, int y) const { return rgb + 3 * (size_t(y) * w + x); }
};

float hue_degrees(const unsigned char* p, float& saturation, float& value) {
  const float r = p[0] / 255.0f, g = p[1] / 255.0f, b = p[2] / 255.0f;
  const float mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  value = mx;
  saturation = mx > 0 ? d / mx : 0;
  if (d <= 0) return 0;
  float h = mx == r ? std::fmod((g - b) / d, 6.0f) : mx == g ? (b - r) / d + 2 : (r - g) / d + 4;
  h *= 60;
  return h < 0 ? h + 360 : h;
}

struct Region {
  int x0, y0, x1, y1;
};
Region region(const Image& img, char** a) {
  auto clampi = [](int v, int hi) { return std::clamp(v, 0, hi); };
  return {clampi(int(std::atof(a[0]) * img.w), img.w), clampi(int(std::atof(a[1]) * img.h), img.h),
          clampi(int(std::atof(a[2]) * img.w), img.w), clampi(int(std::atof(a[3]) * img.h), img.h)};
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: gui_png_check PNG [size W H | busy NAME X0 Y0 X1 Y1 F | hue NAME X0 Y0 X1 "
                 "Y1 LO HI F]...\n");
    return 2;
  }
  Image img;
  int channels = 0;
  img.rgb = stbi_load(argv[1], &img.w, &img.h, &channels, 3);
  if (!img.rgb) {
    std::fprintf(stderr, "%s: cannot read PNG (%s)\n", argv[1], stbi_failure_reason());
    return 1;
  }
  bool ok = true;
  // Always: not blank and not a single colour.
  std::map<unsigned, int> colours;
  for (int y = 0; y < img.h; y += 2)
    for (int x = 0; x < img.w; x += 2) {
      const unsigned char* p = img.at(x, y);
      colours[(unsigned(p[0]) << 16) | (unsigned(p[1]) << 8) | p[2]]++;
    }
  const bool varied = colours.size() >= 64;
  std::printf("%s image %dx%d distinct_colours=%zu (need >= 64)\n", varied ? "ok  " : "FAIL", img.w,
              img.h, colours.size());
  ok &= varied;

  for (int i = 2; i < argc;) {
    const std::string kind = argv[i];
    if (kind == "size" && i + 2 < argc) {
      const int w = std::atoi(argv[i + 1]), h = std::atoi(argv[i + 2]);
      const bool pass = img.w == w && img.h == h;
      std::printf("%s size %dx%d (want %dx%d)\n", pass ? "ok  " : "FAIL", img.w, img.h, w, h);
      ok &= pass;
      i += 3;
    } else if (kind == "busy" && i + 6 < argc) {
      const Region r = region(img, argv + i + 2);
      const double need = std::atof(argv[i + 6]);
      std::map<unsigned, long> count;
      long total = 0;
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
          const unsigned char* p = img.at(x, y);
          count[(unsigned(p[0]) << 16) | (unsigned(p[1]) << 8) | p[2]]++;
          ++total;
        }
      long mode = 0;
      for (const auto& [c, n] : count) mode = std::max(mode, n);
      const double frac = total ? 1.0 - double(mode) / double(total) : 0.0;
      const bool pass = total > 0 && frac >= need;
      std::printf("%s busy %s: %.4f of pixels differ from the background (need >= %.4f)\n",
                  pass ? "ok  " : "FAIL", argv[i + 1], frac, need);
      ok &= pass;
      i += 7;
    } else if (kind == "hue" && i + 8 < argc) {
      const Region r = region(img, argv + i + 2);
      const float lo = float(std::atof(argv[i + 6])), hi = float(std::atof(argv[i + 7]));
      const double need = std::atof(argv[i + 8]);
      long hits = 0, total = 0;
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
          float s = 0, v = 0;
          const float h = hue_degrees(img.at(x, y), s, v);
          hits += (s > 0.35f && v > 0.25f && h >= lo && h <= hi);
          ++total;
        }
      const double frac = total ? double(hits) / double(total) : 0.0;
      const bool pass = total > 0 && frac >= need;
      std::printf("%s hue %s: %.4f of pixels have hue %g..%g (need >= %.4f)\n",
                  pass ? "ok  " : "FAIL", argv[i + 1], frac, lo, hi, need);
      ok &= pass;
      i += 9;
    } else if (kind == "match" && i + 8 < argc) {
      Image other;
      int other_channels = 0;
      other.rgb = stbi_load(argv[i + 2], &other.w, &other.h, &other_channels, 3);
      if (!other.rgb || other.w != img.w || other.h != img.h) {
        std::printf("FAIL match %s: %s is not a readable PNG of %dx%d\n", argv[i + 1], argv[i + 2],
                    img.w, img.h);
        if (other.rgb) stbi_image_free(other.rgb);
        ok = false;
        i += 9;
        continue;
      }
      const Region r = region(img, argv + i + 3);
      const int tolerance = std::atoi(argv[i + 7]);
      const double need = std::atof(argv[i + 8]);
      long same = 0, total = 0;
      int worst = 0;
      for (int y = r.y0; y < r.y1; ++y)
        for (int x = r.x0; x < r.x1; ++x) {
          int d = 0;
          for (int c = 0; c < 3; ++c)
            d = std::max(d, std::abs(int(img.at(x, y)[c]) - int(other.at(x, y)[c])));
          worst = std::max(worst, d);
          same += d <= tolerance;
          ++total;
        }
      stbi_image_free(other.rgb);
      const double frac = total ? double(same) / double(total) : 0.0;
      const bool pass = total > 0 && frac >= need;
      std::printf(
          "%s match %s: %.4f of pixels within %d of %s (need >= %.4f; largest difference %d)\n",
          pass ? "ok  " : "FAIL", argv[i + 1], frac, tolerance, argv[i + 2], need, worst);
      ok &= pass;
      i += 9;
    } else {
      std::fprintf(stderr, "gui_png_check: bad check at '%s'\n", argv[i]);
      stbi_image_free(img.rgb);
      return 2;
    }
  }
  stbi_image_free(img.rgb);
  return ok ? 0 : 1;
}
