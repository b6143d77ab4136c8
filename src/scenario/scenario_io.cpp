#include "scenario/scenario_io.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <type_traits>

#include "core/file_io.hpp"
#include "core/footprint.hpp"
#include "core/rng.hpp"
#include "core/text.hpp"
#include "map/connectivity.hpp"
#include "map/distance_field.hpp"
#include "map/map_io.hpp"
#include "map/shapes.hpp"
#include "map/yaml_document.hpp"

namespace navbed::scenario {
namespace {

namespace fs = std::filesystem;

std::string Join(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

/// What every reader of one scenario shares: the file, the problems so far, which fields came
/// from --set, and where each field's value was found (for checks that span several fields).
struct ReadContext {
  const map::YamlDocument& document;
  ProblemList& problems;
  std::map<std::string, std::string> override_labels;  // field path -> "--set a.b=v"
  std::map<std::string, SourceLocation> locations;     // field path -> where its value is

  SourceLocation Where(const std::string& field, const YAML::Node& node) const {
    for (const auto& [path, label] : override_labels) {
      if (field == path || field.rfind(path + ".", 0) == 0 || field.rfind(path + "[", 0) == 0) {
        return SourceLocation{label, 0, 0};
      }
    }
    return map::Locate(document.path, node);
  }
  /// Where a field's value was, or the whole file when it was left at its default.
  SourceLocation WhereField(const std::string& field) const {
    return FieldLocation(locations, document.path, field);
  }
};

template <typename T, typename = void>
struct HasVisit : std::false_type {};
template <typename T>
struct HasVisit<T, std::void_t<decltype(std::declval<T&>().Visit(std::declval<int&>()))>>
    : std::true_type {};

/// Reads the keys of one YAML mapping into the fields a Visit() names.
class MappingReader {
 public:
  MappingReader(ReadContext& context, YAML::Node node, std::string prefix)
      : context_(context), node_(std::move(node)), prefix_(std::move(prefix)) {}

  void operator()(const char* key, double& value, const NumberRule& rule) {
    const YAML::Node* node = Find(key, rule.presence);
    if (node == nullptr) return;
    if (const auto parsed = ReadDouble(key, *node)) {
      if (const auto broken = rule.Check(*parsed)) {
        Problem(key, *node, *broken);
      } else {
        value = *parsed;
      }
    }
  }

  void operator()(const char* key, int& value, const NumberRule& rule) {
    const YAML::Node* node = Find(key, rule.presence);
    if (node == nullptr) return;
    const auto parsed = node->IsScalar() ? ParseInt(node->Scalar()) : std::nullopt;
    if (!parsed) {
      Problem(key, *node, "must be an integer");
    } else if (const auto broken = rule.Check(static_cast<double>(*parsed))) {
      Problem(key, *node, *broken);
    } else {
      value = static_cast<int>(*parsed);
    }
  }

  void operator()(const char* key, std::uint64_t& value) {
    const YAML::Node* node = Find(key, Presence::kOptional);
    if (node == nullptr) return;
    const auto parsed = node->IsScalar() ? ParseInt(node->Scalar()) : std::nullopt;
    if (!parsed || *parsed < 0) {
      Problem(key, *node, "must be an integer >= 0");
    } else {
      value = static_cast<std::uint64_t>(*parsed);
    }
  }

  void operator()(const char* key, bool& value) {
    const YAML::Node* node = Find(key, Presence::kOptional);
    if (node == nullptr) return;
    const std::string text = node->IsScalar() ? node->Scalar() : "";
    if (text == "true") {
      value = true;
    } else if (text == "false") {
      value = false;
    } else {
      Problem(key, *node, "must be true or false");
    }
  }

  void operator()(const char* key, std::string& value, const ChoiceRule& rule) {
    const YAML::Node* node = Find(key, rule.presence);
    if (node == nullptr) return;
    if (!node->IsScalar()) {
      Problem(key, *node, "must be a string");
    } else if (const auto broken = rule.Check(node->Scalar())) {
      Problem(key, *node, *broken);
    } else {
      value = node->Scalar();
    }
  }

  void operator()(const char* key, std::optional<double>& value, const NumberRule& rule) {
    double read = 0.0;
    const bool had = Find(key, Presence::kOptional) != nullptr;
    (*this)(key, read, rule);
    if (had) value = read;  // set only when present (a broken value is reported above)
  }

  void operator()(const char* key, Vec2& point, Presence presence = Presence::kOptional) {
    const YAML::Node* node = Find(key, presence);
    if (node == nullptr) return;
    if (!node->IsSequence() || node->size() != 2) {
      Problem(key, *node, "must be a pair [x, y]");
      return;
    }
    const auto x = ReadDouble(std::string(key) + "[0]", (*node)[0]);
    const auto y = ReadDouble(std::string(key) + "[1]", (*node)[1]);
    if (x && y) point = Vec2(*x, *y);
  }

  void operator()(const char* key, std::vector<Vec2>& points) {
    ReadPairs(key, [&](const YAML::Node& item, const std::string& field) {
      const auto x = ReadDouble(field + "[0]", item[0]);
      const auto y = ReadDouble(field + "[1]", item[1]);
      if (x && y) points.emplace_back(*x, *y);
    });
  }

  void operator()(const char* key, std::vector<Cell>& cells) {
    ReadPairs(key, [&](const YAML::Node& item, const std::string& field) {
      std::optional<std::int64_t> ij[2];
      for (int k = 0; k < 2; ++k) {
        const YAML::Node element = item[k];
        ij[k] = element.IsScalar() ? ParseInt(element.Scalar()) : std::nullopt;
        if (!ij[k] || std::abs(*ij[k]) > map::kMaxGridSide) {
          AddProblem(field + "[" + std::to_string(k) + "]", element,
                     "must be an integer cell index");
          ij[k].reset();
        }
      }
      if (ij[0] && ij[1]) cells.push_back(Cell{static_cast<int>(*ij[0]), static_cast<int>(*ij[1])});
    });
  }

  template <typename T, std::enable_if_t<HasVisit<T>::value, int> = 0>
  void operator()(const char* key, T& nested, Presence presence = Presence::kOptional) {
    const YAML::Node* node = Find(key, presence);
    if (node == nullptr) return;
    ReadStruct(Join(prefix_, key), *node, nested);
  }

  template <typename T, std::enable_if_t<HasVisit<T>::value, int> = 0>
  void operator()(const char* key, std::vector<T>& items) {
    const YAML::Node* node = Find(key, Presence::kOptional);
    if (node == nullptr) return;
    if (!node->IsSequence()) {
      Problem(key, *node, "must be a list");
      return;
    }
    items.assign(node->size(), T{});
    for (std::size_t k = 0; k < node->size(); ++k) {
      ReadStruct(Join(prefix_, key) + "[" + std::to_string(k) + "]", (*node)[k], items[k]);
    }
  }

  /// Reads `node` (which must be a mapping) into `target` through its Visit().
  template <typename T>
  void ReadStruct(const std::string& field, const YAML::Node& node, T& target) {
    if (!node.IsMap()) {
      context_.problems.Add(context_.Where(field, node), field, map::DescribeValue(node),
                            "must be a mapping of keys to values");
      return;
    }
    MappingReader reader(context_, node, field);
    target.Visit(reader);
    reader.ReportUnknownKeys();
  }

  void ReportUnknownKeys() {
    for (const auto& entry : node_) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
      if (seen_.count(key) == 0) {
        std::string known;
        for (const std::string& name : seen_order_) known += (known.empty() ? "" : ", ") + name;
        context_.problems.Add(context_.Where(Join(prefix_, key), entry.first), Join(prefix_, key),
                              "", "unknown key (known here: " + known + ")");
      }
    }
  }

 private:
  const YAML::Node* Find(const char* key, Presence presence) {
    seen_.insert(key);
    seen_order_.push_back(key);
    found_.reset(node_[key]);
    const std::string field = Join(prefix_, key);
    if (!found_.IsDefined() || found_.IsNull()) {
      if (presence == Presence::kRequired) {
        context_.problems.Add(context_.Where(prefix_, node_), field, "", "is required");
      }
      return nullptr;
    }
    context_.locations[field] = context_.Where(field, found_);
    return &found_;
  }

  std::optional<double> ReadDouble(const std::string& key, const YAML::Node& node) {
    const auto parsed = node.IsScalar() ? map::ParseYamlNumber(node.Scalar()) : std::nullopt;
    if (!parsed) {
      AddProblem(Join(prefix_, key), node, "must be a number");
    } else if (!std::isfinite(*parsed)) {
      AddProblem(Join(prefix_, key), node, "must be a finite number");
      return std::nullopt;
    }
    return parsed;
  }

  template <typename ReadItem>
  void ReadPairs(const char* key, ReadItem read_item) {
    const YAML::Node* node = Find(key, Presence::kOptional);
    if (node == nullptr) return;
    if (!node->IsSequence()) {
      Problem(key, *node, "must be a list of [a, b] pairs");
      return;
    }
    for (std::size_t k = 0; k < node->size(); ++k) {
      const YAML::Node item = (*node)[k];
      const std::string field = std::string(key) + "[" + std::to_string(k) + "]";
      if (!item.IsSequence() || item.size() != 2) {
        AddProblem(Join(prefix_, field), item, "must be a pair [a, b]");
        continue;
      }
      read_item(item, field);
    }
  }

  void Problem(const char* key, const YAML::Node& node, const std::string& rule) {
    AddProblem(Join(prefix_, key), node, rule);
  }
  void AddProblem(const std::string& field, const YAML::Node& node, const std::string& rule) {
    const std::string full = field.rfind(prefix_, 0) == 0 ? field : Join(prefix_, field);
    context_.problems.Add(context_.Where(full, node), full, map::DescribeValue(node), rule);
  }

  ReadContext& context_;
  YAML::Node node_;
  std::string prefix_;
  YAML::Node found_;
  std::set<std::string> seen_;
  std::vector<std::string> seen_order_;
};

/// A key of an override's path: "name", or "name[k]" for element k of a list.
struct PathKey {
  std::string name;
  int index = -1;  ///< -1: no index
};

/// `key` as a PathKey; nullopt when its brackets are not "[digits]" at its end.
std::optional<PathKey> ParsePathKey(const std::string& key) {
  const std::size_t open = key.find('[');
  if (open == std::string::npos) {
    if (key.find(']') != std::string::npos) return std::nullopt;
    return PathKey{key, -1};
  }
  if (key.back() != ']' || open + 2 > key.size() - 1) return std::nullopt;
  const std::string digits = key.substr(open + 1, key.size() - open - 2);
  if (digits.empty() || digits.size() > 6 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  return PathKey{key.substr(0, open), std::stoi(digits)};
}

/// Applies one --set override to the YAML tree, creating mappings along the path; "name[k]"
/// reaches into element k of an existing list (lists are not grown).
void ApplyOverride(YAML::Node root, const Override& override_, ReadContext& context) {
  const SourceLocation where{"--set " + override_.text, 0, 0};
  const std::size_t equals = override_.text.find('=');
  if (equals == std::string::npos || equals == 0) {
    context.problems.Add(where, "", "", "must be key.path=value");
    return;
  }
  const std::string path = override_.text.substr(0, equals);
  const std::string value_text = override_.text.substr(equals + 1);
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& error) {
    context.problems.Add(where, path, value_text, "value is not valid YAML: " + error.msg);
    return;
  }
  std::vector<PathKey> keys;
  std::stringstream stream(path);
  for (std::string key; std::getline(stream, key, '.');) {
    const std::optional<PathKey> parsed = key.empty() ? PathKey{} : ParsePathKey(key);
    if (!parsed || (parsed->name.empty() && parsed->index >= 0)) {
      context.problems.Add(where, path, "", "'" + key + "' is not a key or key[index]");
      return;
    }
    keys.push_back(*parsed);
  }
  if (keys.empty() ||
      std::any_of(keys.begin(), keys.end(), [](const PathKey& k) { return k.name.empty(); })) {
    context.problems.Add(where, path, "", "the key path has an empty part");
    return;
  }
  // The list element key.name[key.index] of `node`, or a problem and an undefined node.
  const auto element = [&](YAML::Node node, const PathKey& key) {
    const YAML::Node list = node[key.name];
    if (!list.IsSequence()) {
      context.problems.Add(where, path, "", key.name + " is not a list");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    if (static_cast<std::size_t>(key.index) >= list.size()) {
      context.problems.Add(
          where, path, "",
          key.name + " has " + std::to_string(list.size()) + " elements (index from 0)");
      return YAML::Node(YAML::NodeType::Undefined);
    }
    return list[static_cast<std::size_t>(key.index)];
  };
  YAML::Node current = root;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const std::string& name = keys[k].name;
    if (keys[k].index >= 0) {
      const YAML::Node child = element(current, keys[k]);
      if (!child.IsDefined()) return;
      if (!child.IsMap()) {
        context.problems.Add(where, path, "",
                             name + "[" + std::to_string(keys[k].index) + "] is not a mapping");
        return;
      }
      current.reset(child);
      continue;
    }
    YAML::Node child = current[name];
    if (!child.IsDefined() || child.IsNull()) {
      current[name] = YAML::Node(YAML::NodeType::Map);
    } else if (!child.IsMap()) {
      context.problems.Add(where, path, "", name + " is not a mapping");
      return;
    }
    current.reset(current[name]);
  }
  if (keys.back().index >= 0) {
    YAML::Node target = element(current, keys.back());
    if (!target.IsDefined()) return;
    target = value;
  } else {
    current[keys.back().name] = value;
  }
  context.override_labels[path] = where.file;
}

/// The rows of an inline map with the file location of each row's first character.
std::vector<map::TextRow> InlineRows(const Scenario& scenario, const ReadContext& context,
                                     const YAML::Node& rows_node) {
  const SourceLocation base = context.Where("map.rows", rows_node);
  const std::vector<std::string_view> source_lines = SplitLines(context.document.text);
  // A literal block ("rows: |") starts on the line after its indicator.
  const bool literal_block = base.line > 0 && base.line <= static_cast<int>(source_lines.size()) &&
                             base.column > 0 &&
                             source_lines[base.line - 1].substr(base.column - 1, 1) == "|";
  std::vector<map::TextRow> rows;
  int k = 0;
  for (std::string_view row : SplitLines(scenario.map.rows)) {
    SourceLocation where = base;
    if (literal_block) {
      where.line = base.line + 1 + k;
      if (where.line <= static_cast<int>(source_lines.size())) {
        const std::string_view line = source_lines[where.line - 1];
        where.column = static_cast<int>(line.find_first_not_of(' ')) + 1;
      }
    }
    rows.push_back(map::TextRow{row, where});
    ++k;
  }
  return rows;
}

/// One draw of a random map, or nullopt when the robot cannot get from start to goal on it.
std::optional<map::OccupancyGrid> DrawRandomMap(const Scenario& s, Rng& rng) {
  const RandomMapSpec& spec = s.map.random;
  map::OccupancyGrid grid(spec.width, spec.height, s.map.resolution_m);
  for (int j = 0; j < spec.height; ++j) {
    for (int i = 0; i < spec.width; ++i) grid.SetBlocked(Cell{i, j}, rng.Bernoulli(spec.blocked));
  }
  // Free what must be free: the cells a robot at the start or goal overlaps, and the fixed
  // unknown cells (they become obstacles the map does not show).
  const double reach = PassageRadiusM(s.robot) + 0.5 * std::sqrt(2.0) * s.map.resolution_m;
  for (const Vec2& end : {Vec2(s.start.x_m, s.start.y_m), Vec2(s.goal.x_m, s.goal.y_m)}) {
    for (std::size_t index = 0; index < grid.cell_count(); ++index) {
      const Cell cell = grid.CellAt(index);
      if ((grid.CellCenter(cell) - end).norm() < reach) grid.SetBlocked(cell, false);
    }
  }
  for (const Cell& cell : s.unknown_obstacles.cells) {
    if (grid.InBounds(cell)) grid.SetBlocked(cell, false);
  }
  // And where each moving obstacle starts, so that none starts inside a wall.
  for (const DynamicObstacleSpec& o : s.dynamic_obstacles) {
    const Vec2 at = o.motion.type == "waypoints" && !o.motion.points_m.empty() ? o.motion.points_m.front() : o.motion.position_m;
    if (const auto cell = grid.CellContaining(at)) grid.SetBlocked(*cell, false);
  }
  const auto start = grid.CellContaining(Vec2(s.start.x_m, s.start.y_m));
  const auto goal = grid.CellContaining(Vec2(s.goal.x_m, s.goal.y_m));
  if (!start || !goal) return grid;  // the geometry checks report it
  map::OccupancyGrid inflated = map::Inflate(grid, PassageRadiusM(s.robot));
  inflated.SetBlocked(*start, false);
  inflated.SetBlocked(*goal, false);
  if (map::ReachableCells(inflated, *start)[grid.Index(*goal)] == 0) return std::nullopt;
  return grid;
}

bool HasExtent(const MapSpec& spec) { return spec.extent.size_m != Vec2::Zero(); }

/// The free grid of map.extent: size / resolution cells, rounded up.
map::OccupancyGrid ExtentGrid(const MapSpec& spec, const ReadContext& context) {
  const Vec2 size = spec.extent.size_m;
  if (!(size.x() > 0.0 && size.y() > 0.0 && size.allFinite())) {
    throw InputError(Problem{context.WhereField("map.extent.size_m"), "map.extent.size_m",
                             FormatNumber(size.x()) + ", " + FormatNumber(size.y()),
                             "both must be > 0"});
  }
  const auto cells = [&](double side) {
    return static_cast<std::int64_t>(std::ceil(std::min(side / spec.resolution_m, 1e9) - 1e-9));
  };
  map::CheckGridSizeOrThrow(cells(size.x()), cells(size.y()),
                            context.WhereField("map.extent.size_m"), "map.extent.size_m");
  return map::OccupancyGrid(static_cast<int>(cells(size.x())), static_cast<int>(cells(size.y())),
                            spec.resolution_m, spec.extent.origin_m);
}

/// map.shapes blocked on `grid`.
void AddShapes(const ShapesSpec& shapes, map::OccupancyGrid& grid) {
  for (const CylinderGroupSpec& group : shapes.cylinders) {
    for (const Vec2& c : group.centers_m) map::Rasterize(grid, map::Disc{c, group.radius_m});
  }
  for (const BoxShapeSpec& b : shapes.boxes) {
    map::Rasterize(grid, map::OrientedBox{b.center_m, 0.5 * b.size_m, b.yaw_rad});
  }
}

map::OccupancyGrid LoadKnownMap(LoadedScenario& loaded, const ReadContext& context) {
  const MapSpec& spec = loaded.scenario.map;
  if (spec.random.width > 0) {
    try {
      return KnownMapForSeed(loaded, loaded.scenario.seed);
    } catch (const InputError& error) {  // name the field where the file has it
      Problem problem = error.problems().front();
      problem.where = context.WhereField("map.random.blocked");
      throw InputError(problem);
    }
  }
  if (!spec.rows.empty()) {
    return map::ParseRows(InlineRows(loaded.scenario, context, context.document.root["map"]["rows"]),
                          spec.resolution_m);
  }
  if (HasExtent(spec)) return ExtentGrid(spec, context);
  fs::path file = spec.file;
  if (file.is_relative()) file = fs::path(loaded.path).parent_path() / file;
  loaded.map_path = file.lexically_normal().string();
  map::MapLoadOptions options;
  options.resolution_m = spec.resolution_m;
  options.ros.unknown_is_blocked = spec.unknown_is_blocked;
  try {
    return map::LoadMap(loaded.map_path, options);
  } catch (const InputError& error) {
    // A problem of the map file as a whole (it cannot be opened, it is empty) is the
    // scenario's map.file problem, located where the scenario names it; problems inside the
    // map file keep their own line.
    std::vector<Problem> problems = error.problems();
    for (Problem& p : problems) {
      if (p.where.line != 0 || !p.field.empty()) continue;
      p.rule = p.where.file + ": " + p.rule;
      p.where = context.WhereField("map.file");
      p.field = "map.file";
      p.value = QuoteForMessage(spec.file);
    }
    throw InputError(problems);
  }
}

void CheckRates(const Scenario& s, const ReadContext& context, ProblemList& problems) {
  auto multiple = [](double big, double small) {
    const double ratio = big / small;
    return std::abs(ratio - std::round(ratio)) < 1e-9 * ratio && std::round(ratio) >= 1.0;
  };
  if (!multiple(s.sim.physics_hz, s.sim.control_hz)) {
    problems.Add(context.WhereField("sim.control_hz"), "sim.control_hz",
                 FormatNumber(s.sim.control_hz),
                 "sim.physics_hz (" + FormatNumber(s.sim.physics_hz) +
                     ") must be an integer multiple of it");
  }
  if (!multiple(s.sim.physics_hz, s.lidar.rate_hz)) {
    problems.Add(context.WhereField("lidar.rate_hz"), "lidar.rate_hz",
                 FormatNumber(s.lidar.rate_hz),
                 "sim.physics_hz (" + FormatNumber(s.sim.physics_hz) +
                     ") must be an integer multiple of it");
  }
  double obstacle_speed = 0.0;
  for (const DynamicObstacleSpec& o : s.dynamic_obstacles) {
    const MotionSpec& m = o.motion;
    if (m.type == "linear") obstacle_speed = std::max(obstacle_speed, m.velocity_mps.norm());
    if (m.type == "waypoints" || m.type == "random_walk") {
      obstacle_speed = std::max(obstacle_speed, m.speed_mps);
    }
  }
  // A pedestrian walks at up to 1.3 times its preferred speed (the social force's cap).
  double agent_speed = s.crowd.preferred_speed_mps;
  for (const CrowdAgentSpec& a : s.crowd.agents)
    agent_speed = std::max(agent_speed, a.preferred_speed_mps.value_or(0.0));
  if (!s.crowd.agents.empty() || s.crowd.circle.count > 0 || s.crowd.square.count > 0)
    obstacle_speed = std::max(obstacle_speed, 1.3 * agent_speed);
  const double step_travel = (MaxRobotSpeedMps(s) + obstacle_speed) / s.sim.physics_hz;
  if (step_travel > kMaxStepTravelRadii * s.robot.radius_m) {
    problems.Add(context.WhereField("sim.physics_hz"), "sim.physics_hz",
                 FormatNumber(s.sim.physics_hz),
                 "too coarse: at full speed the robot and the fastest obstacle close " +
                     FormatNumber(step_travel) + " m per step, more than " +
                     FormatNumber(kMaxStepTravelRadii) + " robot radii (" +
                     FormatNumber(kMaxStepTravelRadii * s.robot.radius_m) +
                     " m; contacts could be missed)");
  }
  if (!multiple(s.sim.physics_hz, s.crowd.decision_hz)) {
    problems.Add(context.WhereField("crowd.decision_hz"), "crowd.decision_hz",
                 FormatNumber(s.crowd.decision_hz),
                 "sim.physics_hz (" + FormatNumber(s.sim.physics_hz) +
                     ") must be an integer multiple of it");
  }
  if (s.tracker.source != "none" && !multiple(s.sim.physics_hz, s.tracker.rate_hz)) {
    problems.Add(context.WhereField("tracker.rate_hz"), "tracker.rate_hz",
                 FormatNumber(s.tracker.rate_hz),
                 "sim.physics_hz (" + FormatNumber(s.sim.physics_hz) +
                     ") must be an integer multiple of it");
  }
  const DwaWeights& w = s.planner.dwa;
  double critics_weight = 0.0;
  for (const CriticSpec& c : s.planner.critics) critics_weight += c.weight;
  if (!s.planner.critics.empty() && critics_weight <= 0.0) {
    problems.Add(context.WhereField("planner.critics"), "planner.critics", "",
                 "the weights must not all be 0");
  } else if (w.heading + w.velocity + w.path + w.clearance <= 0.0) {
    problems.Add(context.WhereField("planner.dwa"), "planner.dwa", "",
                 "the weights must not all be 0");
  }
}

/// A point of the scenario that the robot must stand on: the start or the goal.
struct End {
  const char* name;
  Vec2 p_m;
};

/// The start and the goal: on the map, free, and room for the robot there. False when not.
bool CheckEnds(const map::OccupancyGrid& grid, const End (&ends)[2], double radius,
               const ReadContext& context, ProblemList& problems) {
  bool ends_ok = true;
  for (const End& end : ends) {
    const std::string field_name = std::string(end.name) + ".x_m";
    const SourceLocation where = context.WhereField(field_name);
    const std::string shown = "(" + FormatNumber(end.p_m.x()) + ", " + FormatNumber(end.p_m.y()) + ")";
    const auto cell = grid.CellContaining(end.p_m);
    if (!cell) {
      problems.Add(where, end.name, shown, "is outside the map");
      ends_ok = false;
    } else if (grid.IsBlocked(*cell)) {
      problems.Add(where, end.name, shown,
                   "is inside an obstacle (cell " + std::to_string(cell->i) + ", " +
                       std::to_string(cell->j) + ")");
      ends_ok = false;
    } else {
      const double clearance = map::PointClearance(grid, end.p_m, radius);
      if (clearance < radius) {
        problems.Add(where, end.name, shown,
                     "a robot of radius " + FormatNumber(radius) +
                         " m there would overlap an obstacle (clearance " +
                         FormatNumber(clearance) + " m)");
        ends_ok = false;
      }
    }
  }
  return ends_ok;
}

void CheckUnknownCells(const Scenario& s, const map::OccupancyGrid& grid, const End (&ends)[2],
                       const ReadContext& context, ProblemList& problems) {
  for (std::size_t k = 0; k < s.unknown_obstacles.cells.size(); ++k) {
    const Cell c = s.unknown_obstacles.cells[k];
    const std::string name = "unknown_obstacles.cells[" + std::to_string(k) + "]";
    const std::string shown = "[" + std::to_string(c.i) + ", " + std::to_string(c.j) + "]";
    const SourceLocation where = context.WhereField("unknown_obstacles.cells");
    if (!grid.InBounds(c)) {
      problems.Add(where, name, shown, "is outside the map");
    } else if (grid.IsBlocked(c)) {
      problems.Add(where, name, shown, "is already blocked on the known map");
    } else if (c == grid.CellContaining(ends[0].p_m) || c == grid.CellContaining(ends[1].p_m)) {
      problems.Add(where, name, shown, "must not be the start's or the goal's cell");
    }
  }
}

/// The motion of dynamic obstacle `k`: the keys its type needs, its points on the map.
void CheckMotion(const Scenario& s, std::size_t k, const map::OccupancyGrid& grid,
                 const ReadContext& context, ProblemList& problems) {
  const MotionSpec& motion = s.dynamic_obstacles[k].motion;
  const std::string prefix = "dynamic_obstacles[" + std::to_string(k) + "].motion";
  auto where = [&](const char* key) {
    const SourceLocation at = context.WhereField(prefix + "." + key);
    return at.line > 0 ? at : context.WhereField(prefix + ".type");
  };
  auto point_text = [](const Vec2& p) {
    return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ")";
  };
  auto inside = [&](const char* key, const Vec2& p) {
    if (!grid.CellContaining(p)) {
      problems.Add(where(key), prefix + "." + key, point_text(p), "is outside the map");
    }
  };
  const bool uses_position = motion.type != "waypoints";
  if (uses_position && context.locations.count(prefix + ".position_m") == 0) {
    problems.Add(where("type"), prefix + ".position_m", "", "is required for " + motion.type);
  } else if (uses_position) {
    inside("position_m", motion.position_m);
  }
  if (motion.type == "waypoints") {
    if (motion.points_m.size() < 2) {
      problems.Add(where("points_m"), prefix + ".points_m",
                   std::to_string(motion.points_m.size()) + " points",
                   "waypoints need at least 2 points");
    }
    for (const Vec2& p : motion.points_m) inside("points_m", p);
  } else if (motion.type == "linear") {
    if (motion.velocity_mps.norm() == 0.0) {
      problems.Add(where("velocity_mps"), prefix + ".velocity_mps", "",
                   "must be non-zero for linear");
    }
  } else if (motion.type == "random_walk") {
    if (motion.area_m.size() != 2 || motion.area_m[0].x() >= motion.area_m[1].x() ||
        motion.area_m[0].y() >= motion.area_m[1].y()) {
      problems.Add(where("area_m"), prefix + ".area_m", "",
                   "must be [[x0, y0], [x1, y1]] with x0 < x1 and y0 < y1");
    } else if ((motion.position_m.array() < motion.area_m[0].array()).any() ||
               (motion.position_m.array() > motion.area_m[1].array()).any()) {
      problems.Add(where("position_m"), prefix + ".position_m", point_text(motion.position_m),
                   "must lie inside area_m");
    }
  } else if (motion.type == "appear" && motion.at_s.has_value() == motion.within_m.has_value()) {
    problems.Add(where("type"), prefix, "", "appear needs exactly one of at_s and within_m");
  }
}

/// The crowd's given agents: routes on the map, each start clear of the walls by the agent's
/// radius (the models keep an agent out of the walls only if it starts out of them); the
/// spawn rules' areas on the map.
void CheckCrowd(const Scenario& s, const map::OccupancyGrid& grid, const ReadContext& context,
                ProblemList& problems) {
  const CrowdSpec& c = s.crowd;
  auto point_text = [](const Vec2& p) {
    return "(" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + ")";
  };
  for (std::size_t k = 0; k < c.agents.size(); ++k) {
    const CrowdAgentSpec& a = c.agents[k];
    const std::string field = "crowd.agents[" + std::to_string(k) + "].route_m";
    const SourceLocation where = context.WhereField(field).line > 0
                                     ? context.WhereField(field)
                                     : context.WhereField("crowd.agents");
    if (a.route_m.empty()) {
      problems.Add(where, field, "", "needs at least one point (the start)");
      continue;
    }
    for (const Vec2& p : a.route_m) {
      if (!grid.CellContaining(p)) problems.Add(where, field, point_text(p), "is outside the map");
    }
    const double radius = a.radius_m.value_or(c.radius_m);
    if (grid.CellContaining(a.route_m[0]) &&
        map::PointClearance(grid, a.route_m[0], radius) < radius) {
      problems.Add(
          where, field, point_text(a.route_m[0]),
          "an agent of radius " + FormatNumber(radius) + " m there would overlap an obstacle");
    }
  }
  const auto inside = [&](const char* field, const Vec2& lo, const Vec2& hi) {
    if (!grid.CellContaining(lo) || !grid.CellContaining(hi)) {
      problems.Add(context.WhereField(field), field, point_text(lo) + " to " + point_text(hi),
                   "the agents' area must lie on the map");
    }
  };
  if (c.circle.count > 0) {
    const Vec2 reach = Vec2::Constant(c.circle.radius_m + c.circle.noise_m / 2 + c.radius_m);
    inside("crowd.circle", c.circle.center_m - reach, c.circle.center_m + reach);
  }
  if (c.square.count > 0) {
    const Vec2 reach = Vec2::Constant(c.square.width_m / 2 + c.radius_m);
    inside("crowd.square", c.square.center_m - reach, c.square.center_m + reach);
  }
  for (std::size_t k = 0; k < c.flows.size(); ++k) {
    const CrowdFlowSpec& flow = c.flows[k];
    const std::string at = "crowd.flows[" + std::to_string(k) + "]";
    const auto where = [&](const std::string& field) {
      for (const std::string& f : {field, at, std::string("crowd.flows")}) {
        if (const SourceLocation w = context.WhereField(f); w.line > 0) return w;
      }
      return context.WhereField("crowd");
    };
    for (const auto& [name, area] : {std::pair{"from_m", &flow.from_m}, {"to_m", &flow.to_m}}) {
      if (area->size() != 2) {
        problems.Add(where(at + "." + name), at + "." + name,
                     std::to_string(area->size()) + " points",
                     "needs two points, opposite corners of a rectangle");
      } else if (!grid.CellContaining((*area)[0]) || !grid.CellContaining((*area)[1])) {
        problems.Add(where(at + "." + name), at + "." + name,
                     point_text((*area)[0]) + " to " + point_text((*area)[1]),
                     "the agents' area must lie on the map");
      }
    }
    for (const Vec2& p : flow.via_m) {
      if (!grid.CellContaining(p))
        problems.Add(where(at + ".via_m"), at + ".via_m", point_text(p), "is outside the map");
    }
    const double lo = flow.min_speed_mps.value_or(c.preferred_speed_mps);
    if (flow.max_speed_mps && *flow.max_speed_mps < lo) {
      problems.Add(where(at + ".max_speed_mps"), at + ".max_speed_mps",
                   FormatNumber(*flow.max_speed_mps),
                   "must be at least min_speed_mps (" + FormatNumber(lo) + ")");
    }
  }
}

/// The goal reachable from the start for the robot's footprint: a flood fill over the map
/// inflated by its radius.
void CheckReachable(const Scenario& s, const map::OccupancyGrid& grid, const End (&ends)[2],
                    double radius, const ReadContext& context, ProblemList& problems) {
  const map::OccupancyGrid inflated = map::Inflate(grid, *map::SharedDistanceField(grid), radius);
  const Cell start = *grid.CellContaining(ends[0].p_m);
  const Cell goal = *grid.CellContaining(ends[1].p_m);
  const std::vector<std::uint8_t> reached = map::ReachableCells(inflated, start);
  bool goal_reached = reached[grid.Index(goal)] != 0;
  // The goal cell's centre may be inflated although the goal point itself is clear.
  for (int di = -1; di <= 1 && !goal_reached; ++di) {
    for (int dj = -1; dj <= 1 && !goal_reached; ++dj) {
      const Cell next{goal.i + di, goal.j + dj};
      goal_reached = grid.InBounds(next) && reached[grid.Index(next)] != 0;
    }
  }
  if (!goal_reached) {
    problems.Add(context.WhereField("goal.x_m"), "goal",
                 "(" + FormatNumber(s.goal.x_m) + ", " + FormatNumber(s.goal.y_m) + ")",
                 "is unreachable from the start on the known map for a robot of radius " +
                     FormatNumber(radius) + " m");
  }
}

void CheckGeometry(const LoadedScenario& loaded, const ReadContext& context,
                   ProblemList& problems) {
  const Scenario& s = loaded.scenario;
  const map::OccupancyGrid& grid = loaded.grid;
  const double radius = PassageRadiusM(s.robot);
  const End ends[2] = {{"start", Vec2(s.start.x_m, s.start.y_m)},
                       {"goal", Vec2(s.goal.x_m, s.goal.y_m)}};
  const bool ends_ok = CheckEnds(grid, ends, radius, context, problems);
  CheckUnknownCells(s, grid, ends, context, problems);
  for (std::size_t k = 0; k < s.dynamic_obstacles.size(); ++k)
    CheckMotion(s, k, grid, context, problems);
  CheckCrowd(s, grid, context, problems);
  if (ends_ok) CheckReachable(s, grid, ends, radius, context, problems);
}

/// robot.footprint_m: a convex polygon around the centre, and then no radius_m (it is derived:
/// the polygon's circumscribed radius).
void CheckFootprint(RobotConfig& robot, const ReadContext& context, ProblemList& problems) {
  if (robot.footprint_m.empty()) return;
  if (const auto problem = ConvexFootprint::Problem(robot.footprint_m)) {
    problems.Add(context.WhereField("robot.footprint_m"), "robot.footprint_m", "", *problem);
    return;
  }
  if (context.locations.count("robot.radius_m") != 0) {
    problems.Add(
        context.WhereField("robot.radius_m"), "robot.radius_m", FormatNumber(robot.radius_m),
        "give radius_m or footprint_m, not both (with a footprint it is its circumscribed radius)");
    return;
  }
  robot.radius_m = ConvexFootprint(robot.footprint_m).circumscribed_m();
}

/// map.shapes: not on a random map (its draw would not know them), boxes of positive size,
/// finite centres.
void CheckShapes(const MapSpec& map, const ReadContext& context, ProblemList& problems) {
  const ShapesSpec& shapes = map.shapes;
  if (map.random.width > 0 && (!shapes.cylinders.empty() || !shapes.boxes.empty())) {
    problems.Add(context.WhereField("map.shapes"), "map.shapes", "",
                 "cannot be used with map.random");
  }
  for (std::size_t k = 0; k < shapes.boxes.size(); ++k) {
    const std::string field = "map.shapes.boxes[" + std::to_string(k) + "].size_m";
    const Vec2 size = shapes.boxes[k].size_m;
    if (!(size.x() > 0.0 && size.y() > 0.0)) {
      problems.Add(context.WhereField(field), field,
                   FormatNumber(size.x()) + ", " + FormatNumber(size.y()), "both must be > 0");
    }
  }
}

}  // namespace

LoadedScenario ParseScenario(const std::string& text, const std::string& path,
                             const std::vector<Override>& overrides) {
  return ReadScenario(map::ParseYamlText(text, path), overrides);
}

LoadedScenario ReadScenario(const map::YamlDocument& document,
                            const std::vector<Override>& overrides) {
  const std::string& path = document.path;
  ProblemList problems;
  ReadContext context{document, problems, {}, {}};
  for (const Override& override_ : overrides) ApplyOverride(document.root, override_, context);
  problems.ThrowIfAny();

  LoadedScenario loaded;
  loaded.path = path;
  MappingReader top(context, document.root, "");
  loaded.scenario.Visit(top);
  top.ReportUnknownKeys();

  Scenario& s = loaded.scenario;
  if (s.name.empty()) s.name = fs::path(path).stem().string();
  const int map_sources =
      !s.map.rows.empty() + !s.map.file.empty() + (s.map.random.width > 0) + HasExtent(s.map);
  if (map_sources != 1) {
    problems.Add(context.WhereField("map"), "map", "",
                 "give exactly one of rows (inline), file (.map or ROS .yaml), random and extent");
  }
  CheckShapes(s.map, context, problems);
  CheckFootprint(s.robot, context, problems);
  if ((s.map.random.width > 0) != (s.map.random.height > 0)) {
    problems.Add(context.WhereField("map.random"), "map.random", "", "needs both width and height");
  }
  if (s.unknown_obstacles.random_on_path_max > 0 &&
      s.unknown_obstacles.random_on_path_max < s.unknown_obstacles.random_on_path) {
    problems.Add(context.WhereField("unknown_obstacles.random_on_path_max"),
                 "unknown_obstacles.random_on_path_max",
                 std::to_string(s.unknown_obstacles.random_on_path_max),
                 "must be at least random_on_path (" + std::to_string(s.unknown_obstacles.random_on_path) + ")");
  }
  if (!s.map.file.empty() && context.locations.count("map.resolution_m") != 0 &&
      (fs::path(s.map.file).extension() == ".yaml" || fs::path(s.map.file).extension() == ".yml")) {
    problems.Add(context.WhereField("map.resolution_m"), "map.resolution_m",
                 FormatNumber(s.map.resolution_m),
                 "must not be set for a ROS map, whose .yaml gives its resolution");
  }
  CheckRates(s, context, problems);
  // The map's own problems join the report; the geometric checks need a sound scenario.
  if (map_sources == 1 && (s.map.random.width > 0) == (s.map.random.height > 0)) {
    try {
      loaded.grid = LoadKnownMap(loaded, context);
      AddShapes(s.map.shapes, loaded.grid);
    } catch (const InputError& error) {
      for (const Problem& problem : error.problems()) problems.Add(problem);
    }
  }
  problems.ThrowIfAny();
  CheckGeometry(loaded, context, problems);
  problems.ThrowIfAny();
  loaded.locations = std::move(context.locations);
  return loaded;
}

double PassageRadiusM(const RobotConfig& robot) {
  return robot.footprint_m.empty() ? robot.radius_m
                                   : ConvexFootprint(robot.footprint_m).inscribed_m();
}

double MaxRobotSpeedMps(const Scenario& scenario) {
  return scenario.motors.max_wheel_speed_radps
             ? *scenario.motors.max_wheel_speed_radps * scenario.robot.wheel_radius_m
             : scenario.robot.max_speed_mps;
}

map::OccupancyGrid KnownMapForSeed(const LoadedScenario& loaded, std::uint64_t seed) {
  const Scenario& s = loaded.scenario;
  if (s.map.random.width <= 0) return loaded.grid;
  if (seed == s.seed && loaded.grid.cell_count() > 0) return loaded.grid;  // drawn at load time
  for (int attempt = 0; attempt < kRandomMapAttempts; ++attempt) {
    Rng rng = Rng::ForStream(seed, "map/" + std::to_string(attempt));
    if (std::optional<map::OccupancyGrid> grid = DrawRandomMap(s, rng)) return *std::move(grid);
  }
  throw InputError(Problem{SourceLocation{loaded.path, 0, 0}, "map.random.blocked", FormatNumber(s.map.random.blocked),
                           "no connected map from start to goal in " + std::to_string(kRandomMapAttempts) +
                               " draws for seed " + std::to_string(seed) + "; lower it"});
}

int UnknownObstacleCount(const Scenario& s, std::uint64_t seed) {
  const UnknownObstaclesSpec& u = s.unknown_obstacles;
  if (u.random_on_path_max <= u.random_on_path) return u.random_on_path;
  Rng rng = Rng::ForStream(seed, "unknown_obstacles/count");
  return static_cast<int>(rng.UniformInt(u.random_on_path, u.random_on_path_max));
}

LoadedScenario LoadScenario(const std::string& path, const std::vector<Override>& overrides) {
  return ParseScenario(ReadFileOrThrow(path), path, overrides);
}

}  // namespace navbed::scenario
