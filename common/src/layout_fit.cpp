// Matching a file's shape (its runs of lines alike) against every layout's counts. Each family
// below says, from the runs alone, whether the whole file is written that way; a family that does
// not fit says why, at the line where it stopped fitting.
#include <algorithm>

#include "layouts.hpp"

namespace cg::model_layouts {

namespace {

bool vertex_width(std::uint64_t w) { return w == 3 || w == 6 || w == 8; }

std::string lines_word(std::uint64_t n) { return grouped(n) + (n == 1 ? " line" : " lines"); }
std::string numbers_word(std::uint64_t n) { return grouped(n) + (n == 1 ? " number" : " numbers"); }

// A place in the runs: run `run`, `offset` lines into it.
class Cursor {
 public:
  explicit Cursor(const Shape& shape) : runs_(&shape.runs) {}
  bool at_end() const { return run_ >= runs_->size(); }
  const LineRun& run() const { return (*runs_)[run_]; }
  std::uint64_t left_in_run() const { return run().count - offset_; }
  bool last_run() const { return run_ + 1 == runs_->size(); }
  // The current run's remaining lines hold integers only.
  bool rest_integer() const { return left_in_run() <= run().integer_tail; }
  // Where the cursor stands, for a message: the current run's first line, or the file's last.
  int line() const { return at_end() ? runs_->back().last_line : run().first_line; }
  // Takes `n` lines of `width` numbers (no "i") from the current run; n == 0 takes nothing.
  bool take(std::uint64_t n, std::uint64_t width) {
    if (n == 0) return true;
    if (at_end() || run().i_prefix || run().width != width || left_in_run() < n) return false;
    offset_ += n;
    if (offset_ == run().count) ++run_, offset_ = 0;
    return true;
  }

 private:
  const std::vector<LineRun>* runs_;
  std::size_t run_ = 0;
  std::uint64_t offset_ = 0;
};

class Fitter {
 public:
  Fitter(const Shape& shape, const std::optional<LayoutChoice>& choice) : shape_(shape), choice_(choice) {}

  std::vector<Plan> run(Miss& why) {
    // (In this order: at a tie the first reason is kept, and a header's own reason says more than
    // "the first line is not a vertex line".)
    if (wants(Family::kTwoCounts)) fit_two_counts();
    if (wants(Family::kCountLines) || wants(Family::kCountOneLine) || wants(Family::kCountBlocks) ||
        wants(Family::kCountsBetween))
      fit_after_count();
    if (wants(Family::kILines)) fit_i_lines();
    if (wants(Family::kNine)) fit_nine();
    if (wants(Family::kLines)) fit_lines();
    why = miss_;
    return fits_;
  }

 private:
  bool wants(Family f) const { return !choice_ || choice_->family == f; }
  const std::vector<LineRun>& runs() const { return shape_.runs; }

  // Keeps the reason of the family that went furthest into the file (the first, at a tie).
  void miss(int line, std::string reason) {
    if (miss_.reason.empty() || line > miss_.line) miss_ = Miss{line, std::move(reason)};
  }
  Plan plan(Family f, const LineRun& vertex_run) const {
    Plan p;
    p.family = f;
    p.width = static_cast<int>(vertex_run.width);
    p.separator = vertex_run.separator;
    p.base = choice_ ? choice_->base : -1;
    return p;
  }
  // The file is more than `used` runs: the first line of the next one does not belong.
  void miss_extra(std::size_t used, const std::string& what) {
    const LineRun& r = runs()[used];
    miss(r.first_line, "line holds " + grouped(r.width) + (r.i_prefix ? " \"i\" numbers" : " numbers") + " after " +
                           what + ": no layout goes on so");
  }

  void fit_lines() {
    const LineRun& r = runs()[0];
    if (r.i_prefix || !vertex_width(r.width)) {
      miss(r.first_line, "the first line holds " + numbers_word(r.width) + ": not a vertex (3, 6 or 8), a count or counts");
      return;
    }
    if (runs().size() > 1) {
      if (runs()[1].i_prefix) return;  // i-lines' to judge
      return miss(runs()[1].first_line, "line holds " + numbers_word(runs()[1].width) + " where the lines before hold " +
                                            grouped(r.width));
    }
    if (r.count % 3 != 0)
      return miss(r.last_line, grouped(r.count) + " vertex lines are not a multiple of 3 (three lines a triangle)");
    Plan p = plan(Family::kLines, r);
    p.vertices = r.count;
    fits_.push_back(p);
  }

  void fit_nine() {
    const LineRun& r = runs()[0];
    if (r.width != 9 || r.i_prefix) return;  // fit_lines() says what the first line is not
    if (runs().size() > 1) return miss_extra(1, "lines of nine numbers (one triangle each)");
    Plan p = plan(Family::kNine, r);
    p.vertices = r.count * 3;
    fits_.push_back(p);
  }

  // The first line's count, when it is one (a single integer >= 0).
  std::optional<std::uint64_t> leading_count() const {
    const LineRun& r = runs()[0];
    if (r.width != 1 || r.i_prefix || r.count != 1 || !r.head[0] || *r.head[0] < 0) return std::nullopt;
    return static_cast<std::uint64_t>(*r.head[0]);
  }

  void fit_after_count() {
    const std::optional<std::uint64_t> count = leading_count();
    if (!count) return;
    if (runs().size() == 1) {
      if (*count == 0 && wants(Family::kCountLines)) {  // "0": no vertices, nothing to draw
        Plan p = plan(Family::kCountLines, runs()[0]);
        p.header_lines = 1;
        p.width = 3;
        fits_.push_back(p);
        return;
      }
      return miss(runs()[0].last_line, "the file holds a count and nothing after it");
    }
    const LineRun& body = runs()[1];
    if (wants(Family::kCountLines)) fit_count_lines(*count);
    if (wants(Family::kCountOneLine) && body.count == 1 && !body.i_prefix && body.width > 8) fit_count_one_line(*count);
    if (wants(Family::kCountBlocks)) fit_count_blocks(*count);
    if (wants(Family::kCountsBetween)) {
      Cursor c(shape_);
      c.take(1, 1);
      fit_indexed_body(c, Family::kCountsBetween, *count, std::nullopt);
    }
  }

  void fit_count_lines(std::uint64_t n) {
    const LineRun& body = runs()[1];
    if (!vertex_width(body.width) || body.i_prefix) {
      if (body.count != 1 || body.width <= 8)
        miss(body.first_line, "line holds " + numbers_word(body.width) + ": not a vertex line (3, 6 or 8)");
      return;
    }
    const std::uint64_t lines = body.count;
    if (runs().size() > 2) {
      // a count line or blocks further down belong to the other count families
      if (runs()[2].width == 1 || runs()[2].width == body.width || runs()[2].width == 2 || runs()[2].width == 3) return;
      return miss_extra(2, "the vertex lines");
    }
    Plan p = plan(Family::kCountLines, body);
    p.header_lines = 1;
    p.vertices = lines;
    if (lines == n) {
      p.counts_triangles = false;
    } else if (n > 0 && lines == 3 * n) {
      p.counts_triangles = true;
    } else {
      return miss(body.last_line, "the first line counts " + grouped(n) + ", and " + lines_word(lines) +
                                      " of vertices follow (neither that many vertices nor 3 x that many)");
    }
    if (lines % 3 != 0)
      return miss(body.last_line, grouped(lines) + " vertex lines are not a multiple of 3 (three lines a triangle)");
    fits_.push_back(p);
  }

  void fit_count_one_line(std::uint64_t n) {
    const LineRun& body = runs()[1];
    if (runs().size() > 2) return miss_extra(2, "the line of every number");
    for (const bool triangles : {false, true}) {
      const std::uint64_t vertices = triangles ? 3 * n : n;
      for (const int w : {3, 6, 8}) {
        if (vertices == 0 || body.width != vertices * static_cast<std::uint64_t>(w) || vertices % 3 != 0) continue;
        Plan p = plan(Family::kCountOneLine, body);
        p.header_lines = 1;
        p.vertices = vertices;
        p.width = w;
        p.counts_triangles = triangles;
        fits_.push_back(p);
        return;
      }
    }
    miss(body.first_line, "line holds " + grouped(body.width) + " numbers: not 3, 6 or 8 for each of the " + grouped(n) +
                              " vertices (or 3 x " + grouped(n) + ") the first line counts");
  }

  void fit_count_blocks(std::uint64_t n) {
    Cursor c(shape_);
    c.take(1, 1);
    if (n == 0 || !c.take(n, 3)) return;  // count-lines' message says what the lines are
    Plan p = plan(Family::kCountBlocks, runs()[1]);
    p.header_lines = 1;
    p.vertices = n;
    if (!c.at_end() && c.run().width == 3 && !c.run().i_prefix) {
      if (!c.take(n, 3))
        return miss(c.line(), "a block of normals needs " + lines_word(n) + " of 3 numbers after the positions");
      p.normal_block = true;
    }
    if (!c.at_end() && c.run().width == 2 && !c.run().i_prefix) {
      if (!c.take(n, 2))
        return miss(c.line(), "a block of texture coordinates needs " + lines_word(n) + " of 2 numbers");
      p.uv_block = true;
    }
    if (!p.normal_block && !p.uv_block) return;  // positions alone: count-lines
    if (!c.at_end()) {
      if (c.run().width == 1 || c.run().width == 3) return;  // a triangle count, indices: counts-between
      return miss(c.line(), "line holds " + numbers_word(c.run().width) + " after the blocks");
    }
    if (n % 3 != 0) return miss(runs()[0].first_line, "the count " + grouped(n) + " is not a multiple of 3 (three vertices a triangle)");
    fits_.push_back(p);
  }

  void fit_two_counts() {
    const LineRun& r = runs()[0];
    if (r.width != 2 || r.i_prefix || r.count != 1) return;
    if (!r.head[0] || !r.head[1] || *r.head[0] < 0 || *r.head[1] < 0)
      return miss(r.first_line, "the first line holds two numbers that are not counts (integers >= 0)");
    Cursor c(shape_);
    c.take(1, 2);
    fit_indexed_body(c, Family::kTwoCounts, static_cast<std::uint64_t>(*r.head[0]),
                     static_cast<std::uint64_t>(*r.head[1]));
  }

  // After the header: nV vertex lines, optional normal and texture-coordinate blocks, (for
  // counts-between, the index count line,) then the indices, to the end. Every way the blocks can
  // be read is tried; each that fits is a plan.
  void fit_indexed_body(const Cursor& start, Family family, std::uint64_t nv, std::optional<std::uint64_t> index_count) {
    if (start.at_end()) return miss(start.line(), "the file ends after its counts");
    const LineRun& vr = start.run();
    if (nv > 0 && (!vertex_width(vr.width) || vr.i_prefix))
      return miss(vr.first_line, "line holds " + numbers_word(vr.width) + ": not a vertex line (3, 6 or 8)");
    if (nv > 0 && start.left_in_run() < nv)
      return miss(vr.last_line, "the header counts " + grouped(nv) + " vertices; " + lines_word(start.left_in_run()) +
                                    " of " + grouped(vr.width) + " numbers follow");
    const bool normals_possible = nv > 0 && vr.width == 3, uv_possible = nv > 0 && vr.width != 8;
    for (const bool normals : {false, true}) {
      for (const bool uv : {false, true}) {
        if ((normals && !normals_possible) || (uv && !uv_possible)) continue;
        Cursor c = start;
        if (!c.take(nv, vr.width) || (normals && !c.take(nv, 3)) || (uv && !c.take(nv, 2))) continue;
        Plan p = plan(family, vr);
        p.header_lines = 1;
        p.vertices = nv;
        p.normal_block = normals;
        p.uv_block = uv;
        fit_indices(c, p, index_count);
      }
    }
  }

  void fit_indices(Cursor c, Plan p, std::optional<std::uint64_t> count) {
    if (!count) {  // counts-between: the count line comes first
      if (c.at_end() || c.run().width != 1 || c.run().i_prefix || !c.run().head[0] || *c.run().head[0] < 0) {
        if (p.family == Family::kCountsBetween && !c.at_end() && c.run().width == 1)
          miss(c.line(), "expected the index count after the vertices, got a line that is not a count");
        return;
      }
      count = static_cast<std::uint64_t>(*c.run().head[0]);
      p.middle_lines = 1;
      if (c.left_in_run() == 1) c.take(1, 1);
      else {  // one index a line: they share the count's run
        const std::uint64_t k = c.left_in_run() - 1;
        if (!c.last_run()) return miss_extra(runs().size() - 1, "the indices");
        if (k > c.run().integer_tail)
          return miss(c.run().last_line, "index lines must hold integers");
        return match_count(p, k, 1, *count, c.run().last_line);
      }
    }
    if (c.at_end()) return match_count(p, 0, 3, *count, runs().back().last_line);
    const LineRun& ir = c.run();
    if (ir.i_prefix || (ir.width != 3 && ir.width != 1)) {
      if (!p.normal_block && !p.uv_block)
        miss(ir.first_line, "line holds " + numbers_word(ir.width) + " where indices (3 a line, or 1) were expected");
      return;
    }
    if (!c.last_run()) return miss_extra(runs().size() - 1, "the indices");
    if (!c.rest_integer()) {
      if (!p.normal_block) miss(ir.last_line, "index lines must hold integers only (a vertex index)");
      return;
    }
    match_count(p, c.left_in_run(), static_cast<int>(ir.width), *count, ir.last_line);
  }

  // `lines` index lines of `width` numbers against the count the file states.
  void match_count(Plan p, std::uint64_t lines, int width, std::uint64_t count, int last_line) {
    const std::uint64_t indices = lines * static_cast<std::uint64_t>(width);
    if (indices % 3 != 0)
      return miss(last_line, grouped(indices) + " indices are not a multiple of 3 (three a triangle)");
    p.index_lines = lines;
    p.index_width = width;
    const int allowed = choice_ ? choice_->index_count : -1;
    if (allowed != 1 && count == indices / 3) {
      p.counts_triangles = true;
      fits_.push_back(p);
    } else if (allowed != 0 && count == indices && count > 0) {
      p.counts_triangles = false;
      fits_.push_back(p);
    } else {
      miss(last_line, "the file counts " + grouped(count) + (allowed == 0 ? " triangles" : allowed == 1 ? " indices" : "") +
                          ", and " + grouped(indices) + " indices (" + grouped(indices / 3) + " triangles) follow" +
                          (p.normal_block || p.uv_block ? " after the blocks" : ""));
    }
  }

  void fit_i_lines() {
    const LineRun& vr = runs()[0];
    if (runs().size() < 2 || !runs()[1].i_prefix || !vertex_width(vr.width) || vr.i_prefix) return;
    const LineRun& ir = runs()[1];
    if (runs().size() > 2) return miss_extra(2, "the i lines");
    if (ir.width != 1 && ir.width != 3)
      return miss(ir.first_line, "an i line holds " + numbers_word(ir.width) + ": one index (or three)");
    if (ir.integer_tail < ir.count) return miss(ir.last_line, "i lines must hold integers (vertex indices)");
    const std::uint64_t indices = ir.count * ir.width;
    if (indices % 3 != 0) return miss(ir.last_line, grouped(indices) + " indices are not a multiple of 3 (three a triangle)");
    Plan p = plan(Family::kILines, vr);
    p.vertices = vr.count;
    p.index_lines = ir.count;
    p.index_width = static_cast<int>(ir.width);
    fits_.push_back(p);
  }

  const Shape& shape_;
  const std::optional<LayoutChoice>& choice_;
  std::vector<Plan> fits_;
  Miss miss_;
};

}  // namespace

std::vector<Plan> fit_layouts(const Shape& shape, const std::optional<LayoutChoice>& choice, Miss& why) {
  return Fitter(shape, choice).run(why);
}

}  // namespace cg::model_layouts
