#pragma once
/// The scenario file as plain structs (DESIGN.md, "Scenario file"). Every default lives in a
/// member initialiser here and nowhere else; each struct's Visit() lists its keys once, for
/// the reader (scenario_io.hpp), validation and `--set key.path=value` overrides. Lengths in
/// metres, angles in radians, rates in hertz, unless a key says otherwise.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "control/critic.hpp"
#include "control/dynamic_window.hpp"
#include "control/fusion_planner.hpp"
#include "control/local_planner.hpp"
#include "control/refuge.hpp"
#include "core/defaults.hpp"
#include "core/error.hpp"
#include "core/geometry.hpp"
#include "crowd/model.hpp"
#include "map/occupancy_grid.hpp"
#include "planning/planners.hpp"
#include "scenario/field_rules.hpp"

namespace navbed::scenario {

/// Where the known map comes from: inline `rows` or a `file`, exactly one of them.
/// A map drawn from the episode seed (the paper's "randomly changing environment"): each cell
/// blocked with probability `blocked`, the start's and goal's cells, the fixed unknown cells
/// and each moving obstacle's starting cell forced free, redrawn until a robot of the scenario's radius can get from start to
/// goal (scenario::KnownMapForSeed).
struct RandomMapSpec {
  int width = 0;        ///< cells; 0: no random map
  int height = 0;       ///< cells
  double blocked = 0.25;  ///< probability of a blocked cell

  template <typename V>
  void Visit(V& v) {
    v("width", width, NumberRule::Between(1, 4096));
    v("height", height, NumberRule::Between(1, 4096));
    v("blocked", blocked, NumberRule::Between(0.0, 0.9));
  }
};

/// A free grid of the given extent, for a map made of `shapes` (instead of rows, file or
/// random). Its cells are size / resolution, rounded up.
struct ExtentSpec {
  Vec2 origin_m = Vec2::Zero();  ///< the lower-left corner
  Vec2 size_m = Vec2::Zero();    ///< width and height, m; (0, 0): no extent

  template <typename V>
  void Visit(V& v) {
    v("origin_m", origin_m);
    v("size_m", size_m);
  }
};

/// Vertical cylinders of one radius (a Gazebo world's, seen from above).
struct CylinderGroupSpec {
  double radius_m = 0.0;
  std::vector<Vec2> centers_m;

  template <typename V>
  void Visit(V& v) {
    v("radius_m", radius_m, NumberRule::Positive().Required());
    v("centers_m", centers_m);
  }
};

/// A box seen from above: a rectangle of `size_m`, turned by `yaw_rad` about its centre.
struct BoxShapeSpec {
  Vec2 center_m = Vec2::Zero();
  Vec2 size_m = Vec2::Zero();  ///< each > 0
  double yaw_rad = 0.0;

  template <typename V>
  void Visit(V& v) {
    v("center_m", center_m, Presence::kRequired);
    v("size_m", size_m, Presence::kRequired);
    v("yaw_rad", yaw_rad, NumberRule::Between(-100.0, 100.0));
  }
};

/// Static shapes rasterised onto the map (map/shapes.hpp: a cell is blocked when its square
/// meets the shape with positive area), in metres, so the map's resolution can change.
struct ShapesSpec {
  std::vector<CylinderGroupSpec> cylinders;
  std::vector<BoxShapeSpec> boxes;

  template <typename V>
  void Visit(V& v) {
    v("cylinders", cylinders);
    v("boxes", boxes);
  }
};

struct MapSpec {
  /// Cell size for inline rows, Moving AI and random maps, m. A ROS map's own .yaml sets its
  /// size.
  double resolution_m = 1.0;
  /// Inline rows, '.' free and '#' or '@' blocked, the first line the top row.
  std::string rows;
  /// A Moving AI .map or ROS map_server .yaml, relative to the scenario file.
  std::string file;
  /// ROS maps: whether unknown pixels count as blocked (safe default) or free.
  bool unknown_is_blocked = true;
  /// Instead of rows or file: a map drawn from the episode seed.
  RandomMapSpec random;
  /// Instead of rows, file or random: a free grid of this extent (for `shapes`).
  ExtentSpec extent;
  /// Static shapes blocked on the map (with rows, file or extent; not with random).
  ShapesSpec shapes;

  template <typename V>
  void Visit(V& v) {
    v("resolution_m", resolution_m, NumberRule::Positive());
    v("rows", rows, ChoiceRule{});
    v("file", file, ChoiceRule{});
    v("unknown_is_blocked", unknown_is_blocked);
    v("random", random);
    v("extent", extent);
    v("shapes", shapes);
  }
};

/// The robot's initial pose in the world frame.
struct StartSpec {
  double x_m = 0.0;     ///< required
  double y_m = 0.0;     ///< required
  double yaw_rad = 0.0; ///< heading, counter-clockwise from +x

  template <typename V>
  void Visit(V& v) {
    v("x_m", x_m, NumberRule::Any().Required());
    v("y_m", y_m, NumberRule::Any().Required());
    v("yaw_rad", yaw_rad, NumberRule::Between(-100.0, 100.0));
  }
};

/// The goal point and how close the robot's centre must come to it.
struct GoalSpec {
  double x_m = 0.0;          ///< required
  double y_m = 0.0;          ///< required
  double tolerance_m = 0.3;  ///< arrival radius around the goal point, > 0

  template <typename V>
  void Visit(V& v) {
    v("x_m", x_m, NumberRule::Any().Required());
    v("y_m", y_m, NumberRule::Any().Required());
    v("tolerance_m", tolerance_m, NumberRule::Positive());
  }
};

/// A differential-drive robot with a circular (or convex) footprint. These are the limits the
/// planner assumes; the simulated motors' real limits are a separate setting (issue "Physics
/// world").
struct RobotConfig {
  double radius_m = 0.2;              ///< footprint radius, (0, 10]
  /// A convex polygon footprint instead of the disc ([[x, y], ...] in the robot's frame, x
  /// ahead, the centre (0, 0) strictly inside; core/footprint.hpp). With it, radius_m is not
  /// given: it becomes the polygon's circumscribed radius, for whatever needs a disc.
  std::vector<Vec2> footprint_m;
  double max_speed_mps = control::RobotLimits{}.max_speed_mps;  ///< forward speed limit, > 0
  double max_yaw_rate_radps = control::RobotLimits{}.max_yaw_rate_radps;  ///< yaw rate limit, > 0
  double max_accel_mps2 =
      control::RobotLimits{}.max_accel_mps2;  ///< linear acceleration limit, > 0
  double max_yaw_accel_radps2 =
      control::RobotLimits{}.max_yaw_accel_radps2;  ///< angular acceleration limit, > 0
  double wheel_radius_m = 0.05;       ///< > 0
  double wheel_base_m = 0.3;          ///< distance between the wheels, > 0
  /// How fast the local planner may drive backwards, >= 0 (0: never, the paper's robot).
  double max_reverse_speed_mps = 0.0;

  template <typename V>
  void Visit(V& v) {
    v("radius_m", radius_m, NumberRule{0.0, 10.0, true});
    v("footprint_m", footprint_m);
    v("max_speed_mps", max_speed_mps, NumberRule::Positive());
    v("max_yaw_rate_radps", max_yaw_rate_radps, NumberRule::Positive());
    v("max_accel_mps2", max_accel_mps2, NumberRule::Positive());
    v("max_yaw_accel_radps2", max_yaw_accel_radps2, NumberRule::Positive());
    v("wheel_radius_m", wheel_radius_m, NumberRule::Positive());
    v("wheel_base_m", wheel_base_m, NumberRule::Positive());
    v("max_reverse_speed_mps", max_reverse_speed_mps, NumberRule::NonNegative());
  }
};

/// The robot's real wheel motors (sim/wheel_motors.hpp), kept apart from the limits the
/// planner assumes (`robot`), so that a user can study the mismatch. An unset limit is the
/// robot's own, converted to the wheels: max_speed_mps / wheel_radius_m and
/// max_accel_mps2 / wheel_radius_m.
struct MotorsSpec {
  std::optional<double> max_wheel_speed_radps;   ///< > 0
  std::optional<double> max_wheel_accel_radps2;  ///< > 0
  double latency_s = 0.0;  ///< command delay, >= 0 (0: off)
  double lag_s = 0.0;      ///< first-order lag time constant, >= 0 (0: off)
  /// Wheel slip: every physics step each wheel's ground speed is its turning speed times
  /// (1 - slip u), u uniform in [0, 1) from the stream "wheel_slip"; the encoders see the
  /// turning speed. In [0, 0.9] (0: off).
  double slip = 0.0;

  template <typename V>
  void Visit(V& v) {
    v("max_wheel_speed_radps", max_wheel_speed_radps, NumberRule::Positive());
    v("max_wheel_accel_radps2", max_wheel_accel_radps2, NumberRule::Positive());
    v("latency_s", latency_s, NumberRule::Between(0.0, 10.0));
    v("lag_s", lag_s, NumberRule::Between(0.0, 10.0));
    v("slip", slip, NumberRule::Between(0.0, 0.9));
  }
};

/// A planar lidar on the robot.
struct LidarConfig {
  int beams = defaults::kLidarBeams;        ///< beams over the field of view, 1..100000
  double range_m = defaults::kLidarRangeM;  ///< maximum range, > 0
  double rate_hz =
      defaults::kLidarRateHz;  ///< scans per second; physics_hz must be a multiple of it
  double noise_std_m = 0.0;   ///< Gaussian range noise, >= 0
  double fov_rad =
      defaults::kLidarFovRad;  ///< field of view, (0, 2 pi]; the default sees all round
  double min_range_m = 0.0;   ///< closer returns read as max range, >= 0
  double dropout_probability = 0.0;  ///< chance a beam returns max range, [0, 1]
  /// Chance a whole scan is lost (the planner gets nothing that period), [0, 1]; drawn from
  /// the stream "lidar/scan_dropout".
  double scan_dropout_probability = 0.0;
  /// A blinded sector: beams within blind_width_rad / 2 of blind_center_rad (relative to the
  /// heading) return max range. Width in [0, 2 pi] (0: off).
  double blind_center_rad = 0.0;
  double blind_width_rad = 0.0;
  /// grid: exact ray marching (default); bullet: rays through the physics world.
  std::string backend = "grid";

  template <typename V>
  void Visit(V& v) {
    v("beams", beams, NumberRule::Between(1, 100000));
    v("range_m", range_m, NumberRule::Positive());
    v("rate_hz", rate_hz, NumberRule::Positive());
    v("noise_std_m", noise_std_m, NumberRule::NonNegative());
    v("fov_rad", fov_rad, NumberRule{0.0, 6.283185307179587, true});
    v("min_range_m", min_range_m, NumberRule::NonNegative());
    v("dropout_probability", dropout_probability, NumberRule::Between(0.0, 1.0));
    v("scan_dropout_probability", scan_dropout_probability, NumberRule::Between(0.0, 1.0));
    v("blind_center_rad", blind_center_rad, NumberRule::Between(-100.0, 100.0));
    v("blind_width_rad", blind_width_rad, NumberRule::Between(0.0, 6.283185307179587));
    v("backend", backend, ChoiceRule{"grid", "bullet"});
  }
};

/// The paper's DWA evaluation weights, G = a*heading + b*velocity + s*path + d*clearance
/// (its equation 5 with the section 4.2 values, the critic registry's paper weights). Each
/// >= 0, their sum > 0. `planner.critics` replaces them with any list of registered critics.
struct DwaWeights {
  double heading = control::FindCritic("heading")->paper_weight;
  double velocity = control::FindCritic("velocity")->paper_weight;
  double path = control::FindCritic("path")->paper_weight;
  double clearance = control::FindCritic("clearance")->paper_weight;

  template <typename V>
  void Visit(V& v) {
    v("heading", heading, NumberRule::NonNegative());
    v("velocity", velocity, NumberRule::NonNegative());
    v("path", path, NumberRule::NonNegative());
    v("clearance", clearance, NumberRule::NonNegative());
  }
};

/// The rolling window (control/rolling_window.hpp).
struct WindowSpec {
  double size_m = 6.0;         ///< side of the square window
  double resolution_m = 0.05;  ///< its cell size (the map's when that is finer)
  /// Whether the window holds every sensed cell the planner remembers, not only the latest
  /// scan's (control::FusionConfig::window_memory): for lidars that do not see all round.
  bool memory = false;

  template <typename V>
  void Visit(V& v) {
    v("size_m", size_m, NumberRule::Between(0.5, 100.0));
    v("resolution_m", resolution_m, NumberRule::Between(0.005, 10.0));
    v("memory", memory);
  }
};

/// The DWA's sample grid over its dynamic window (control::DynamicWindowConfig): linear speeds
/// by angular speeds, edges included. Each sample is rolled out: the DWA's cost per cycle is
/// their product.
struct SamplesSpec {
  int linear = control::DynamicWindowConfig{}.linear_samples;
  int angular = control::DynamicWindowConfig{}.angular_samples;

  template <typename V>
  void Visit(V& v) {
    v("linear", linear, NumberRule::Between(1, 101));
    v("angular", angular, NumberRule::Between(1, 201));
  }
};

/// The planner table's names plus "none" (pure local planning to the goal).
inline std::vector<std::string> GlobalPlannerChoices() {
  std::vector<std::string> names = planning::GlobalPlannerNames();
  names.push_back("none");
  return names;
}

/// One critic of `planner.critics` (control/critic.hpp's registry): replaces `planner.dwa`
/// when given, summed in the order listed.
struct CriticSpec {
  std::string name;
  double weight = 0.0;
  std::optional<double> min_span;  ///< the registry's when absent

  template <typename V>
  void Visit(V& v) {
    v("name", name, ChoiceRule(control::CriticNames(), Presence::kRequired));
    v("weight", weight, NumberRule::NonNegative().Required());
    v("min_span", min_span, NumberRule::Positive());
  }
};

/// How the DWA predicts tracked obstacles (control/prediction.hpp; with a tracker only).
struct PredictionSpec {
  double growth = control::PredictionConfig{}.growth;
  double margin_m = control::PredictionConfig{}.margin_m;
  double comfort_m = control::PredictionConfig{}.comfort_m;
  double horizon_s = control::PredictionConfig{}.horizon_s;

  template <typename V>
  void Visit(V& v) {
    v("growth", growth, NumberRule::NonNegative());
    v("margin_m", margin_m, NumberRule::NonNegative());
    v("comfort_m", comfort_m, NumberRule::NonNegative());
    v("horizon_s", horizon_s, NumberRule::Between(0.0, 30.0));
  }
};

struct PlannerConfig {
  /// Global planner by name (DESIGN.md "Planner names"); none gives pure DWA to the goal.
  std::string global = "improved";
  /// A registered local planner (control::LocalPlannerNames()): dwa, the paper's four-term
  /// evaluation; dwa_traditional, heading, velocity and clearance only (the path weight
  /// dropped, the other three rescaled to sum 1), for the paper's comparison; rpp, Regulated
  /// Pure Pursuit.
  std::string local = "dwa";
  DwaWeights dwa;
  SamplesSpec samples;
  std::vector<CriticSpec> critics;  ///< when not empty, the DWA's critics instead of `dwa`
  WindowSpec window;
  PredictionSpec prediction;
  /// What the robot knows beforehand: full, the map as loaded less `unknown_obstacles` (the
  /// default); none, nothing but the map's extent, its own pose and the goal (mapless: every
  /// obstacle is sensed). The world itself is the same either way.
  std::string prior = "full";
  /// Limits on each global search (planning::PlanBudget); 0: none. An exhausted budget fails
  /// the plan (no_path at the start). max_plan_time_s makes a run depend on the machine.
  int max_expansions = 0;
  double max_plan_time_s = 0.0;
  /// A disc robot with tracked movers drives to a refuge out of the way of one that would
  /// reach it where it stands (control/refuge.hpp, control::FusionConfig::yield); false: it
  /// stops where it is, as navbed did before yielding.
  bool yield = control::kYieldByDefault;
  /// The footprint's margin in a tight passage, where no path keeps the whole margin
  /// (control::FusionConfig::tight_margin_m); 0: no tight passages.
  double tight_margin_m = control::kTightMarginM;
  /// Head for the path's farthest point in sight when the key point hides behind a corner or
  /// the path bends away from the line to it (control::FusionConfig::guide_in_sight); false:
  /// the key point always (the paper's rule).
  bool guide_in_sight = true;
  /// A recovery once the DWA (or RPP) has kept the robot at rest by choice this long, s
  /// (control::FusionConfig::rest_timeout_s); 0: only after the progress timeout, as before.
  double rest_timeout_s = control::kRestTimeoutS;

  template <typename V>
  void Visit(V& v) {
    v("global", global, ChoiceRule(GlobalPlannerChoices()));
    v("local", local, ChoiceRule(control::LocalPlannerNames()));
    v("dwa", dwa);
    v("samples", samples);
    v("critics", critics);
    v("window", window);
    v("prediction", prediction);
    v("prior", prior, ChoiceRule{"full", "none"});
    v("max_expansions", max_expansions, NumberRule::Between(0, 2000000000));
    v("max_plan_time_s", max_plan_time_s, NumberRule::Between(0.0, 3600.0));
    v("yield", yield);
    v("tight_margin_m", tight_margin_m, NumberRule::Between(0.0, 0.05));
    v("guide_in_sight", guide_in_sight);
    v("rest_timeout_s", rest_timeout_s, NumberRule::Between(0.0, 60.0));
  }
};

/// Static obstacles the global planner does not know about and the lidar must find.
struct UnknownObstaclesSpec {
  /// That many cells on the first global path, drawn from the episode seed.
  int random_on_path = 0;
  /// When above random_on_path: the count itself is drawn per seed, uniformly in
  /// [random_on_path, random_on_path_max] (the paper family's "3 to 8 obstacles").
  int random_on_path_max = 0;
  /// Fixed cells [i, j], j counted from the bottom; each must be free on the known map.
  std::vector<Cell> cells;

  template <typename V>
  void Visit(V& v) {
    v("random_on_path", random_on_path, NumberRule::Between(0, 10000));
    v("random_on_path_max", random_on_path_max, NumberRule::Between(0, 10000));
    v("cells", cells);
  }
};

/// How a dynamic obstacle moves (sim/motion.hpp). The keys each type uses:
///   waypoints:   points_m (>= 2), speed_mps, loop (cycle | pingpong | once)
///   linear:      position_m, velocity_mps (reflects at the border and at static obstacles)
///   random_walk: position_m, area_m ([[x0, y0], [x1, y1]]), speed_mps, turn_interval_s
///   appear:      position_m, and at_s or within_m (a static obstacle that appears at that
///                sim time, or when the robot's centre comes within that distance)
struct MotionSpec {
  std::string type = "waypoints";
  /// Waypoints in the world frame, m; the obstacle starts at the first.
  std::vector<Vec2> points_m;
  double speed_mps = 0.5;  ///< waypoints and random_walk, > 0
  std::string loop = "pingpong";
  /// linear, random_walk and appear: where the obstacle starts (or appears), m.
  Vec2 position_m = Vec2::Zero();
  Vec2 velocity_mps = Vec2::Zero();  ///< linear, m/s
  std::vector<Vec2> area_m;          ///< random_walk: lower-left and upper-right corners, m
  double turn_interval_s = 2.0;      ///< random_walk: a new heading this often, > 0
  std::optional<double> at_s;        ///< appear: at this sim time, >= 0
  std::optional<double> within_m;    ///< appear: when the robot comes this close, > 0

  template <typename V>
  void Visit(V& v) {
    v("type", type, ChoiceRule{"waypoints", "linear", "random_walk", "appear"});
    v("points_m", points_m);
    v("speed_mps", speed_mps, NumberRule::Positive());
    v("loop", loop, ChoiceRule{"cycle", "pingpong", "once"});
    v("position_m", position_m);
    v("velocity_mps", velocity_mps);
    v("area_m", area_m);
    v("turn_interval_s", turn_interval_s, NumberRule::Positive());
    v("at_s", at_s, NumberRule::NonNegative());
    v("within_m", within_m, NumberRule::Positive());
  }
};

struct DynamicObstacleSpec {
  std::string shape = "cylinder";
  double radius_m = 0.3;  ///< cylinder radius, or half the side of a square box, > 0
  MotionSpec motion;

  template <typename V>
  void Visit(V& v) {
    v("shape", shape, ChoiceRule{"cylinder", "box"});
    v("radius_m", radius_m, NumberRule::Positive());
    v("motion", motion);
  }
};

/// One pedestrian of `crowd.agents`: where it starts and walks (route_m[0] is the start), what
/// it does at the end, and its disc and speed (the crowd's when absent).
struct CrowdAgentSpec {
  std::vector<Vec2> route_m;
  std::string route_end = "stop";
  std::optional<double> radius_m;
  std::optional<double> preferred_speed_mps;

  template <typename V>
  void Visit(V& v) {
    v("route_m", route_m);
    v("route_end", route_end, ChoiceRule{"stop", "cycle", "pingpong"});
    v("radius_m", radius_m, NumberRule::Positive());
    v("preferred_speed_mps", preferred_speed_mps, NumberRule::Positive());
  }
};

/// CrowdNav's circle crossing: `count` agents on the circle of `radius_m` around `center_m`, at
/// angles drawn uniformly, each displaced by up to noise_m / 2 along each axis, each walking to
/// the point opposite its start; a draw closer than the two radii plus discomfort_m to an agent
/// already placed, to its goal, or to the robot's start or goal is drawn again.
struct CircleCrossingSpec {
  int count = 0;
  double radius_m = 4.0;
  Vec2 center_m = Vec2::Zero();
  double noise_m = 1.0;  ///< CrowdNav: the preferred speed's worth of metres
  double discomfort_m = 0.2;

  template <typename V>
  void Visit(V& v) {
    v("count", count, NumberRule::Between(0, 1000));
    v("radius_m", radius_m, NumberRule::Positive());
    v("center_m", center_m);
    v("noise_m", noise_m, NumberRule::NonNegative());
    v("discomfort_m", discomfort_m, NumberRule::NonNegative());
  }
};

/// CrowdNav's square crossing: `count` agents starting on one side (x < 0 or > 0, drawn) of the
/// square of `width_m` around `center_m` at a uniform point of that half, walking to a uniform
/// point of the other half; starts (and goals) closer than the two radii plus discomfort_m to
/// another agent's start (goal) or to the robot's start (goal) are drawn again.
struct SquareCrossingSpec {
  int count = 0;
  double width_m = 10.0;
  Vec2 center_m = Vec2::Zero();
  double discomfort_m = 0.2;

  template <typename V>
  void Visit(V& v) {
    v("count", count, NumberRule::Between(0, 1000));
    v("width_m", width_m, NumberRule::Positive());
    v("center_m", center_m);
    v("discomfort_m", discomfort_m, NumberRule::NonNegative());
  }
};

/// A flow of pedestrians (corridors, doorways, overtaking): `count` agents, each starting at a
/// uniform point of the rectangle `from_m` (two opposite corners) and walking through the
/// points `via_m` (a doorway, a corner: the models steer straight at the next point) to a
/// uniform point of `to_m`, at a preferred speed uniform in [min_speed_mps, max_speed_mps] (both
/// default to the crowd's preferred speed); starts and goals keep clear as in the crossings.
/// With group_size > 1 each of the `count` draws is a group walking together (crowd::FlowGroup:
/// side by side, one speed and route), so the flow has count x group_size agents.
struct CrowdFlowSpec {
  int count = 0;
  int group_size = 1;
  std::vector<Vec2> from_m;
  std::vector<Vec2> to_m;
  std::vector<Vec2> via_m;
  std::optional<double> min_speed_mps;
  std::optional<double> max_speed_mps;
  double discomfort_m = 0.2;

  template <typename V>
  void Visit(V& v) {
    v("count", count, NumberRule::Between(0, 1000));
    v("group_size", group_size, NumberRule::Between(1, 10));
    v("from_m", from_m);
    v("to_m", to_m);
    v("via_m", via_m);
    v("min_speed_mps", min_speed_mps, NumberRule::Positive());
    v("max_speed_mps", max_speed_mps, NumberRule::Positive());
    v("discomfort_m", discomfort_m, NumberRule::NonNegative());
  }
};

/// Pedestrians (crowd/crowd.hpp) driven by a registered model, each a kinematic body the lidar
/// sees: the given agents, then those of the spawn rules (drawn per seed, agent k from its own
/// stream "crowd/<k>").
struct CrowdSpec {
  std::string model = "orca";  ///< crowd::CrowdModelNames()
  /// Whether the agents see (and avoid) the robot; false is CrowdNav's invisible robot, which
  /// leaves the robot alone responsible.
  bool robot_visible = true;
  double radius_m = 0.3;
  double preferred_speed_mps = 1.0;
  double height_m = 1.7;
  /// How often the model chooses the agents' velocities (they move at the physics rate in
  /// between): a divisor of sim.physics_hz. CrowdNav decides at 4 Hz.
  double decision_hz = 10.0;
  /// At the end of a spawned agent's walk: stop (CrowdNav) or walk back and forth (pingpong).
  std::string spawned_route_end = "stop";
  std::vector<CrowdAgentSpec> agents;
  CircleCrossingSpec circle;
  SquareCrossingSpec square;
  std::vector<CrowdFlowSpec> flows;

  template <typename V>
  void Visit(V& v) {
    v("model", model, ChoiceRule(crowd::CrowdModelNames()));
    v("robot_visible", robot_visible);
    v("radius_m", radius_m, NumberRule::Positive());
    v("preferred_speed_mps", preferred_speed_mps, NumberRule{0.0, 10.0, true});
    v("height_m", height_m, NumberRule::Positive());
    v("decision_hz", decision_hz, NumberRule::Positive());
    v("spawned_route_end", spawned_route_end, ChoiceRule{"stop", "cycle", "pingpong"});
    v("agents", agents);
    v("circle", circle);
    v("square", square);
    v("flows", flows);
  }
};

/// Tracks of the moving bodies (position, velocity, radius): `truth`, a sensor that reads them
/// from the world (for studying planning alone); `lidar`, the planner's own tracker on its
/// scans against the known map (control/scan_tracker.hpp; with planner.prior full). With tracks,
/// the DWA predicts each one along its velocity (planner.prediction); `none`: the planner sees
/// movers only as lidar returns.
struct TrackerSpec {
  std::string source = "none";
  double rate_hz = 10.0;

  template <typename V>
  void Visit(V& v) {
    v("source", source, ChoiceRule{"none", "truth", "lidar"});
    v("rate_hz", rate_hz, NumberRule::Positive());
  }
};

/// Rates and limits of the episode loop, all on simulated time.
struct SimConfig {
  double physics_hz =
      defaults::kPhysicsHz;   ///< fixed physics step rate; a multiple of control_hz and rate_hz
  double control_hz = 10.0;   ///< control cycles per second, > 0
  double time_limit_s = 120.0;  ///< episode ends with timeout after this, > 0
  /// Physics steps in which no contact can begin skip Bullet and do what it would do, to the
  /// bit (sim::WorldConfig::skip_contact_free_steps); false: Bullet steps every time, the same
  /// run more slowly (a check of that claim).
  bool contact_free_steps = true;

  template <typename V>
  void Visit(V& v) {
    v("physics_hz", physics_hz, NumberRule{1.0, 100000.0});
    v("control_hz", control_hz, NumberRule::Positive());
    v("time_limit_s", time_limit_s, NumberRule{0.0, 1e6, true});
    v("contact_free_steps", contact_free_steps);
  }
};

/// A benchmark's scoring (the BARN Challenge's): with a reference path, each episode's result
/// has barn_score = success x OT / clip(T, 2 OT, 8 OT), OT = reference_length_m /
/// reference_speed_mps, T the episode's time.
struct BenchmarkSpec {
  double reference_length_m = 0.0;   ///< 0: no score
  double reference_speed_mps = 2.0;  ///< BARN: the Jackal's top speed

  template <typename V>
  void Visit(V& v) {
    v("reference_length_m", reference_length_m, NumberRule::NonNegative());
    v("reference_speed_mps", reference_speed_mps, NumberRule::Positive());
  }
};

/// Fault injection for testing a pipeline's handling of numerical faults: at the first
/// opportunity at or after inject_nan_at_s, a NaN goes into a scan's first beam, the command's
/// linear speed, or the robot's pose in the physics world. The episode must end `sim_invalid`.
struct DebugSpec {
  std::string inject_nan_into = "none";
  double inject_nan_at_s = 0.0;
  template <typename V>
  void Visit(V& v) {
    v("inject_nan_into", inject_nan_into, ChoiceRule{"none", "scan", "command", "state"});
    v("inject_nan_at_s", inject_nan_at_s, NumberRule::NonNegative());
  }
};
/// A whole scenario file. `name` defaults to the file's stem; `seed` is overridden by --seed.
struct Scenario {
  std::string name;
  std::uint64_t seed = 0;
  MapSpec map;
  StartSpec start;
  GoalSpec goal;
  RobotConfig robot;
  MotorsSpec motors;
  LidarConfig lidar;
  PlannerConfig planner;
  UnknownObstaclesSpec unknown_obstacles;
  std::vector<DynamicObstacleSpec> dynamic_obstacles;
  CrowdSpec crowd;
  TrackerSpec tracker;
  SimConfig sim;
  BenchmarkSpec benchmark;
  DebugSpec debug;

  template <typename V>
  void Visit(V& v) {
    v("name", name, ChoiceRule{});
    v("seed", seed);
    v("map", map, Presence::kRequired);
    v("start", start, Presence::kRequired);
    v("goal", goal, Presence::kRequired);
    v("robot", robot);
    v("motors", motors);
    v("lidar", lidar);
    v("planner", planner);
    v("unknown_obstacles", unknown_obstacles);
    v("dynamic_obstacles", dynamic_obstacles);
    v("crowd", crowd);
    v("tracker", tracker);
    v("sim", sim);
    v("benchmark", benchmark);
    v("debug", debug);
  }
};

/// A scenario as loaded: the structs, where they came from, and the known map they describe.
/// Where `field` was by `locations` (dotted path -> where its value is), or the whole file
/// `path` (line 0) when it is not there: left at its default.
inline SourceLocation FieldLocation(const std::map<std::string, SourceLocation>& locations,
                                    const std::string& path, const std::string& field) {
  const auto found = locations.find(field);
  return found != locations.end() ? found->second : SourceLocation{path, 0, 0};
}

struct LoadedScenario {
  Scenario scenario;
  std::string path;           ///< the scenario file as given
  std::string map_path;       ///< the resolved map file, empty for inline rows
  /// The known map (what the global planner sees); for a random map, the one drawn for the
  /// scenario's own seed (KnownMapForSeed gives any other).
  map::OccupancyGrid grid;
  /// Where each field read from the file (dotted path, "crowd.circle.count") was: its line, or
  /// the --set that gave it.
  std::map<std::string, SourceLocation> locations;
  /// Where `field` was, or the whole file (line 0) when it was left at its default: for checks
  /// made after loading (an episode's spawn rules) to name the line.
  SourceLocation Where(const std::string& field) const {
    return FieldLocation(locations, path, field);
  }
};

}  // namespace navbed::scenario
