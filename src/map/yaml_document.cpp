#include "map/yaml_document.hpp"

#include <cmath>
#include <set>

#include "core/file_io.hpp"
#include "core/text.hpp"

namespace navbed::map {
namespace {

/// Walks `node` for duplicate keys, counting the nodes visited in `*visited` (an alias is
/// walked each time it is used, so this is the document as a reader would see it): false once
/// more than kMaxYamlNodes were visited, with the problem added.
bool FindDuplicatesIn(const std::string& path, const YAML::Node& node, const std::string& prefix,
                      ProblemList& problems, std::size_t* visited) {
  if (++*visited > kMaxYamlNodes) {
    problems.Add(Locate(path, node), prefix, "",
                 "the document expands to more than " + std::to_string(kMaxYamlNodes) +
                     " nodes (through aliases): at most that many");
    return false;
  }
  if (node.IsMap()) {
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
      const std::string field = prefix.empty() ? key : prefix + "." + key;
      if (!seen.insert(key).second) {
        problems.Add(Locate(path, entry.first), field, "", "duplicate key");
      }
      if (!FindDuplicatesIn(path, entry.second, field, problems, visited)) return false;
    }
  } else if (node.IsSequence()) {
    for (std::size_t k = 0; k < node.size(); ++k) {
      if (!FindDuplicatesIn(path, node[k], prefix + "[" + std::to_string(k) + "]", problems,
                            visited))
        return false;
    }
  }
  return true;
}

}  // namespace

SourceLocation Locate(const std::string& path, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return SourceLocation{path, 0, 0};
  return SourceLocation{path, mark.line + 1, mark.column + 1};
}

std::string DescribeValue(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return QuoteForMessage(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Undefined:
      break;
  }
  return "nothing";
}

YamlDocument ParseYamlText(const std::string& text, const std::string& path) {
  const SourceLocation whole{path, 0, 0};
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
    throw InputError(Problem{whole, "", "", "file is empty"});
  }
  CheckTextOrThrow(text, path);
  YamlDocument document{path, text, {}};
  try {
    document.root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    const SourceLocation where{path, error.mark.is_null() ? 0 : error.mark.line + 1,
                               error.mark.is_null() ? 0 : error.mark.column + 1};
    throw InputError(Problem{where, "", "", "YAML syntax error: " + error.msg});
  }
  if (!document.root.IsMap()) {
    throw InputError(Problem{Locate(path, document.root), "", DescribeValue(document.root),
                             "the top level must be a mapping of keys to values"});
  }
  ProblemList problems;
  FindDuplicateKeys(document, problems);
  problems.ThrowIfAny();
  return document;
}

YamlDocument LoadYamlFile(const std::string& path) {
  return ParseYamlText(ReadFileOrThrow(path), path);
}

std::optional<double> ParseYamlNumber(const std::string& text) {
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return std::nan("");
  if (text == ".inf" || text == "+.inf" || text == ".Inf" || text == "+.Inf") return INFINITY;
  if (text == "-.inf" || text == "-.Inf") return -INFINITY;
  return ParseDouble(text.size() > 1 && text[0] == '+' ? std::string_view(text).substr(1)
                                                       : std::string_view(text));
}

void FindDuplicateKeys(const YamlDocument& document, ProblemList& problems) {
  std::size_t visited = 0;
  FindDuplicatesIn(document.path, document.root, "", problems, &visited);
}

}  // namespace navbed::map
