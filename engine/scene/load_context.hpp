#pragma once
// What every part of the loader shares while one scene file loads: its name (for messages), its
// dialect, whether it reads strictly, and the warnings gathered so far.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include <tinyxml2.h>

#include "cg/error.hpp"
#include "scene/assumptions.hpp"
#include "scene/scene.hpp"

namespace cg::scene {

// Warnings kept per load; the rest are counted, and one line says how many (a file with 100 000
// unknown attributes gives ten warnings and "... and 99 990 more"). Assumption warnings (one a
// kind) are always kept.
inline constexpr std::size_t kMaxWarnings = 10;

struct LoadContext {
  std::string file;
  Dialect dialect = Dialect::kWorld;
  std::vector<std::string>* warnings = nullptr;
  bool strict = false;  // every assumption is an error
  mutable std::size_t warnings_dropped = 0;  // past kMaxWarnings

  SourcePos at(int line) const { return SourcePos{file, line}; }
  SourcePos at(const tinyxml2::XMLElement& e) const { return at(e.GetLineNum()); }
  // Appends "file:line: warning: what" (the first kMaxWarnings; later ones are counted).
  void warn(int line, const std::string& what) const;
  // Appends a warning already written in full ("where: warning: what"), under the same cap: for
  // warnings about the files the scene names, which speak of the place that names them.
  void add_warning(std::string full) const;
  // An assumption of `kind` at `line`. Strict: throws UserError "file:line: refusal". Otherwise
  // the first of its kind warns "file:line: warning: refusal; reading" and later ones are
  // counted, for finish_warnings to add "(and N more like it)".
  void assume(Assumption kind, int line, const std::string& refusal, const std::string& reading) const;
  // Completes the warnings: the counts of repeated assumptions, and "file: warning: ... and N
  // more warnings" when warnings were dropped.
  void finish_warnings() const;
  // Throws UserError "file:line: what".
  [[noreturn]] void fail(int line, const std::string& what) const;
  [[noreturn]] void fail(const tinyxml2::XMLElement& e, const std::string& what) const {
    fail(e.GetLineNum(), what);
  }
  // Warns "unknown element <name>" (the name as written).
  void unknown_element(const tinyxml2::XMLElement& e) const;

  // Per assumption kind: the index in *warnings of its warning, and how often it was assumed.
  struct Tally {
    std::size_t warning = 0;
    std::size_t count = 0;
  };
  mutable std::array<Tally, kAssumptionKinds> tallies{};
};

// True when the element's name is `name`, without regard to case.
bool is(const tinyxml2::XMLElement& e, std::string_view name);
// "<name>" as written in the file, for messages (escaped and shortened: see cg::shown_name).
std::string tag(const tinyxml2::XMLElement& e);
// A number as a message shows it: "60", "0.5", "1e+06".
std::string number_text(double v);

}  // namespace cg::scene
