#pragma once
/// The vocabulary a config's Visit() uses to list its fields once: a name, a reference to
/// the member (whose initialiser is the one and only default), and the rule its value obeys.
/// The YAML reader, validation and `--set key=value` overrides all walk the same list.

#include <cmath>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace navbed::scenario {

/// Whether a key must be present in the file.
enum class Presence { kOptional, kRequired };

/// A closed or open interval that a finite number must lie in. Numbers are always required
/// to be finite; NaN and inf are rejected for every field.
struct NumberRule {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  Presence presence = Presence::kOptional;

  static NumberRule Any() { return {}; }
  static NumberRule Positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static NumberRule NonNegative() { return {0.0}; }
  static NumberRule AtLeast(double low) { return {low}; }
  static NumberRule Between(double low, double high) { return {low, high}; }
  NumberRule Required() const {
    NumberRule rule = *this;
    rule.presence = Presence::kRequired;
    return rule;
  }
  /// The rule text ("must be > 0") when `value` breaks it, else nullopt.
  std::optional<std::string> Check(double value) const;
};

/// A string that must be one of a fixed set of words (empty set: any string).
struct ChoiceRule {
  std::vector<std::string> choices;
  Presence presence = Presence::kOptional;
  ChoiceRule(std::initializer_list<std::string> words = {}) : choices(words) {}
  explicit ChoiceRule(std::vector<std::string> words, Presence required = Presence::kOptional)
      : choices(std::move(words)), presence(required) {}
  std::optional<std::string> Check(const std::string& value) const;
};

}  // namespace navbed::scenario
