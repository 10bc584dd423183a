#pragma once
// One element's attributes, read the way course engines read them: names matched without case,
// each value asked for by a list of accepted names (the first is the canonical one, used in
// messages; the rest are aliases such as axisX for x), numbers read as C's atof reads them, each
// such reading an assumption of the LoadContext (a warning, or under --strict today's error).
// Every attribute that no call asked for is reported by warn_unknown(), so a typo never goes
// silent.
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <tinyxml2.h>

#include "cg/text.hpp"
#include "scene/load_context.hpp"

namespace cg::scene {

using Names = std::initializer_list<std::string_view>;

// A timed transform's time: how long one lap or turn takes, and whether the file's time was
// negative (the motion runs the other way).
struct Duration {
  double seconds = 1.0;  // > 0
  bool backwards = false;
};

class Attributes {
 public:
  Attributes(const tinyxml2::XMLElement& element, const LoadContext& ctx);

  bool has(Names names);
  // The raw value, or nullopt when absent. Marks the attribute as known.
  std::optional<std::string> text(Names names);
  // Throws "<tag> needs attribute NAME" when absent.
  std::string required_text(Names names);

  // A finite number, or nullopt when absent. Text that is not wholly a number is read as atof
  // reads it (an assumption); NaN, infinities and values past float range are refused.
  std::optional<float> optional_number(Names names);
  // Absent: the assumption "<tag> needs attribute NAME", read as `fallback`.
  float number(Names names, float fallback);
  float number_or(Names names, float fallback);
  // Absent: `fallback`, silently in the old dialect (its files omit zeros), as an assumption in
  // the world dialects.
  float component(Names names, float fallback);
  glm::vec3 vector(Names x, Names y, Names z, glm::vec3 fallback);

  // A timed transform's "time": refused when zero, an assumption when negative.
  std::optional<Duration> optional_duration(Names names);
  // A positive integer (window sizes), read as atoi reads it; throws when outside 1..max.
  int positive_int(Names names, int max);
  // true|false|1|0 in any case; absent: false. Throws on anything else.
  bool flag(Names names);

  // Warns "unknown attribute NAME on <tag> ignored" for each attribute never asked for.
  void warn_unknown() const;

  int line() const { return element_.GetLineNum(); }
  const tinyxml2::XMLElement& element() const { return element_; }

 private:
  // Index into attrs_ of the first attribute matching `names`, or -1; marks matches as used and
  // warns about a second match (e.g. both x and X).
  int find(Names names);
  // "attribute NAME of <tag> is "VALUE", why".
  std::string value_message(int index, std::string_view why) const;
  [[noreturn]] void fail_value(int index, std::string_view why) const;
  // The value of attrs_[index] as a number of `type`, read leniently (see optional_number).
  double lenient_number(int index, NumberType type);

  const tinyxml2::XMLElement& element_;
  const LoadContext& ctx_;
  std::vector<const tinyxml2::XMLAttribute*> attrs_;
  std::vector<bool> used_;
};

}  // namespace cg::scene
