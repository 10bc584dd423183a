#include "support/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "support/paths.hpp"

namespace cg::test {

namespace {
long allowed_pixels(const Image& image) {
  return static_cast<long>(kMaxDifferingPixelShare * image.width * image.height);
}
}  // namespace

bool golden_matches(const GoldenDiff& diff, int width, int height) {
  return diff.same_size &&
         diff.differing_pixels <= static_cast<long>(kMaxDifferingPixelShare * width * height);
}

GoldenDiff golden_diff(const Image& actual, const Image& expected) {
  GoldenDiff d;
  d.same_size = actual.width == expected.width && actual.height == expected.height;
  if (!d.same_size) return d;
  for (std::size_t i = 0; i < actual.pixels.size(); i += 4) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(actual.pixels[i + c] - expected.pixels[i + c]));
    d.max_channel_difference = std::max(d.max_channel_difference, worst);
    if (worst > kChannelTolerance) ++d.differing_pixels;
  }
  return d;
}

Image diff_image(const Image& actual, const Image& expected) {
  Image out = expected;
  for (std::size_t i = 0; i < out.pixels.size(); i += 4) {
    const int grey = (expected.pixels[i] + expected.pixels[i + 1] + expected.pixels[i + 2]) / 6;
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(actual.pixels[i + c] - expected.pixels[i + c]));
    const bool differs = worst > kChannelTolerance;
    out.pixels[i] = static_cast<std::uint8_t>(differs ? 255 : grey);
    out.pixels[i + 1] = static_cast<std::uint8_t>(differs ? 0 : grey);
    out.pixels[i + 2] = static_cast<std::uint8_t>(differs ? 0 : grey);
    out.pixels[i + 3] = 255;
  }
  return out;
}

std::string check_golden(const std::string& name, const Image& actual) {
  namespace fs = std::filesystem;
  const fs::path golden = fs::path(source_dir()) / "tests" / "golden" / (name + ".png");
  const char* bless = std::getenv("CG_BLESS");
  if (bless && std::string(bless) == "1") {
    write_png(golden.string(), actual);
    return "";
  }
  if (!fs::exists(golden))
    return "no golden image " + golden.string() + " (render and look at it, then bless with CG_BLESS=1)";
  const Image expected = read_image(golden.string());
  const GoldenDiff d = golden_diff(actual, expected);
  const long allowed = allowed_pixels(expected);
  if (golden_matches(d, expected.width, expected.height)) return "";
  const fs::path out = fs::path(binary_dir()) / "test-output" / "golden";
  fs::create_directories(out);
  write_png((out / (name + "-actual.png")).string(), actual);
  write_png((out / (name + "-expected.png")).string(), expected);
  if (d.same_size) write_png((out / (name + "-diff.png")).string(), diff_image(actual, expected));
  if (!d.same_size)
    return name + ": size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
           " differs from the golden's " + std::to_string(expected.width) + "x" +
           std::to_string(expected.height) + "; images in " + out.string();
  return name + ": " + std::to_string(d.differing_pixels) + " pixels differ by more than " +
         std::to_string(kChannelTolerance) + "/255 (allowed " + std::to_string(allowed) +
         ", largest difference " + std::to_string(d.max_channel_difference) +
         "); actual, expected and diff images in " + out.string();
}

namespace {

std::vector<std::uint8_t> drawn_mask(const Image& image, int threshold) {
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(image.width) * image.height);
  for (std::size_t p = 0; p < mask.size(); ++p) {
    const std::uint8_t* px = &image.pixels[p * 4];
    mask[p] = std::max({px[0], px[1], px[2]}) > threshold;
  }
  return mask;
}

// Share of drawn pixels of `a` that have a drawn pixel of `b` within `radius` (Chebyshev).
double near_share(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int w,
                  int h, int radius, long& count) {
  long hits = 0;
  count = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!a[static_cast<std::size_t>(y) * w + x]) continue;
      ++count;
      bool found = false;
      for (int dy = -radius; dy <= radius && !found; ++dy)
        for (int dx = -radius; dx <= radius && !found; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx >= 0 && yy >= 0 && xx < w && yy < h && b[static_cast<std::size_t>(yy) * w + xx]) found = true;
        }
      hits += found;
    }
  return count ? static_cast<double>(hits) / count : 1.0;
}

}  // namespace

WireScore wire_score(const Image& ours, const Image& theirs, int radius, int threshold) {
  WireScore s;
  if (ours.width != theirs.width || ours.height != theirs.height) return s;
  const auto a = drawn_mask(ours, threshold), b = drawn_mask(theirs, threshold);
  s.precision = near_share(a, b, ours.width, ours.height, radius, s.ours);
  s.recall = near_share(b, a, ours.width, ours.height, radius, s.theirs);
  s.f_score = s.precision + s.recall > 0 ? 2 * s.precision * s.recall / (s.precision + s.recall) : 0;
  return s;
}

FillScore fill_score(const Image& ours, const Image& theirs, int threshold) {
  FillScore s;
  if (ours.width != theirs.width || ours.height != theirs.height) return s;
  const auto a = drawn_mask(ours, threshold), b = drawn_mask(theirs, threshold);
  long both = 0, either = 0;
  double colour = 0;
  for (std::size_t p = 0; p < a.size(); ++p) {
    if (a[p] || b[p]) ++either;
    if (a[p] && b[p]) {
      ++both;
      for (int c = 0; c < 3; ++c) colour += std::abs(ours.pixels[p * 4 + c] - theirs.pixels[p * 4 + c]);
    }
  }
  s.coverage_iou = either ? static_cast<double>(both) / either : 1.0;
  s.mean_colour_difference = both ? colour / (3.0 * both) : 0.0;
  return s;
}

double differing_share(const Image& ours, const Image& theirs, int tolerance, int threshold) {
  if (ours.width != theirs.width || ours.height != theirs.height) return 1.0;
  const auto a = drawn_mask(ours, threshold), b = drawn_mask(theirs, threshold);
  long both = 0, differing = 0;
  for (std::size_t p = 0; p < a.size(); ++p) {
    if (!a[p] || !b[p]) continue;
    ++both;
    int worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(ours.pixels[p * 4 + c] - theirs.pixels[p * 4 + c]));
    if (worst > tolerance) ++differing;
  }
  return both ? static_cast<double>(differing) / static_cast<double>(both) : 0.0;
}

double block_colour_difference(const Image& ours, const Image& theirs, int block, int threshold) {
  if (ours.width != theirs.width || ours.height != theirs.height || block < 1) return 0.0;
  const auto a = drawn_mask(ours, threshold), b = drawn_mask(theirs, threshold);
  double sum = 0;
  long blocks = 0;
  for (int by = 0; by + block <= ours.height; by += block)
    for (int bx = 0; bx + block <= ours.width; bx += block) {
      double mean_a[3] = {0, 0, 0}, mean_b[3] = {0, 0, 0};
      bool whole = true;
      for (int y = by; y < by + block && whole; ++y)
        for (int x = bx; x < bx + block; ++x) {
          const std::size_t p = static_cast<std::size_t>(y) * static_cast<std::size_t>(ours.width) + static_cast<std::size_t>(x);
          if (!a[p] || !b[p]) {
            whole = false;
            break;
          }
          for (int c = 0; c < 3; ++c) mean_a[c] += ours.pixels[p * 4 + c], mean_b[c] += theirs.pixels[p * 4 + c];
        }
      if (!whole) continue;
      ++blocks;
      for (int c = 0; c < 3; ++c) sum += std::abs(mean_a[c] - mean_b[c]) / (block * block);
    }
  return blocks ? sum / (3.0 * static_cast<double>(blocks)) : 0.0;
}

double texture_detail(const Image& image, int threshold) {
  const auto drawn = drawn_mask(image, threshold);
  const auto w = static_cast<std::size_t>(image.width);
  auto luminance = [&](std::size_t p) {
    return (image.pixels[p * 4] + image.pixels[p * 4 + 1] + image.pixels[p * 4 + 2]) / 3.0;
  };
  double sum = 0;
  long count = 0;
  for (int y = 1; y + 1 < image.height; ++y)
    for (int x = 1; x + 1 < image.width; ++x) {
      const std::size_t p = static_cast<std::size_t>(y) * w + static_cast<std::size_t>(x);
      if (!drawn[p] || !drawn[p - 1] || !drawn[p + 1] || !drawn[p - w] || !drawn[p + w]) continue;
      sum += std::abs(4 * luminance(p) - luminance(p - 1) - luminance(p + 1) - luminance(p - w) - luminance(p + w));
      ++count;
    }
  return count ? sum / static_cast<double>(count) : 0.0;
}

DrawingArea staff_drawing_area(const Image& window) {
  auto luminance = [&](int x, int y) {
    const std::uint8_t* p = window.at(x, y);
    return (p[0] + p[1] + p[2]) / 3;
  };
  DrawingArea area;
  // The title bar is white: the drawing area starts below its last white row.
  for (int y = 0; y < std::min(window.height, 40); ++y) {
    long sum = 0;
    for (int x = window.width / 4; x < 3 * window.width / 4; ++x) sum += luminance(x, y);
    if (sum / (window.width / 2) > 200) area.y = y + 1;
  }
  // A grey 1-pixel frame on the left, where the screenshot kept it (most of column 0 is grey; a
  // line drawn across it may brighten a few pixels).
  int samples = 0, grey = 0;
  for (int y = area.y; y < std::min(window.height, area.y + 500); y += 7, ++samples) {
    const int l = luminance(0, y);
    grey += l >= 30 && l <= 90;
  }
  area.x = samples > 0 && grey * 10 >= samples * 8 ? 1 : 0;
  return area;
}

Image crop(const Image& image, int x0, int y0, int width, int height) {
  Image out;
  out.width = width;
  out.height = height;
  out.pixels.resize(static_cast<std::size_t>(width) * height * 4);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* dst = out.at(x, y);
      const int sx = x0 + x, sy = y0 + y;
      if (sx < 0 || sy < 0 || sx >= image.width || sy >= image.height) {
        dst[0] = dst[1] = dst[2] = 0, dst[3] = 255;  // outside the image: black
        continue;
      }
      const std::uint8_t* src = image.at(sx, sy);
      std::copy(src, src + 4, dst);
    }
  return out;
}

}  // namespace cg::test
