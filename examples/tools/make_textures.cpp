// make_textures: writes the solar-system demo's textures, made procedurally, so no image from
// elsewhere enters the project. Usage: make_textures OUTPUT_FOLDER
// Planet maps are equirectangular (u = longitude, v = latitude), as the sphere primitive maps
// them; the ring map is a radial strip (u from the inner to the outer edge).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>

#include "cg/error.hpp"
#include "cg/image.hpp"
#include "cg/png_write.hpp"

namespace {

// Smooth value noise on a lattice, periodic in x with `period` cells so maps wrap at the seam.
double lattice(int x, int y, int seed) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 374761393u + static_cast<std::uint32_t>(y) * 668265263u +
                    static_cast<std::uint32_t>(seed) * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return ((h ^ (h >> 16)) & 0xffffff) / double(0xffffff);
}

double value_noise(double x, double y, int period, int seed) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = x - x0, fy = y - y0;
  const double sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  auto at = [&](int i, int j) { return lattice(((i % period) + period) % period, j, seed); };
  const double a = at(x0, y0) + sx * (at(x0 + 1, y0) - at(x0, y0));
  const double b = at(x0, y0 + 1) + sx * (at(x0 + 1, y0 + 1) - at(x0, y0 + 1));
  return a + sy * (b - a);
}

// Fractal sum of octaves, in [0, 1]; `u` in [0, 1) wraps.
double fbm(double u, double v, int base_cells, int seed, int octaves = 5) {
  double sum = 0, amplitude = 0.5, norm = 0;
  int cells = base_cells;
  for (int o = 0; o < octaves; ++o) {
    sum += amplitude * value_noise(u * cells, v * cells, cells, seed + o);
    norm += amplitude;
    amplitude *= 0.5;
    cells *= 2;
  }
  return sum / norm;
}

struct Rgb {
  double r, g, b;
};
Rgb mix(Rgb a, Rgb b, double t) { return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t}; }

void write(const std::string& path, int w, int h, const std::function<Rgb(double u, double v)>& colour) {
  cg::Image image;
  image.width = w;
  image.height = h;
  image.pixels.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // Row 0 is the image's top, which is v = 1 (the north pole).
      const Rgb c = colour((x + 0.5) / w, 1.0 - (y + 0.5) / h);
      std::uint8_t* p = image.at(x, y);
      p[0] = static_cast<std::uint8_t>(std::clamp(c.r, 0.0, 1.0) * 255);
      p[1] = static_cast<std::uint8_t>(std::clamp(c.g, 0.0, 1.0) * 255);
      p[2] = static_cast<std::uint8_t>(std::clamp(c.b, 0.0, 1.0) * 255);
      p[3] = 255;
    }
  cg::write_png(path, image, cg::PngEffort::kSmall);  // written once, embedded by every export
  std::printf("wrote %s (%dx%d)\n", path.c_str(), w, h);
}

// Gas giant: latitude bands, wobbled by noise.
std::function<Rgb(double, double)> bands(Rgb light, Rgb dark, double count, int seed) {
  return [=](double u, double v) {
    const double wobble = 0.04 * (fbm(u, v, 6, seed) - 0.5);
    const double t = 0.5 + 0.5 * std::sin((v + wobble) * count * 3.14159265 + 1.7 * std::sin(v * 9.0));
    const double grain = 0.85 + 0.3 * fbm(u, v, 16, seed + 9, 3);
    Rgb c = mix(dark, light, t);
    return Rgb{c.r * grain, c.g * grain, c.b * grain};
  };
}

// Rocky body: noise between two colours, darker in low places.
std::function<Rgb(double, double)> rock(Rgb low, Rgb high, int seed) {
  return [=](double u, double v) { return mix(low, high, std::pow(fbm(u, v, 8, seed), 1.3)); };
}

Rgb earth(double u, double v) {
  const double lat = std::abs(v - 0.5) * 2;  // 0 at the equator, 1 at the poles
  const double height = fbm(u, v, 5, 42, 6) - 0.08 * lat;
  if (lat > 0.88) return {0.95, 0.96, 0.98};  // ice caps
  if (height < 0.5) return mix(Rgb{0.02, 0.08, 0.3}, Rgb{0.1, 0.3, 0.6}, height / 0.5);
  const Rgb lowland{0.2, 0.45, 0.15}, desert{0.7, 0.6, 0.35}, mountain{0.45, 0.38, 0.3};
  const double t = (height - 0.5) / 0.5;
  return t < 0.5 ? mix(lowland, desert, t * 2 * (1 - lat)) : mix(desert, mountain, (t - 0.5) * 2);
}

Rgb sun(double u, double v) {
  const double n = fbm(u, v, 10, 7);
  return mix(Rgb{1.0, 0.55, 0.1}, Rgb{1.0, 0.95, 0.6}, n);
}

Rgb saturn_ring(double u, double v) {
  (void)v;
  // u runs from the inner to the outer edge: ringlets, with the Cassini division dark.
  const double ringlets = 0.6 + 0.4 * std::sin(u * 90.0) * std::sin(u * 23.0);
  const double cassini = std::abs(u - 0.62) < 0.04 ? 0.15 : 1.0;
  const double fade = std::min(1.0, std::min(u, 1.0 - u) * 12.0);
  const double k = ringlets * cassini * fade;
  return {0.85 * k, 0.75 * k, 0.58 * k};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_textures OUTPUT_FOLDER\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    write(dir + "/sun.png", 512, 256, sun);
    write(dir + "/earth.png", 1024, 512, earth);
    write(dir + "/mars.png", 512, 256, rock({0.45, 0.18, 0.08}, {0.85, 0.45, 0.25}, 11));
    write(dir + "/mercury.png", 512, 256, rock({0.35, 0.33, 0.32}, {0.75, 0.72, 0.7}, 13));
    write(dir + "/moon.png", 512, 256, rock({0.3, 0.3, 0.3}, {0.85, 0.85, 0.82}, 17));
    write(dir + "/venus.png", 512, 256, bands({0.95, 0.85, 0.6}, {0.8, 0.65, 0.4}, 4, 19));
    write(dir + "/jupiter.png", 1024, 512, bands({0.93, 0.85, 0.72}, {0.7, 0.45, 0.3}, 14, 23));
    write(dir + "/saturn.png", 1024, 512, bands({0.95, 0.88, 0.65}, {0.75, 0.65, 0.45}, 10, 29));
    write(dir + "/uranus.png", 512, 256, bands({0.7, 0.9, 0.92}, {0.55, 0.8, 0.85}, 6, 31));
    write(dir + "/neptune.png", 512, 256, bands({0.35, 0.5, 0.95}, {0.2, 0.3, 0.75}, 7, 37));
    write(dir + "/saturn_ring.png", 512, 8, saturn_ring);
  } catch (const cg::UserError& e) {
    std::fprintf(stderr, "make_textures: %s\n", e.what());
    return 1;
  }
  return 0;
}
