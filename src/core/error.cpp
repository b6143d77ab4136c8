#include "core/error.hpp"

#include <sstream>

#include "core/text.hpp"

namespace navbed {
namespace {

std::string JoinLines(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& problem : problems) {
    if (!text.empty()) text += '\n';
    text += problem.ToString();
  }
  return text;
}

}  // namespace

std::string SourceLocation::ToString() const {
  std::ostringstream out;
  out << file;
  if (line > 0) {
    out << ':' << line;
    if (column > 0) out << ':' << column;
  }
  return out.str();
}

std::string Problem::ToString() const {
  std::string text = where.ToString();
  if (!field.empty()) {
    text += ": " + field;
    if (!value.empty()) text += " = " + value;
  }
  text += ": " + rule;
  // A key or file name from the input can hold any byte (YAML allows quoted keys with line
  // breaks): escape them all, so that a problem is always one line.
  return QuoteForMessage(text, std::string::npos);
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(JoinLines(problems)), problems_(std::move(problems)) {}

InputError::InputError(Problem problem) : InputError(std::vector<Problem>{std::move(problem)}) {}

void ProblemList::Add(SourceLocation where, std::string field, std::string value,
                      std::string rule) {
  problems_.push_back(
      Problem{std::move(where), std::move(field), std::move(value), std::move(rule)});
}

void ProblemList::ThrowIfAny() const {
  if (!problems_.empty()) throw InputError(problems_);
}

}  // namespace navbed
