#include "view/time_window.hpp"

#include <algorithm>
#include <cmath>

namespace cg::view {

TimeSpan span_holding(double t, double length) {
  if (!(length > 0.0)) return {t, 1.0};
  return {std::floor(t / length) * length, length};
}

double selection_period(const scene::Scene& scene, const Selection& selection) {
  if (selection.group < 0 || selection.group >= static_cast<int>(scene.groups.size())) return 0.0;
  for (int g = selection.group; g >= 0; g = scene.groups[static_cast<std::size_t>(g)].parent) {
    for (const scene::Transform& t : scene.groups[static_cast<std::size_t>(g)].transforms) {
      if (const auto* r = std::get_if<scene::TimedRotate>(&t.op)) return std::abs(r->period);
      if (const auto* p = std::get_if<scene::TimedTranslate>(&t.op)) return std::abs(p->period);
    }
  }
  return 0.0;
}

double zoomed_in(double span) { return std::max(kMinScrubSpan, span / kZoomFactor); }

double zoomed_out(double span, double cycle) { return std::min(cycle, span * kZoomFactor); }

}  // namespace cg::view
