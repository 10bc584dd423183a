#include "scene/load_context.hpp"

#include <cstdio>

#include "cg/text.hpp"

namespace cg::scene {

void LoadContext::warn(int line, const std::string& what) const { add_warning(at(line).str() + ": warning: " + what); }

void LoadContext::add_warning(std::string full) const {
  if (!warnings) return;
  if (warnings->size() >= kMaxWarnings) {
    ++warnings_dropped;
    return;
  }
  warnings->push_back(std::move(full));
}

void LoadContext::assume(Assumption kind, int line, const std::string& refusal, const std::string& reading) const {
  if (strict) fail(line, refusal);
  Tally& tally = tallies[static_cast<std::size_t>(kind)];
  if (tally.count++ > 0 || !warnings) return;
  tally.warning = warnings->size();
  warnings->push_back(at(line).str() + ": warning: " + refusal + "; " + reading);
}

void LoadContext::finish_warnings() const {
  if (!warnings) return;
  for (const Tally& tally : tallies)
    if (tally.count > 1) {
      const std::size_t more = tally.count - 1;
      (*warnings)[tally.warning] += " (and " + grouped(more) + " more like it)";
    }
  if (warnings_dropped > 0)
    warnings->push_back(at(0).str() + ": warning: \u2026 and " + grouped(warnings_dropped) + " more warning" +
                        (warnings_dropped == 1 ? "" : "s"));
}

void LoadContext::fail(int line, const std::string& what) const { throw UserError(at(line), what); }

void LoadContext::unknown_element(const tinyxml2::XMLElement& e) const {
  warn(e.GetLineNum(), "unknown element " + tag(e) + " ignored");
}

bool is(const tinyxml2::XMLElement& e, std::string_view name) { return iequals(e.Name(), name); }

std::string tag(const tinyxml2::XMLElement& e) {
  std::string out(1, '<');
  out.append(shown_name(e.Name())).push_back('>');
  return out;
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

}  // namespace cg::scene
