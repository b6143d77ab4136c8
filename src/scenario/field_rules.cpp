#include "scenario/field_rules.hpp"

#include <algorithm>

#include "core/text.hpp"

namespace navbed::scenario {
std::optional<std::string> NumberRule::Check(double value) const {
  if (!std::isfinite(value)) return "must be a finite number";
  const bool low_ok = min_exclusive ? value > min : value >= min;
  const bool high_ok = max_exclusive ? value < max : value <= max;
  if (low_ok && high_ok) return std::nullopt;
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    return "must be in " + std::string(min_exclusive ? "(" : "[") + FormatNumber(min) + ", " +
           FormatNumber(max) + (max_exclusive ? ")" : "]");
  }
  if (has_min) return "must be " + std::string(min_exclusive ? "> " : ">= ") + FormatNumber(min);
  return "must be " + std::string(max_exclusive ? "< " : "<= ") + FormatNumber(max);
}

std::optional<std::string> ChoiceRule::Check(const std::string& value) const {
  if (choices.empty() || std::find(choices.begin(), choices.end(), value) != choices.end()) {
    return std::nullopt;
  }
  std::string text = "must be one of:";
  for (const std::string& choice : choices) text += " " + choice;
  return text;
}

}  // namespace navbed::scenario
