#pragma once
// Image comparison for the golden-image and conformance tests. The rules live here, once.
#include <string>

#include "cg/image.hpp"

namespace cg::test {

// Golden rule: a pixel differs when any channel differs by more than kChannelTolerance; images
// match when at most kMaxDifferingPixelShare of their pixels differ. Renders by the same Mesa
// build are bit-identical (zero differing pixels); the tolerance absorbs rounding changes in
// another Mesa version, and is far below what a visible change makes: a colour 10/255 off
// changes every pixel of the model, a shift of a few pixels changes its whole outline.
inline constexpr int kChannelTolerance = 3;
inline constexpr double kMaxDifferingPixelShare = 0.0005;  // 0.05 %: 131 pixels of 512x512

struct GoldenDiff {
  bool same_size = false;
  long differing_pixels = 0;
  int max_channel_difference = 0;
};

GoldenDiff golden_diff(const Image& actual, const Image& expected);
// The golden rule above applied to a diff of images of `width` x `height`.
bool golden_matches(const GoldenDiff& diff, int width, int height);
// A picture of where two images differ: grey copy of `expected`, differing pixels in red.
Image diff_image(const Image& actual, const Image& expected);

// Compares `actual` with tests/golden/<name>.png. On mismatch writes <name>-actual.png,
// -expected.png and -diff.png under <build>/test-output/golden/ and returns a message that says
// where; returns "" on a match. With CG_BLESS=1 in the environment it writes `actual` as the new
// golden instead (and returns "").
std::string check_golden(const std::string& name, const Image& actual);

// Wireframe comparison for the staff screenshots: pixels brighter than `threshold` (any channel)
// are "drawn". precision = share of our drawn pixels within `radius` px of a drawn pixel of theirs;
// recall = the same the other way; f_score = their harmonic mean.
struct WireScore {
  double precision = 0, recall = 0, f_score = 0;
  long ours = 0, theirs = 0;
};
WireScore wire_score(const Image& ours, const Image& theirs, int radius = 2, int threshold = 60);

// Filled comparison (phase 4): coverage = IoU of the non-black areas; colour = mean absolute
// channel difference (0..255) over pixels drawn in both.
struct FillScore {
  double coverage_iou = 0, mean_colour_difference = 0;
};
FillScore fill_score(const Image& ours, const Image& theirs, int threshold = 12);

// Of the pixels drawn in both images (as fill_score counts them), the share whose colour differs
// by more than `tolerance` (0..255) in some channel: a wrong colour or a small shift of one model
// over another shows here even where the mean over the whole picture hardly moves.
double differing_share(const Image& ours, const Image& theirs, int tolerance, int threshold = 12);

// For textured pictures, where two renders of one texture differ pixel by pixel with the
// sub-pixel phase of their sampling however alike they look:
//  - block_colour_difference: the mean absolute channel difference (0..255) of the two images'
//    mean colours over `block` x `block` squares drawn in both (colour and shading, not phase);
//  - texture_detail: the mean absolute Laplacian of luminance (0..1020) over the drawn pixels of
//    one image, with their four neighbours drawn too (how sharp the textures are: mipmapped
//    minification halves it).
double block_colour_difference(const Image& ours, const Image& theirs, int block = 8, int threshold = 12);
double texture_detail(const Image& image, int threshold = 12);

// The staff screenshots are whole windows, usually 514x544 with the drawing area at (1, 31), but
// some were cut a few pixels differently (test_2_2 is 515 wide, test_2_3 540 high and starts at
// row 30, test_2_4 has no left frame). Finds the drawing area's top-left corner: below the white
// title bar, right of the grey frame where there is one.
struct DrawingArea {
  int x = 0, y = 0;
};
DrawingArea staff_drawing_area(const Image& window);
// The width x height area at (x, y); what lies outside the image comes out black.
Image crop(const Image& image, int x, int y, int width, int height);

}  // namespace cg::test
