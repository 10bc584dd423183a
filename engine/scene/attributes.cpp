#include "scene/attributes.hpp"

#include <cmath>

#include "scene/leading_number.hpp"

namespace cg::scene {

namespace {

std::optional<double> parse_as(std::string_view v, NumberType type) {
  switch (type) {
    case NumberType::kFloat:
      if (const std::optional<float> f = parse_float(v)) return *f;
      return std::nullopt;
    case NumberType::kDouble:
      return parse_double(v);
    case NumberType::kInteger:
      if (const std::optional<long long> n = parse_int(v)) return static_cast<double>(*n);
      return std::nullopt;
  }
  return std::nullopt;
}

// What the reading of `prefix` (the number at the start of `value`) leaves out, for a warning.
std::string prefix_reading(std::string_view value, std::string_view prefix, double read) {
  std::string out = "read as " + number_text(read) + ": the text after the number is ignored, as C's atof does";
  const std::string_view rest = value.substr(prefix.size());
  if (rest.size() > 1 && rest[0] == ',' && rest[1] >= '0' && rest[1] <= '9')
    out += " (a decimal comma is not read as a point)";
  return out;
}

}  // namespace

Attributes::Attributes(const tinyxml2::XMLElement& element, const LoadContext& ctx)
    : element_(element), ctx_(ctx) {
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a; a = a->Next()) attrs_.push_back(a);
  used_.assign(attrs_.size(), false);
}

int Attributes::find(Names names) {
  int first = -1;
  for (std::size_t i = 0; i < attrs_.size(); ++i) {
    bool match = false;
    for (std::string_view n : names) match = match || iequals(attrs_[i]->Name(), n);
    if (!match) continue;
    if (first < 0) {
      first = static_cast<int>(i);
    } else if (!used_[i]) {
      ctx_.warn(attrs_[i]->GetLineNum(), "attribute " + shown_name(attrs_[i]->Name()) + " on " +
                                             tag(element_) + " repeats " + shown_name(attrs_[first]->Name()) +
                                             "; the first is used");
    }
    used_[i] = true;
  }
  return first;
}

std::string Attributes::value_message(int index, std::string_view why) const {
  const tinyxml2::XMLAttribute* a = attrs_[static_cast<std::size_t>(index)];
  return "attribute " + shown_name(a->Name()) + " of " + tag(element_) + " is " + cg::quoted(a->Value()) + ", " +
         std::string(why);
}

void Attributes::fail_value(int index, std::string_view why) const {
  ctx_.fail(attrs_[static_cast<std::size_t>(index)]->GetLineNum(), value_message(index, why));
}

double Attributes::lenient_number(int index, NumberType type) {
  const std::string_view v = trim(attrs_[static_cast<std::size_t>(index)]->Value());
  if (const std::optional<double> d = parse_as(v, type)) return *d;
  const std::string why = why_not_number(v, type);
  if (atof_reads_otherwise(v)) fail_value(index, why);
  const std::string_view prefix = leading_number(v, type == NumberType::kInteger);
  const int line = attrs_[static_cast<std::size_t>(index)]->GetLineNum();
  if (prefix.empty()) {
    if (v.empty()) {
      ctx_.assume(Assumption::kEmptyValue, line, value_message(index, why), "read as 0, as C's atof does");
    } else {
      ctx_.assume(Assumption::kNoNumber, line, value_message(index, why),
                  "read as 0: it does not start with a number, and C's atof reads such text as 0");
    }
    return 0.0;
  }
  const std::optional<double> d = parse_as(prefix, type);
  if (!d) fail_value(index, why);  // the number itself is out of range
  ctx_.assume(Assumption::kNumberPrefix, line, value_message(index, why), prefix_reading(v, prefix, *d));
  return *d;
}

bool Attributes::has(Names names) { return find(names) >= 0; }

std::optional<std::string> Attributes::text(Names names) {
  const int i = find(names);
  if (i < 0) return std::nullopt;
  return std::string(attrs_[static_cast<std::size_t>(i)]->Value());
}

std::string Attributes::required_text(Names names) {
  std::optional<std::string> v = text(names);
  if (!v) ctx_.fail(element_, tag(element_) + " needs attribute " + std::string(*names.begin()));
  return *v;
}

std::optional<float> Attributes::optional_number(Names names) {
  const int i = find(names);
  if (i < 0) return std::nullopt;
  return static_cast<float>(lenient_number(i, NumberType::kFloat));
}

float Attributes::number(Names names, float fallback) {
  if (const std::optional<float> v = optional_number(names)) return *v;
  ctx_.assume(Assumption::kMissingValue, line(), tag(element_) + " needs attribute " + std::string(*names.begin()),
              "read as " + number_text(fallback));
  return fallback;
}

float Attributes::number_or(Names names, float fallback) { return optional_number(names).value_or(fallback); }

float Attributes::component(Names names, float fallback) {
  return ctx_.dialect == Dialect::kOldScene ? number_or(names, fallback) : number(names, fallback);
}

glm::vec3 Attributes::vector(Names x, Names y, Names z, glm::vec3 fallback) {
  const float vx = component(x, fallback.x);
  const float vy = component(y, fallback.y);
  const float vz = component(z, fallback.z);
  return {vx, vy, vz};
}

std::optional<Duration> Attributes::optional_duration(Names names) {
  const int i = find(names);
  if (i < 0) return std::nullopt;
  const double d = lenient_number(i, NumberType::kDouble);
  static constexpr std::string_view kPositive = "but a time must be more than zero seconds";
  if (d == 0.0) fail_value(i, kPositive);
  if (d > 0.0) return Duration{d, false};
  ctx_.assume(Assumption::kNegativeTime, attrs_[static_cast<std::size_t>(i)]->GetLineNum(),
              value_message(i, kPositive), "read as " + number_text(-d) + " s with the motion run the other way");
  return Duration{-d, true};
}

int Attributes::positive_int(Names names, int max) {
  const int i = find(names);
  if (i < 0) ctx_.fail(element_, tag(element_) + " needs attribute " + std::string(*names.begin()));
  const std::string_view v = trim(attrs_[static_cast<std::size_t>(i)]->Value());
  const std::string range = "outside 1.." + std::to_string(max);
  if (!parse_int(v) && why_not_number(v, NumberType::kInteger).starts_with("out of range")) fail_value(i, range);
  const double n = lenient_number(i, NumberType::kInteger);
  if (n <= 0 || n > max) fail_value(i, range);
  return static_cast<int>(n);
}

bool Attributes::flag(Names names) {
  const int i = find(names);
  if (i < 0) return false;
  const std::string v = to_lower(trim(attrs_[static_cast<std::size_t>(i)]->Value()));
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  fail_value(i, "not true or false");
}

void Attributes::warn_unknown() const {
  for (std::size_t i = 0; i < attrs_.size(); ++i)
    if (!used_[i])
      ctx_.warn(attrs_[i]->GetLineNum(),
                "unknown attribute " + shown_name(attrs_[i]->Name()) + " on " + tag(element_) + " ignored");
}

}  // namespace cg::scene
