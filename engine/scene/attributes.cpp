#include "scene/attributes.hpp"

#include "cg/text.hpp"

namespace cg::scene {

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

void Attributes::fail_value(int index, std::string_view why) const {
  const tinyxml2::XMLAttribute* a = attrs_[static_cast<std::size_t>(index)];
  ctx_.fail(a->GetLineNum(), "attribute " + shown_name(a->Name()) + " of " + tag(element_) + " is " +
                                 cg::quoted(a->Value()) + ", " + std::string(why));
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
  const std::string_view v = trim(attrs_[static_cast<std::size_t>(i)]->Value());
  if (const std::optional<float> f = parse_float(v)) return f;
  fail_value(i, why_not_number(v, NumberType::kFloat));
}

float Attributes::number(Names names) {
  const std::optional<float> v = optional_number(names);
  if (!v) ctx_.fail(element_, tag(element_) + " needs attribute " + std::string(*names.begin()));
  return *v;
}

float Attributes::number_or(Names names, float fallback) { return optional_number(names).value_or(fallback); }

float Attributes::component(Names names, float fallback) {
  return ctx_.dialect == Dialect::kOldScene ? number_or(names, fallback) : number(names);
}

glm::vec3 Attributes::vector(Names x, Names y, Names z, glm::vec3 fallback) {
  const float vx = component(x, fallback.x);
  const float vy = component(y, fallback.y);
  const float vz = component(z, fallback.z);
  return {vx, vy, vz};
}

std::optional<double> Attributes::optional_seconds(Names names) {
  const int i = find(names);
  if (i < 0) return std::nullopt;
  const std::string_view v = trim(attrs_[static_cast<std::size_t>(i)]->Value());
  const std::optional<double> d = parse_double(v);
  if (!d) fail_value(i, why_not_number(v, NumberType::kDouble));
  if (*d <= 0.0) fail_value(i, "but a time must be more than zero seconds");
  return d;
}

int Attributes::positive_int(Names names, int max) {
  const int i = find(names);
  if (i < 0) ctx_.fail(element_, tag(element_) + " needs attribute " + std::string(*names.begin()));
  const std::string_view v = trim(attrs_[static_cast<std::size_t>(i)]->Value());
  const std::optional<long long> n = parse_int(v);
  if (!n) {
    const std::string why = why_not_number(v, NumberType::kInteger);
    fail_value(i, why.starts_with("out of range") ? "outside 1.." + std::to_string(max) : why);
  }
  if (*n <= 0 || *n > max) fail_value(i, "outside 1.." + std::to_string(max));
  return static_cast<int>(*n);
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
