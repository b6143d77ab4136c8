#pragma once
/// World: the Bullet physics world of one episode (the only place Bullet lives, behind a
/// pimpl).
///
/// The known map's blocked cells are one static btBvhTriangleMeshShape built from greedily
/// merged rectangles (map/rectangles.hpp) through btTriangleIndexVertexArray over the world's
/// own arrays, with closed walls around the map's border; obstacles are `obstacle_height_m`
/// tall. The robot is a cylinder moving in the plane (linear factor (1, 1, 0), angular factor
/// (0, 0, 1)); before every physics step its velocity is set to the twist its two wheel motors
/// produce (sim/wheel_motors.hpp), and Bullet's contact solver keeps it out of the walls.
/// Fixed step 1 / physics_hz, sim time only, no wall clock: the same inputs give the same
/// states bit for bit. After every step a contact monitor records each new collision and the
/// robot's clearance. Not thread-safe; one World per thread (worlds are independent).

#include <cstdint>
#include <memory>
#include <vector>

#include "core/defaults.hpp"
#include "core/geometry.hpp"
#include "core/rng.hpp"
#include "crowd/crowd.hpp"
#include "map/occupancy_grid.hpp"
#include "map/rectangles.hpp"
#include "sim/lidar.hpp"
#include "sim/motion.hpp"
#include "sim/sensor_reading.hpp"
#include "sim/wheel_motors.hpp"

namespace navbed::sim {

struct WorldConfig {
  double physics_hz = defaults::kPhysicsHz;  ///< fixed step rate, > 0
  double obstacle_height_m = 0.5;   ///< height of the static obstacles and border walls, > 0
  /// Steps in which no contact can begin (the robot's clearance exceeds all travel in the
  /// step by 5 cm) skip Bullet's collision detection and solver and do what they would have
  /// done to the bodies, to the bit. Off: every step is Bullet's (for tests comparing both).
  bool skip_contact_free_steps = true;
};

struct RobotSpec {
  double radius_m = 0.2;  ///< cylinder radius, > 0; with a footprint, its circumscribed
  /// A convex footprint (robot frame) instead of the cylinder: a box when it is a rectangle
  /// centred on the robot along its axes (the Jackal), else a convex hull with a 1 mm margin
  /// (contacts then begin 1 mm early). Empty: the cylinder of radius_m.
  std::vector<Vec2> footprint_m;
  double height_m = 0.3;            ///< cylinder height, > 0
  DiffDriveGeometry geometry;
  WheelMotorConfig motors;
  Pose2 start;                      ///< initial pose in the world frame
  /// Wheel slip in [0, 1): every step each wheel's ground speed is its turning speed times
  /// (1 - wheel_slip u), u uniform in [0, 1) from `slip_rng`; the encoders (odometry) see the
  /// turning speed. 0: no slip, and no draws.
  double wheel_slip = 0.0;
  Rng slip_rng{0};
};

/// One collision: the first physics step of a contact between the robot and another body.
struct CollisionEvent {
  double time_s = 0.0;
  bool static_obstacle = true;      ///< the map's mesh or border; false: a moving body
  int other_index = -1;             ///< the moving body's index, -1 for static
  Vec2 point_m = Vec2::Zero();      ///< contact point on the robot, world frame
  double penetration_m = 0.0;       ///< >= 0
  double approach_speed_mps = 0.0;  ///< robot's velocity into the obstacle along the normal
  bool robot_at_fault = true;       ///< the robot moved into the obstacle (not hit while still)
};

/// A moving obstacle: a kinematic cylinder (or square box of half side `radius_m`) that
/// follows its motion model exactly and pushes whatever it meets.
struct MovingBodySpec {
  bool box = false;
  double radius_m = 0.3;   ///< cylinder radius or half the box's side, > 0
  double height_m = 0.5;   ///< > 0
  Motion motion;
  /// `appear` obstacles: absent (not in the world, not seen, no clearance) until sim time
  /// appear_at_s, or until the robot's centre comes within appear_within_m of it.
  std::optional<double> appear_at_s;
  std::optional<double> appear_within_m;
};

/// Where a moving body is after the last step.
struct MovingBodyState {
  bool present = true;     ///< false: an `appear` obstacle that has not appeared yet
  Vec2 position_m = Vec2::Zero();
  Vec2 velocity_mps = Vec2::Zero();
  double radius_m = 0.0;
  bool box = false;
  int agent = -1;  ///< the crowd agent it is (World::SetCrowd), -1 for a scripted body
};

/// A plain-data view of the world at one time, for the renderer and the episode log: they
/// read it without touching Bullet. The static rectangles are the mesh's (cell units).
struct WorldSnapshot {
  double time_s = 0.0;
  Pose2 robot_pose;
  Twist2 robot_twist;
  double robot_radius_m = 0.0;
  std::vector<MovingBodyState> moving_bodies;
  const std::vector<map::CellRect>* static_rectangles = nullptr;  ///< owned by the World
  double resolution_m = 1.0;
  Vec2 origin_m = Vec2::Zero();
  std::optional<LidarScan> last_scan;  ///< the latest ScanGrid or ScanBullet, if any
  /// The last reading of each sensor that recorded one (sim/sensor.hpp), in the order the
  /// sensors first read.
  std::vector<SensorReading> readings;
};

class World {
 public:
  /// `grid`: the true static world, kept by the World (pass an rvalue to move it in).
  World(map::OccupancyGrid grid, const WorldConfig& config, const RobotSpec& robot);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Adds a moving obstacle (before the first Step); returns its index.
  int AddMovingBody(const MovingBodySpec& spec);
  std::vector<MovingBodyState> moving_bodies() const;
  /// Pedestrians (before the first Step): each agent of `crowd` becomes a kinematic cylinder
  /// of its radius and `height_m`, after the moving bodies added so far. Every physics step the
  /// crowd steps first (seeing the robot as the disc of its circumscribed radius when
  /// `robot_visible`; never the scripted bodies), and its agents' bodies then follow it.
  void SetCrowd(std::unique_ptr<crowd::Crowd> crowd, bool robot_visible, double height_m = 1.7);
  /// The crowd, or null.
  const crowd::Crowd* crowd() const;

  /// A lidar scan from the robot's pose with the `grid` backend: the known grid and every
  /// moving body, never the robot. Noise and dropouts from `rng` (the lidar's own stream).
  /// The scan is also kept as the snapshot's last scan.
  LidarScan ScanGrid(const LidarConfig& config, Rng& rng);
  /// Keeps `reading` as its sensor's last (replacing the one before).
  void RecordReading(const SensorReading& reading);
  /// The same scan with the `bullet` backend: rays (at `lidar_height_m`) through the static
  /// mesh and the moving bodies' shapes with btCollisionWorld::rayTestSingle, which, unlike
  /// world->rayTest, is safe to call from several threads on different worlds.
  LidarScan ScanBullet(const LidarConfig& config, Rng& rng, double lidar_height_m = 0.2);

  /// New wheel-speed targets for the motors, issued now (sim time).
  void CommandWheels(double left_radps, double right_radps);
  /// Advances one physics step: motors, robot velocity, Bullet, contact monitor.
  void Step();

  double time_s() const;
  std::int64_t steps() const;
  /// Ground truth from Bullet.
  Pose2 robot_pose() const;
  /// Moves the robot's body to `pose` (keeping its velocity). For tests and fault injection:
  /// a NaN here is a numerical blow-up as a physics engine produces one.
  void SetRobotPose(const Pose2& pose);
  Twist2 robot_twist() const;
  const WheelMotors& motors() const;
  /// Wheel encoders: each wheel's angle turned since the start, rad (left, right).
  std::pair<double, double> wheel_angles_rad() const;
  /// Dead reckoning from the encoders (the unicycle model over each step's wheel-angle
  /// increments), starting at the start pose: what the robot believes, next to the ground
  /// truth of robot_pose(). They part ways when the robot is pushed or blocked.
  Pose2 odometry_pose() const;
  /// Every collision so far, in order.
  const std::vector<CollisionEvent>& collisions() const;
  /// Distance from the robot's surface to the nearest obstacle, static or moving, after the
  /// last step, m
  /// (negative when overlapping): exact up to 0.5 m; beyond that a lower bound within one cell
  /// diagonal of the truth (cheap where nothing is near). A footprint robot: the polygon's
  /// outline against the static grid (ConvexFootprint::SurfaceLowerBound on the distance field,
  /// a lower bound within a cell diagonal and 1 cm), moving bodies against its circumscribed disc.
  double robot_clearance_m() const;
  /// A lower bound of robot_clearance_m() (often it, exactly) that costs no search: for a
  /// caller to whom every clearance above some value is alike (the metrics' least so far). The
  /// static world's part is bounded from the last exact value by how far the robot has moved
  /// since, so asking for robot_clearance_m() now and then keeps it tight.
  double robot_clearance_lower_bound_m() const;
  /// Steps that skipped Bullet because no contact could begin (WorldConfig), so far.
  std::int64_t contact_free_steps() const;
  /// Number of rectangles in the static mesh (for benchmarks and tests).
  std::size_t static_rectangles() const;
  /// The true static world it was built on (its `grid`).
  const map::OccupancyGrid& grid() const;
  /// The state now as plain data (valid while the World lives).
  WorldSnapshot Snapshot() const;
  /// FNV-1a over the bits of the robot's pose and velocity: equal hashes, equal states.
  std::uint64_t StateHash() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace navbed::sim
