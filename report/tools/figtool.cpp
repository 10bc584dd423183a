// figtool: the report's small figure maker (stb only, no other dependency).
//
//   figtool bars OUT.png DATA.tsv
//       A horizontal bar chart. DATA.tsv: line 1 the title, line 2 the unit (shown on the axis),
//       line 3 the series names separated by tabs (one or two series), then one row a bar group:
//       label<TAB>value[<TAB>value2]. Lines starting with '#' are skipped. Width 512 px.
//   figtool montage OUT.png COLUMNS CAPTION IMAGE [CAPTION IMAGE ...]
//       Images side by side, COLUMNS a row, each with its caption underneath. Every image is
//       drawn at the size of the first one (nearest-neighbour), so give images of one size.
//   figtool crop IN.png OUT.png X Y W H
//       The W x H rectangle of IN whose top-left pixel is (X, Y) (less where IN ends sooner).
//   figtool wirescore FRAME.png X Y W H RENDER.png [RENDER.png ...]
//       For line drawings (wireframes): the F-score of each W x H RENDER against the W x H area of
//       FRAME at (X, Y), one "RENDER F" line each. A pixel is drawn when a channel is above 40;
//       precision is the share of the render's drawn pixels within 2 px (8-neighbour steps) of
//       one of the frame's, recall the same the other way, F their harmonic mean.
//   figtool checker OUT.png
//       A 256 x 256 texture test image: 8 x 8 cells, red grows with u (left to right), green with
//       v (bottom to top: the top row is v = 1), labelled, so a mapping's orientation shows.
//
// Text is stb_easy_font's bitmap font, drawn at 1 or 2 pixels a font unit.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#include <stb/stb_easy_font.h>

namespace {

struct Rgb {
  unsigned char r, g, b;
};

struct Canvas {
  int w, h;
  std::vector<unsigned char> px;
  Canvas(int width, int height, Rgb bg) : w(width), h(height), px(static_cast<std::size_t>(width) * height * 3) {
    for (int i = 0; i < w * h; ++i) px[3 * i] = bg.r, px[3 * i + 1] = bg.g, px[3 * i + 2] = bg.b;
  }
  void rect(int x0, int y0, int x1, int y1, Rgb c) {  // [x0, x1) x [y0, y1)
    x0 = std::max(x0, 0), y0 = std::max(y0, 0), x1 = std::min(x1, w), y1 = std::min(y1, h);
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        unsigned char* p = &px[3 * (static_cast<std::size_t>(y) * w + x)];
        p[0] = c.r, p[1] = c.g, p[2] = c.b;
      }
  }
  // Text with its top-left corner at (x, y), `scale` pixels a font unit.
  void text(int x, int y, const std::string& s, Rgb c, int scale = 1) {
    static char buffer[99999];
    std::string copy = s;
    const int quads = stb_easy_font_print(0, 0, copy.data(), nullptr, buffer, sizeof buffer);
    for (int q = 0; q < quads; ++q) {
      const float* v = reinterpret_cast<const float*>(buffer + q * 4 * 16);
      // A quad's four vertices, 16 bytes apart (x, y, z, colour): axis-aligned rectangles.
      const float qx0 = v[0], qy0 = v[1], qx1 = v[8], qy1 = v[9];
      rect(x + static_cast<int>(std::lround(qx0 * scale)), y + static_cast<int>(std::lround(qy0 * scale)),
           x + static_cast<int>(std::lround(qx1 * scale)), y + static_cast<int>(std::lround(qy1 * scale)), c);
    }
  }
  static int text_width(const std::string& s, int scale = 1) {
    std::string copy = s;
    return stb_easy_font_width(copy.data()) * scale;
  }
  bool save(const std::string& path) const {
    return stbi_write_png(path.c_str(), w, h, 3, px.data(), w * 3) != 0;
  }
};

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, sep)) out.push_back(field);
  return out;
}

std::string number(double v) {
  char buf[32];
  if (v != 0 && std::fabs(v) < 0.1) std::snprintf(buf, sizeof buf, "%.3g", v);
  else if (std::fabs(v) < 10) std::snprintf(buf, sizeof buf, "%.2f", v);
  else if (std::fabs(v) < 1000) std::snprintf(buf, sizeof buf, "%.1f", v);
  else std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

int bars(const std::string& out, const std::string& data) {
  std::ifstream in(data);
  if (!in) return std::fprintf(stderr, "figtool: cannot read %s\n", data.c_str()), 1;
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') lines.push_back(l);
  if (lines.size() < 4) return std::fprintf(stderr, "figtool: %s: needs title, unit, series, rows\n", data.c_str()), 1;
  const std::string title = lines[0], unit = lines[1];
  const std::vector<std::string> series = split(lines[2], '\t');
  struct Row {
    std::string label;
    std::vector<double> values;
  };
  std::vector<Row> rows;
  double top = 0;
  for (std::size_t i = 3; i < lines.size(); ++i) {
    auto f = split(lines[i], '\t');
    Row r{f[0], {}};
    for (std::size_t k = 1; k < f.size() && k <= series.size(); ++k) {
      r.values.push_back(std::atof(f[k].c_str()));
      top = std::max(top, r.values.back());
    }
    rows.push_back(r);
  }
  if (top <= 0) top = 1;
  const Rgb colours[2] = {{70, 130, 200}, {230, 140, 40}};
  const int n = static_cast<int>(series.size());
  const int bar_h = 12, gap = 8, width = 512;
  int label_w = 0;
  for (const Row& r : rows) label_w = std::max(label_w, Canvas::text_width(r.label));
  label_w += 10;
  const int plot_x = label_w, plot_w = width - label_w - 60;
  const int header = 44, group_h = n * bar_h + gap;
  const int height = header + static_cast<int>(rows.size()) * group_h + 24;
  Canvas c(width, height, {255, 255, 255});
  const Rgb ink{30, 30, 30}, grey{200, 200, 200};
  c.text(8, 6, title, ink, 2);
  int lx = 8;
  for (int k = 0; k < n; ++k) {  // legend
    c.rect(lx, 28, lx + 10, 38, colours[k]);
    c.text(lx + 14, 29, series[k], ink);
    lx += 14 + Canvas::text_width(series[k]) + 16;
  }
  c.text(width - 8 - Canvas::text_width(unit), 29, unit, ink);
  for (int g = 0; g <= 4; ++g) {  // grid lines at quarters of the top value
    const int x = plot_x + plot_w * g / 4;
    c.rect(x, header - 2, x + 1, height - 20, grey);
    const std::string t = number(top * g / 4);
    c.text(std::min(x - Canvas::text_width(t) / 2, width - Canvas::text_width(t) - 2), height - 16, t, ink);
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const int y = header + static_cast<int>(i) * group_h;
    c.text(4, y + (n * bar_h) / 2 - 4, rows[i].label, ink);
    for (std::size_t k = 0; k < rows[i].values.size(); ++k) {
      const double v = rows[i].values[k];
      const int yy = y + static_cast<int>(k) * bar_h;
      const int len = static_cast<int>(std::lround(plot_w * v / top));
      c.rect(plot_x, yy, plot_x + std::max(len, 1), yy + bar_h - 2, colours[k % 2]);
      c.text(plot_x + len + 3, yy + 1, number(v), ink);
    }
  }
  if (!c.save(out)) return std::fprintf(stderr, "figtool: cannot write %s\n", out.c_str()), 1;
  return 0;
}

int montage(const std::string& out, int columns, const std::vector<std::string>& items) {
  struct Cell {
    std::string caption;
    int w, h;
    unsigned char* px;
  };
  std::vector<Cell> cells;
  for (std::size_t i = 0; i + 1 < items.size(); i += 2) {
    int w, h, comp;
    unsigned char* px = stbi_load(items[i + 1].c_str(), &w, &h, &comp, 3);
    if (!px) return std::fprintf(stderr, "figtool: cannot read %s\n", items[i + 1].c_str()), 1;
    cells.push_back({items[i], w, h, px});
  }
  if (cells.empty() || columns < 1) return std::fprintf(stderr, "figtool: montage needs images\n"), 1;
  const int cw = cells[0].w, ch = cells[0].h, caption_h = 16, pad = 2;
  const int cols = std::min(columns, static_cast<int>(cells.size()));
  const int rows = (static_cast<int>(cells.size()) + cols - 1) / cols;
  Canvas c(cols * (cw + pad) + pad, rows * (ch + caption_h + pad) + pad, {255, 255, 255});
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const int x0 = pad + static_cast<int>(i % cols) * (cw + pad);
    const int y0 = pad + static_cast<int>(i / cols) * (ch + caption_h + pad);
    const Cell& cell = cells[i];
    for (int y = 0; y < ch; ++y)
      for (int x = 0; x < cw; ++x) {
        const int sx = x * cell.w / cw, sy = y * cell.h / ch;
        const unsigned char* s = &cell.px[3 * (static_cast<std::size_t>(sy) * cell.w + sx)];
        unsigned char* d = &c.px[3 * (static_cast<std::size_t>(y0 + y) * c.w + x0 + x)];
        d[0] = s[0], d[1] = s[1], d[2] = s[2];
      }
    const int tw = Canvas::text_width(cell.caption);
    c.text(x0 + (cw - tw) / 2, y0 + ch + 4, cell.caption, {30, 30, 30});
    stbi_image_free(cell.px);
  }
  if (!c.save(out)) return std::fprintf(stderr, "figtool: cannot write %s\n", out.c_str()), 1;
  return 0;
}

int crop(const std::string& in, const std::string& out, int x0, int y0, int w, int h) {
  int iw, ih, comp;
  unsigned char* px = stbi_load(in.c_str(), &iw, &ih, &comp, 3);
  if (!px) return std::fprintf(stderr, "figtool: cannot read %s\n", in.c_str()), 1;
  w = std::min(w, iw - x0), h = std::min(h, ih - y0);  // a smaller image: as much as it has
  if (x0 < 0 || y0 < 0 || w < 1 || h < 1) {
    stbi_image_free(px);
    return std::fprintf(stderr, "figtool: crop outside %s (%dx%d)\n", in.c_str(), iw, ih), 1;
  }
  Canvas c(w, h, {0, 0, 0});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k)
        c.px[3 * (static_cast<std::size_t>(y) * w + x) + k] = px[3 * (static_cast<std::size_t>(y0 + y) * iw + x0 + x) + k];
  stbi_image_free(px);
  return c.save(out) ? 0 : 1;
}

int checker(const std::string& out) {
  const int size = 256, cells = 8, cell = size / cells;
  Canvas c(size, size, {0, 0, 0});
  for (int j = 0; j < cells; ++j)      // j = 0 is the top row
    for (int i = 0; i < cells; ++i) {
      const double u = (i + 0.5) / cells, v = 1.0 - (j + 0.5) / cells;
      const bool odd = (i + j) % 2 != 0;
      const Rgb colour{static_cast<unsigned char>(40 + 215 * u), static_cast<unsigned char>(40 + 215 * v),
                       static_cast<unsigned char>(odd ? 60 : 200)};
      c.rect(i * cell, j * cell, (i + 1) * cell, (j + 1) * cell, colour);
    }
  const Rgb ink{255, 255, 255};
  c.text(size / 2 - Canvas::text_width("TOP v=1", 2) / 2, 8, "TOP v=1", ink, 2);
  c.text(size / 2 - Canvas::text_width("v=0", 2) / 2, size - 22, "v=0", ink, 2);
  c.text(6, size / 2 - 6, "u=0", ink, 2);
  c.text(size - 6 - Canvas::text_width("u=1", 2), size / 2 - 6, "u=1", ink, 2);
  return c.save(out) ? 0 : 1;
}

// Drawn pixels of the W x H area at (x0, y0), and each pixel's step distance (capped at 3) to
// the nearest drawn one.
struct Lines {
  std::vector<char> drawn;
  std::vector<int> distance;
};

bool read_lines(const std::string& path, int x0, int y0, int w, int h, Lines& out) {
  int iw = 0, ih = 0, n = 0;
  unsigned char* p = stbi_load(path.c_str(), &iw, &ih, &n, 3);
  if (!p) return std::fprintf(stderr, "figtool: cannot read %s\n", path.c_str()), false;
  out.drawn.assign(static_cast<std::size_t>(w) * h, 0);
  out.distance.assign(out.drawn.size(), 3);
  std::vector<std::size_t> queue;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x + x0 >= iw || y + y0 >= ih) continue;
      const unsigned char* q = p + 3 * (static_cast<std::size_t>(y + y0) * iw + (x + x0));
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      if (q[0] > 40 || q[1] > 40 || q[2] > 40) out.drawn[i] = 1, out.distance[i] = 0, queue.push_back(i);
    }
  stbi_image_free(p);
  for (std::size_t k = 0; k < queue.size(); ++k) {  // breadth first: distances in steps
    const std::size_t i = queue[k];
    const int x = static_cast<int>(i % w), y = static_cast<int>(i / w), d = out.distance[i];
    if (d >= 2) continue;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const std::size_t j = static_cast<std::size_t>(ny) * w + nx;
        if (out.distance[j] > d + 1) out.distance[j] = d + 1, queue.push_back(j);
      }
  }
  return true;
}

int wirescore(const std::string& frame, int x0, int y0, int w, int h, const std::vector<std::string>& renders) {
  Lines theirs;
  if (w <= 0 || h <= 0 || !read_lines(frame, x0, y0, w, h, theirs)) return 1;
  for (const std::string& r : renders) {
    Lines ours;
    if (!read_lines(r, 0, 0, w, h, ours)) return 1;
    long n_ours = 0, n_theirs = 0, hit_ours = 0, hit_theirs = 0;
    for (std::size_t i = 0; i < ours.drawn.size(); ++i) {
      if (ours.drawn[i]) ++n_ours, hit_ours += theirs.distance[i] <= 2;
      if (theirs.drawn[i]) ++n_theirs, hit_theirs += ours.distance[i] <= 2;
    }
    const double precision = n_ours ? static_cast<double>(hit_ours) / n_ours : 0;
    const double recall = n_theirs ? static_cast<double>(hit_theirs) / n_theirs : 0;
    const double f = precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0;
    std::printf("%s %.4f\n", r.c_str(), f);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> a(argv + 1, argv + argc);
  if (a.size() == 3 && a[0] == "bars") return bars(a[1], a[2]);
  if (a.size() == 2 && a[0] == "checker") return checker(a[1]);
  if (a.size() == 7 && a[0] == "crop")
    return crop(a[1], a[2], std::atoi(a[3].c_str()), std::atoi(a[4].c_str()), std::atoi(a[5].c_str()),
                std::atoi(a[6].c_str()));
  if (a.size() >= 7 && a[0] == "wirescore")
    return wirescore(a[1], std::atoi(a[2].c_str()), std::atoi(a[3].c_str()), std::atoi(a[4].c_str()),
                     std::atoi(a[5].c_str()), std::vector<std::string>(a.begin() + 6, a.end()));
  if (a.size() >= 5 && a[0] == "montage" && a.size() % 2 == 1)
    return montage(a[1], std::atoi(a[2].c_str()), std::vector<std::string>(a.begin() + 3, a.end()));
  std::fprintf(stderr,
               "usage: figtool bars OUT.png DATA.tsv\n"
               "       figtool montage OUT.png COLUMNS CAPTION IMAGE [CAPTION IMAGE ...]\n"
               "       figtool crop IN.png OUT.png X Y W H\n"
               "       figtool wirescore FRAME.png X Y W H RENDER.png [RENDER.png ...]\n"
               "       figtool checker OUT.png\n");
  return 2;
}
