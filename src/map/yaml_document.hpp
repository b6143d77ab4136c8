#pragma once
#include <cstddef>
/// A parsed YAML file that remembers where it came from, for readers that report problems
/// as "file:line:col: field = value: rule". Shared by the ROS map reader and the scenario
/// reader. yaml-cpp keeps duplicate mapping keys (and answers lookups with the first), so
/// FindDuplicateKeys() reports them rather than letting one value silently win.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>

#include "core/error.hpp"

namespace navbed::map {

struct YamlDocument {
  std::string path;  ///< as given by the user; every location names it
  std::string text;  ///< the file's bytes, for readers that quote or index source lines
  YAML::Node root;   ///< a mapping (checked by LoadYamlFile)
};

/// Reads and parses `path`. Throws InputError for a missing, empty, binary or syntactically
/// invalid file, or one whose top level is not a mapping, or that has duplicate keys.
YamlDocument LoadYamlFile(const std::string& path);
/// Same checks on text already in memory; `path` only names it in messages.
YamlDocument ParseYamlText(const std::string& text, const std::string& path);

/// 1-based location of `node` in `path` (yaml-cpp's marks are 0-based).
SourceLocation Locate(const std::string& path, const YAML::Node& node);

/// The node's text when it is a scalar, else a short description ("a mapping", ...), for
/// quoting the offending value in a message.
std::string DescribeValue(const YAML::Node& node);

/// A YAML scalar as a number: decimal and exponent forms plus YAML's .nan, .inf, -.inf
/// (which callers then reject as non-finite with a precise message), or nullopt.
std::optional<double> ParseYamlNumber(const std::string& text);

/// The most nodes a YAML document may expand to, aliases walked each time they are used: a
/// 900-byte file of nested aliases (the "billion laughs" shape) would otherwise expand to
/// 10^8 and keep every reader busy for minutes. Real scenarios and ROS maps have hundreds.
inline constexpr std::size_t kMaxYamlNodes = 1000000;

/// Adds a problem for every key that appears twice in one mapping, at any depth; a document
/// expanding to more than kMaxYamlNodes nodes gets that one problem and is walked no further.
void FindDuplicateKeys(const YamlDocument& document, ProblemList& problems);

}  // namespace navbed::map
