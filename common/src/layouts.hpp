#pragma once
// Internal to cg_common's model readers: the layouts other groups' generators write (headerless
// vertex lines, a count first, blocks, indexed with counts, `i<K>` lines, nine numbers a line),
// told apart by the shape of the WHOLE file, never by its first line alone (docs/formats.md).
//
// Reading such a file takes two passes over its lines: scan_shape() classifies every line (how
// many numbers it holds, whether they are integers) into runs of lines alike, fit_layouts()
// matches the runs against every layout's counts, and read_layout() parses the one that fits.
// Nothing is allocated from a count before the scan has shown the lines that back it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cg/mesh.hpp"
#include "model_text.hpp"

namespace cg::model_layouts {

using model_text::LineReader;

// ---- Fields --------------------------------------------------------------------------------
// The fields of a data line: numbers separated by spaces, tabs, commas or semicolons. A line whose
// first field starts with "i" (`i12`, `i 12`) is an index line: the "i" is not a field.
class Fields {
 public:
  explicit Fields(std::string_view line);
  bool i_prefix() const { return i_prefix_; }
  bool next(std::string_view& field);

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
  bool i_prefix_ = false;
};

// ---- Shape ---------------------------------------------------------------------------------
enum class Separator : std::uint8_t { kSpace, kSemicolon, kComma };

// Consecutive non-blank lines with the same number of fields and the same prefix.
struct LineRun {
  int first_line = 0;             // line numbers as LineReader counts them (1-based)
  int last_line = 0;
  std::uint64_t count = 0;        // lines in the run
  std::uint64_t width = 0;        // numbers on each line
  bool i_prefix = false;          // every line starts with "i"
  std::uint64_t integer_tail = 0; // how many of the run's last lines hold integers only
  std::array<std::optional<long long>, 2> head;  // the first line's first two numbers, if integers
  Separator separator = Separator::kSpace;       // as the run's first line writes them
};

struct Shape {
  std::vector<LineRun> runs;
};

// No layout has more runs than this; a file with more is none of them.
inline constexpr std::size_t kMaxRuns = 64;

// Classifies every line from `first` (already read) to the end. Throws UserError at the first
// field that is not written as a number (with the number grammar's reason: "nan" is not a finite
// number), and when the lines change shape more than kMaxRuns times.
Shape scan_shape(LineReader& r, std::string_view first);

// ---- Layouts -------------------------------------------------------------------------------
enum class Family : std::uint8_t {
  kLines,          // x y z lines (or 6 or 8 numbers), no header
  kCountLines,     // a count, then vertex lines
  kCountOneLine,   // a count, then every number on one line
  kCountBlocks,    // a count N, then N positions, N normals and/or N texture coordinates
  kTwoCounts,      // "nV nT" or "nV nI", nV vertex lines, optional blocks, indices
  kCountsBetween,  // nV, nV vertex lines, optional blocks, nT (or nI), indices
  kILines,         // vertex lines, then one "i<K>" line per index
  kNine,           // one triangle a line: nine numbers
};

// What a user names with layout="NAME" or --model-layout NAME (see layout_names()).
struct LayoutChoice {
  Family family = Family::kLines;
  int index_count = -1;  // kTwoCounts/kCountsBetween: 0 the count counts triangles, 1 indices, -1 either
  int base = -1;         // indexed families: first index 0 or 1; -1: decided from the indices' range
};

// How to read one file: the result of fitting a layout to its shape.
struct Plan {
  Family family = Family::kLines;
  int header_lines = 0;          // lines before the vertex block
  std::uint64_t vertices = 0;    // vertex lines (kCountOneLine: vertices on its one line)
  int width = 3;                 // numbers on a vertex line: 3, 6 or 8 (kNine: 9)
  bool normal_block = false;     // nV normal lines (3 numbers) follow the vertex lines
  bool uv_block = false;         // nV texture-coordinate lines (2 numbers) follow
  int middle_lines = 0;          // lines between the blocks and the indices (kCountsBetween: 1)
  std::uint64_t index_lines = 0; // lines of indices
  int index_width = 0;           // numbers on an index line (1 or 3); 0: not indexed
  bool counts_triangles = false; // the count states triangles (not vertices or indices)
  int base = -1;                 // see LayoutChoice
  Separator separator = Separator::kSpace;
};

// Every plan of `choice`'s family (or of every family, when `choice` is empty) that the shape
// fits. When none fits, `why` holds the reason of the family that fitted furthest, at its line.
struct Miss {
  int line = 0;
  std::string reason;
};
std::vector<Plan> fit_layouts(const Shape& shape, const std::optional<LayoutChoice>& choice, Miss& why);

// Parses the file as `plan` says, from its first line. The indices' base is decided here when the
// plan leaves it open (a 0 among them: 0-based; nV: 1-based); `plan.base` is set to what was used.
// Throws UserError at the line of any bad number or index.
Mesh read_layout(LineReader& r, Plan& plan);

// ---- Names and words -----------------------------------------------------------------------
// The layout names users write, in the order docs/formats.md lists them, and what each means.
struct LayoutName {
  std::string_view name;
  std::string_view meaning;
};
const std::vector<LayoutName>& layout_names();
// The choice a name (with an optional "-0based" or "-1based" suffix) stands for; empty when the
// name is "ours" or "obj" or unknown (see model_read.cpp).
std::optional<LayoutChoice> choice_for_name(std::string_view name);
// The name that selects exactly `plan` (base included where it has one).
std::string name_of(const Plan& plan);
// The words a report uses for `plan`: "count, then x y z lines".
std::string describe(const Plan& plan);

}  // namespace cg::model_layouts
