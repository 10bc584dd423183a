#pragma once
// One element's attributes, read the lenient way users' files need: names matched without case,
// each value asked for by a list of accepted names (the first is the canonical one, used in
// messages; the rest are aliases such as axisX for x), numbers checked to be whole, finite values.
// Every attribute that no call asked for is reported by warn_unknown(), so a typo never goes
// silent.
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>
#include <tinyxml2.h>

#include "scene/load_context.hpp"

namespace cg::scene {

using Names = std::initializer_list<std::string_view>;

class Attributes {
 public:
  Attributes(const tinyxml2::XMLElement& element, const LoadContext& ctx);

  bool has(Names names);
  // The raw value, or nullopt when absent. Marks the attribute as known.
  std::optional<std::string> text(Names names);
  // Throws "<tag> needs attribute NAME" when absent.
  std::string required_text(Names names);

  // A finite number. Throws when present but not a number (the value quoted), or NaN/inf.
  std::optional<float> optional_number(Names names);
  // Throws when absent, too.
  float number(Names names);
  float number_or(Names names, float fallback);
  // Required in the world dialects; `fallback` when absent in the old one (its files omit zeros).
  float component(Names names, float fallback);
  glm::vec3 vector(Names x, Names y, Names z, glm::vec3 fallback);

  // A positive, finite number of seconds ("time"); throws for <= 0.
  std::optional<double> optional_seconds(Names names);
  // A positive integer (window sizes); throws otherwise.
  int positive_int(Names names, int max);
  // true|false|1|0 in any case; absent: false. Throws on anything else.
  bool flag(Names names);

  // Warns "unknown attribute NAME on <tag> ignored" for each attribute never asked for.
  void warn_unknown() const;

  int line() const { return element_.GetLineNum(); }

 private:
  // Index into attrs_ of the first attribute matching `names`, or -1; marks matches as used and
  // warns about a second match (e.g. both x and X).
  int find(Names names);
  [[noreturn]] void fail_value(int index, std::string_view why) const;

  const tinyxml2::XMLElement& element_;
  const LoadContext& ctx_;
  std::vector<const tinyxml2::XMLAttribute*> attrs_;
  std::vector<bool> used_;
};

}  // namespace cg::scene
