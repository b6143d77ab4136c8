#include "sim/world.hpp"

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "core/check.hpp"
#include "core/footprint.hpp"
#include "core/hash.hpp"
#include "map/block_grid.hpp"
#include "map/distance_field.hpp"
#include "map/rectangles.hpp"

namespace navbed::sim {
namespace {

// Appends an axis-aligned box from (x0, y0, 0) to (x1, y1, height) to the triangle arrays:
// its top and four sides (the floor side is never touched by a planar robot).
void AppendBox(std::vector<btScalar>& vertices, std::vector<int>& indices, double x0, double y0,
               double x1, double y1, double height) {
  const int base = static_cast<int>(vertices.size() / 3);
  const double xs[2] = {x0, x1}, ys[2] = {y0, y1}, zs[2] = {0.0, height};
  for (int z = 0; z < 2; ++z) {
    for (int corner = 0; corner < 4; ++corner) {
      const int xi = (corner == 1 || corner == 2) ? 1 : 0, yi = corner >= 2 ? 1 : 0;
      vertices.push_back(static_cast<btScalar>(xs[xi]));
      vertices.push_back(static_cast<btScalar>(ys[yi]));
      vertices.push_back(static_cast<btScalar>(zs[z]));
    }
  }
  // Corners counter-clockwise: 0 (x0, y0), 1 (x1, y0), 2 (x1, y1), 3 (x0, y1); +4 on top.
  const int faces[5][4] = {{4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for (const auto& face : faces) {
    const int tri[6] = {face[0], face[1], face[2], face[0], face[2], face[3]};
    for (int v : tri) indices.push_back(base + v);
  }
}

}  // namespace

struct World::Impl {
  const map::OccupancyGrid grid;  ///< the true static world, the World's own copy
  WorldConfig config;
  RobotSpec robot_spec;
  double dt_s;
  std::int64_t steps = 0;
  WheelMotors motors;

  // Bullet, in construction order (destroyed in reverse). The default pools hold 4096
  // manifolds and 4096 algorithms (several MiB written at construction, most of an episode's
  // set-up time on a small map); only pairs with the robot, the one dynamic body, collide (the
  // mesh and the kinematic bodies are never paired among themselves), so a few manifolds and
  // algorithms are live at once, and a pool that runs out falls back to the heap. 256 of each
  // took 0.6-0.8 ms to construct in a fresh process, 32 about 0.2 ms (2026-12-25).
  static btDefaultCollisionConstructionInfo PoolSizes() {
    btDefaultCollisionConstructionInfo info;
    info.m_defaultMaxPersistentManifoldPoolSize = 32;
    info.m_defaultMaxCollisionAlgorithmPoolSize = 32;
    return info;
  }
  btDefaultCollisionConfiguration collision_configuration{PoolSizes()};
  btCollisionDispatcher dispatcher{&collision_configuration};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_configuration};

  // The static mesh in parts: Bullet's quantized BVH keeps a triangle's index in 21 bits (and
  // its part's in 10), so a part holds at most 2^21 triangles; a 4096 x 4096 random map has
  // about 10 M, and one part of them corrupted the tree (a crash in the first contact).
  static constexpr std::size_t kMaxTrianglesPerPart = std::size_t{1} << 20;
  struct MeshPart {
    std::vector<btScalar> vertices;
    std::vector<int> indices;
  };
  std::vector<MeshPart> mesh_parts;
  std::vector<map::CellRect> rectangles;
  std::unique_ptr<btTriangleIndexVertexArray> mesh_arrays;
  std::unique_ptr<btBvhTriangleMeshShape> mesh_shape;
  std::unique_ptr<btRigidBody> mesh_body;

  std::unique_ptr<btConvexShape> robot_shape;
  std::optional<ConvexFootprint> footprint;  ///< the robot's, when it is not the cylinder
  std::unique_ptr<btRigidBody> robot_body;

  struct MovingBody {
    MovingBodySpec spec;
    int agent = -1;       // the crowd agent it follows, or -1
    bool present = true;  // false until an `appear` obstacle appears
    std::unique_ptr<btCollisionShape> shape;
    std::unique_ptr<btDefaultMotionState> motion_state;
    std::unique_ptr<btRigidBody> body;
  };
  std::vector<std::unique_ptr<MovingBody>> moving;
  std::unique_ptr<crowd::Crowd> crowd;
  bool robot_visible = false;

  double left_angle_rad = 0.0, right_angle_rad = 0.0;  // encoders
  std::optional<LidarScan> last_scan;
  std::vector<SensorReading> readings;  ///< the last of each sensor
  Pose2 odometry;

  std::vector<CollisionEvent> collisions;
  std::set<const btCollisionObject*> touching;  // bodies in contact after the last step
  btVector3 commanded_velocity{0, 0, 0};        // the wheels' velocity, before the solver
  // A contact begins at distance <= 0 and lasts while the distance stays within this, so a
  // robot resting against a wall (distance flickering around 0) is one collision, not many.
  static constexpr btScalar kReleaseDistanceM = 0.002;
  // The clearance is exact up to this far beyond the robot's radius (see UpdateClearance).
  static constexpr double kExactClearanceMarginM = 0.5;
  // The robot's clearance after the last step (ExactClearance), or while `clearance_exact` is
  // false a lower bound of it (StaticBound): the static world's part of it costs a search near
  // obstacles, which most steps' callers need not pay (see UpdateClearance).
  mutable double clearance_m = 0.0;
  mutable bool clearance_exact = true;
  double movers_nearest_m = 0.0;  ///< this step's nearest moving body, from the robot's centre
  /// The static part of the last exact clearance: the nearest static obstacle measured from the
  /// robot's centre (its radius added back), at pose `at`.
  struct StaticNearest {
    bool valid = false;
    Pose2 at;
    double nearest_m = 0.0;
  };
  mutable StaticNearest last_static;
  // Contact-free steps (NoContactCanBegin): the margin beyond all travel, and this step's
  // largest displacement of a moving body (infinite when one appeared).
  static constexpr double kContactSkinM = 0.05;
  double movers_reach_m = 0.0;
  std::int64_t contact_free_steps = 0;

  Impl(map::OccupancyGrid grid_in, const WorldConfig& config_in, const RobotSpec& spec)
      : grid(std::move(grid_in)),
        config(config_in),
        robot_spec(spec),
        dt_s(1.0 / config_in.physics_hz),
        motors(spec.motors),
        odometry(spec.start) {
    world.setGravity(btVector3(0, 0, 0));
    // Bounding boxes of static objects (the mesh, bodies that never move) do not change:
    // Bullet need not recompute them every step (it still does for the robot and the
    // kinematic bodies).
    world.setForceUpdateAllAabbs(false);
    BuildStaticMesh();
    BuildRobot();
    UpdateClearance();
  }

  ~Impl() {
    for (const auto& m : moving) {
      if (m->present) world.removeRigidBody(m->body.get());
    }
    world.removeRigidBody(robot_body.get());
    if (mesh_body) world.removeRigidBody(mesh_body.get());
  }

  void BuildStaticMesh() {
    const double res = grid.resolution_m();
    const Vec2 origin = grid.origin_m();
    const double height = config.obstacle_height_m;
    rectangles = map::MergeBlockedCells(grid);
    const auto box = [&](double bx0, double by0, double bx1, double by1) {
      if (mesh_parts.empty() || mesh_parts.back().indices.size() / 3 + 12 > kMaxTrianglesPerPart) {
        mesh_parts.emplace_back();
      }
      AppendBox(mesh_parts.back().vertices, mesh_parts.back().indices, bx0, by0, bx1, by1, height);
    };
    for (const map::CellRect& r : rectangles) {
      box(origin.x() + r.i0 * res, origin.y() + r.j0 * res, origin.x() + r.i1 * res, origin.y() + r.j1 * res);
    }
    // The closed border: four walls just outside the map.
    const double w = grid.width() * res, h = grid.height() * res, t = std::max(res, 0.5);
    const double x0 = origin.x(), y0 = origin.y();
    box(x0 - t, y0 - t, x0 + w + t, y0);
    box(x0 - t, y0 + h, x0 + w + t, y0 + h + t);
    box(x0 - t, y0, x0, y0 + h);
    box(x0 + w, y0, x0 + w + t, y0 + h);
    NAVBED_CHECK(mesh_parts.size() <= 1024, mesh_parts.size());  // 10 bits of part index
    mesh_arrays = std::make_unique<btTriangleIndexVertexArray>();
    for (const MeshPart& part : mesh_parts) {
      btIndexedMesh mesh;
      mesh.m_numTriangles = static_cast<int>(part.indices.size() / 3);
      mesh.m_triangleIndexBase = reinterpret_cast<const unsigned char*>(part.indices.data());
      mesh.m_triangleIndexStride = static_cast<int>(3 * sizeof(int));
      mesh.m_numVertices = static_cast<int>(part.vertices.size() / 3);
      mesh.m_vertexBase = reinterpret_cast<const unsigned char*>(part.vertices.data());
      mesh.m_vertexStride = static_cast<int>(3 * sizeof(btScalar));
      mesh_arrays->addIndexedMesh(mesh, PHY_INTEGER);
    }
    mesh_shape = std::make_unique<btBvhTriangleMeshShape>(mesh_arrays.get(), true);
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, mesh_shape.get());
    info.m_friction = 0.0;
    mesh_body = std::make_unique<btRigidBody>(info);
    world.addRigidBody(mesh_body.get());
  }

  void BuildRobot() {
    const double h = robot_spec.height_m;
    robot_shape = RobotShape();
    btTransform start;
    start.setIdentity();
    start.setOrigin(btVector3(robot_spec.start.p_m.x(), robot_spec.start.p_m.y(), h / 2));
    start.setRotation(btQuaternion(btVector3(0, 0, 1), robot_spec.start.yaw_rad));
    // No motion state: navbed reads the body's own transform, and Bullet then skips
    // interpolating one every step.
    const btScalar mass = 10.0;
    btVector3 inertia(0, 0, 0);
    robot_shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, robot_shape.get(), inertia);
    info.m_startWorldTransform = start;
    info.m_friction = 0.0;
    info.m_restitution = 0.0;
    robot_body = std::make_unique<btRigidBody>(info);
    robot_body->setLinearFactor(btVector3(1, 1, 0));
    robot_body->setAngularFactor(btVector3(0, 0, 1));
    robot_body->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(robot_body.get());
  }

  std::unique_ptr<btConvexShape> RobotShape() {
    const double r = robot_spec.radius_m, h = robot_spec.height_m;
    if (robot_spec.footprint_m.empty())
      return std::make_unique<btCylinderShapeZ>(btVector3(r, r, h / 2));
    footprint.emplace(robot_spec.footprint_m);
    const std::vector<Vec2>& v = footprint->vertices();
    // A centred axis-aligned rectangle (counter-clockwise from any corner): Bullet's box, whose
    // margin lies inside its extents.
    const Vec2 half = v[0].cwiseAbs();
    const bool rectangle = v.size() == 4 && std::all_of(v.begin(), v.end(), [&](const Vec2& p) {
                             return p.cwiseAbs() == half;
                           });
    if (rectangle) return std::make_unique<btBoxShape>(btVector3(half.x(), half.y(), h / 2));
    auto hull = std::make_unique<btConvexHullShape>();
    for (const Vec2& p : v) {
      hull->addPoint(btVector3(p.x(), p.y(), -h / 2), false);
      hull->addPoint(btVector3(p.x(), p.y(), h / 2), false);
    }
    hull->recalcLocalAabb();
    hull->setMargin(0.001);
    return hull;
  }

  int AddMovingBody(const MovingBodySpec& spec) {
    auto m = std::make_unique<MovingBody>(MovingBody{spec, -1, true, nullptr, nullptr, nullptr});
    m->present = !spec.appear_at_s && !spec.appear_within_m;
    const double half_height = spec.height_m / 2;
    if (spec.box) {
      m->shape = std::make_unique<btBoxShape>(btVector3(spec.radius_m, spec.radius_m, half_height));
    } else {
      m->shape = std::make_unique<btCylinderShapeZ>(btVector3(spec.radius_m, spec.radius_m, half_height));
    }
    m->motion_state = std::make_unique<btDefaultMotionState>(MovingTransform(*m));
    btRigidBody::btRigidBodyConstructionInfo info(0.0, m->motion_state.get(), m->shape.get());
    info.m_friction = 0.0;
    m->body = std::make_unique<btRigidBody>(info);
    // A body that never moves is a static object to Bullet (no kinematic state to save, no
    // bounding box to update each step); the others are kinematic, driven by their motion.
    if (!spec.motion.still()) {
      m->body->setCollisionFlags(m->body->getCollisionFlags() |
                                 btCollisionObject::CF_KINEMATIC_OBJECT);
      m->body->setActivationState(DISABLE_DEACTIVATION);
    }
    if (m->present) world.addRigidBody(m->body.get());
    moving.push_back(std::move(m));
    UpdateClearance();
    return static_cast<int>(moving.size()) - 1;
  }

  static btTransform MovingTransform(const MovingBody& m) {
    btTransform t;
    t.setIdentity();
    const Vec2 p = m.spec.motion.position_m();
    t.setOrigin(btVector3(p.x(), p.y(), m.spec.height_m / 2));
    return t;
  }

  void SetCrowd(std::unique_ptr<crowd::Crowd> new_crowd, bool visible, double height_m) {
    NAVBED_CHECK(!crowd && steps == 0);
    crowd = std::move(new_crowd);
    robot_visible = visible;
    for (std::size_t k = 0; k < crowd->agents().size(); ++k) {
      const crowd::Disc& disc = crowd->agents()[k].disc;
      AddMovingBody(MovingBodySpec{
          false, disc.radius_m, height_m, AgentMotion(disc.p_m, disc.v_mps), {}, {}});
      moving.back()->agent = static_cast<int>(k);
    }
  }

  /// The crowd's step, then its agents' motions.
  void StepCrowd() {
    std::optional<crowd::Disc> robot;
    if (robot_visible) {
      const btVector3 v = robot_body->getLinearVelocity();
      robot = crowd::Disc{Pose().p_m, Vec2(v.x(), v.y()), robot_spec.radius_m};
    }
    crowd->Step(dt_s, robot);
    for (const auto& m : moving) {
      if (m->agent < 0) continue;
      const crowd::Disc& disc = crowd->agents()[static_cast<std::size_t>(m->agent)].disc;
      movers_reach_m = std::max(movers_reach_m, (disc.p_m - m->spec.motion.position_m()).norm());
      m->spec.motion = AgentMotion(disc.p_m, disc.v_mps);
    }
  }

  void Step() {
    ++steps;
    const double now = steps * dt_s;
    const Vec2 robot_at = Pose().p_m;
    movers_reach_m = 0.0;
    if (crowd) StepCrowd();
    for (const auto& m : moving) {
      if (!m->present) {
        const bool time_up = m->spec.appear_at_s && now >= *m->spec.appear_at_s;
        const bool near = m->spec.appear_within_m &&
                          (robot_at - m->spec.motion.position_m()).norm() <= *m->spec.appear_within_m;
        if (!time_up && !near) continue;
        m->present = true;
        world.addRigidBody(m->body.get());
        movers_reach_m = std::numeric_limits<double>::infinity();  // not in the last clearance
      }
      if (m->spec.motion.still()) continue;
      // Kinematic bodies: Bullet reads the motion state.
      const Vec2 before = m->spec.motion.position_m();
      m->spec.motion.Advance(dt_s, MotionContext{&grid, m->spec.radius_m});
      movers_reach_m = std::max(movers_reach_m, (m->spec.motion.position_m() - before).norm());
      m->motion_state->setWorldTransform(MovingTransform(*m));
    }
    motors.Step(now, dt_s);
    const Twist2 turning = TwistFromWheels(robot_spec.geometry, motors.left_radps(), motors.right_radps());
    // Encoders and dead reckoning (midpoint heading over the step) see the wheels turn.
    left_angle_rad += motors.left_radps() * dt_s;
    right_angle_rad += motors.right_radps() * dt_s;
    const double mid_yaw = odometry.yaw_rad + 0.5 * turning.w_radps * dt_s;
    odometry.p_m += turning.v_mps * dt_s * Vec2(std::cos(mid_yaw), std::sin(mid_yaw));
    odometry.yaw_rad += turning.w_radps * dt_s;
    // The ground sees them slip.
    Twist2 twist = turning;
    if (robot_spec.wheel_slip > 0.0) {
      const double left = motors.left_radps() * (1.0 - robot_spec.wheel_slip * robot_spec.slip_rng.Uniform01());
      const double right = motors.right_radps() * (1.0 - robot_spec.wheel_slip * robot_spec.slip_rng.Uniform01());
      twist = TwistFromWheels(robot_spec.geometry, left, right);
    }
    commanded_velocity = btVector3(twist.v_mps * CosYaw(), twist.v_mps * SinYaw(), 0);
    robot_body->setLinearVelocity(commanded_velocity);
    robot_body->setAngularVelocity(btVector3(0, 0, twist.w_radps));
    if (config.skip_contact_free_steps && NoContactCanBegin(twist)) {
      StepWithoutContacts();
      ++contact_free_steps;
    } else {
      world.stepSimulation(static_cast<btScalar>(dt_s), 0, static_cast<btScalar>(dt_s));
    }
    TransformChanged();
    MonitorContacts(now);
    UpdateClearance();
  }

  /// Whether no contact can begin in this step, so that Bullet's collision detection would
  /// find nothing: the robot's clearance after the last step exceeds what it and the moving
  /// bodies travel in this one (the robot's twist over dt, its rim turning at w; the bodies'
  /// displacements) by kContactSkinM, far beyond Bullet's contact distances (its breaking
  /// threshold, 2 % of a shape's bounding radius: 5 mm for the paper's robot).
  bool NoContactCanBegin(const Twist2& twist) const {
    const double robot_reach_m =
        (std::abs(twist.v_mps) + std::abs(twist.w_radps) * robot_spec.radius_m) * dt_s;
    return ClearanceAbove(robot_reach_m + movers_reach_m + kContactSkinM);
  }

  /// What btDiscreteDynamicsWorld::stepSimulation does to the bodies when it finds no
  /// contact, in the same operations, so that a run is the same to the bit with or without
  /// this path (tested: sim/world_test.cpp, episode/golden_hashes_test.cpp). The kinematic
  /// bodies save their state (their velocity for the next contact); the robot goes through
  /// the solver with nothing to solve (its velocities plus zero impulses, the angular one
  /// plus Bullet's implicit gyroscopic impulse) and is integrated over the step. Gravity,
  /// damping and forces are zero here, so their terms add nothing.
  void StepWithoutContacts() {
    const btScalar dt = static_cast<btScalar>(dt_s);
    for (const auto& m : moving) {
      if (m->present && m->body->isKinematicObject()) m->body->saveKinematicState(dt);
    }
    btRigidBody& robot = *robot_body;
    const btVector3 zero(0, 0, 0);
    const btVector3 gyroscopic = robot.computeGyroscopicImpulseImplicit_Body(dt);
    robot.setLinearVelocity((robot.getLinearVelocity() + zero) + zero);
    robot.setAngularVelocity((robot.getAngularVelocity() + zero) + (zero + gyroscopic));
    btTransform next;
    robot.predictIntegratedTransform(dt, next);
    robot.proceedToTransform(next);
  }

  /// The robot's yaw from its Bullet transform, computed once per transform (Bullet's
  /// quaternion-to-Euler is a float atan2 and asin; every query between two steps reads it).
  double Yaw() const {
    if (!yaw_valid) {
      const btTransform& t = robot_body->getWorldTransform();
      btScalar roll, pitch, yaw;
      t.getRotation().getEulerZYX(yaw, pitch, roll);
      cached_yaw = yaw;
      cached_cos_yaw = std::cos(cached_yaw);
      cached_sin_yaw = std::sin(cached_yaw);
      yaw_valid = true;
    }
    return cached_yaw;
  }
  double CosYaw() const {
    Yaw();
    return cached_cos_yaw;
  }
  double SinYaw() const {
    Yaw();
    return cached_sin_yaw;
  }
  /// After anything that moves the robot's body.
  void TransformChanged() { yaw_valid = false; }
  mutable double cached_yaw = 0.0, cached_cos_yaw = 1.0, cached_sin_yaw = 0.0;
  mutable bool yaw_valid = false;

  void MonitorContacts(double now) {
    std::set<const btCollisionObject*> touching_now;
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const bool robot_is_a = manifold->getBody0() == robot_body.get();
      if (!robot_is_a && manifold->getBody1() != robot_body.get()) continue;
      const btCollisionObject* other = robot_is_a ? manifold->getBody1() : manifold->getBody0();
      const btManifoldPoint* deepest = nullptr;
      for (int p = 0; p < manifold->getNumContacts(); ++p) {
        const btManifoldPoint& point = manifold->getContactPoint(p);
        if (!deepest || point.getDistance() < deepest->getDistance()) deepest = &point;
      }
      if (deepest == nullptr) continue;
      const bool was_touching = touching.count(other) != 0;
      if (deepest->getDistance() > (was_touching ? kReleaseDistanceM : btScalar(0))) continue;
      touching_now.insert(other);
      if (was_touching) continue;  // a contact that began earlier
      CollisionEvent event;
      event.time_s = now;
      event.static_obstacle = other == mesh_body.get();
      for (std::size_t k = 0; k < moving.size(); ++k) {
        if (moving[k]->body.get() == other) event.other_index = static_cast<int>(k);
      }
      const btVector3 on_robot = robot_is_a ? deepest->getPositionWorldOnA() : deepest->getPositionWorldOnB();
      event.point_m = Vec2(on_robot.x(), on_robot.y());
      event.penetration_m = -deepest->getDistance();
      // The normal points from B to A; turn it to point from the robot into the other body.
      btVector3 into_other = deepest->m_normalWorldOnB * (robot_is_a ? -1 : 1);
      into_other.setZ(0);
      event.approach_speed_mps =
          into_other.length2() > 0 ? commanded_velocity.dot(into_other.normalized()) : 0.0;
      event.robot_at_fault = event.approach_speed_mps > 1e-6;
      collisions.push_back(event);
    }
    touching.swap(touching_now);
  }

  /// After a step (or a pose set): the moving bodies' part of the clearance, exact, and the
  /// static part exact where it is cheap (a disc far from everything: the field's bound) or as
  /// a lower bound from the last exact one (StaticBound), made exact when asked.
  void UpdateClearance() {
    const Pose2 pose = Pose();
    clearance_exact = true;
    const std::optional<Cell> cell = grid.CellContaining(pose.p_m);
    if (!cell) {  // outside the map: inside the closed border's walls
      clearance_m = -robot_spec.radius_m;
      return;
    }
    movers_nearest_m = MoversNearest(pose);
    if (const std::optional<double> cheap = CheapStaticNearest(pose, *cell)) {
      clearance_m = ClearanceFrom(*cheap);
      return;
    }
    clearance_exact = false;
    if (!last_static.valid) {
      ExactClearance();
      return;
    }
    clearance_m = ClearanceFrom(StaticBound(pose));
  }
  /// The clearance from the static world's part (from the robot's centre) and this step's movers.
  double ClearanceFrom(double static_nearest_m) const {
    return std::min(static_nearest_m, movers_nearest_m) - robot_spec.radius_m;
  }

  /// The clearance after the last step, exact: as UpdateClearance would have made it with the
  /// static part searched now (the same pose, field and moving bodies: the same value).
  double ExactClearance() const {
    if (clearance_exact) return clearance_m;
    const Pose2 pose = Pose();  // on the map: off it the clearance is exact
    last_static = StaticNearest{true, pose, StaticSearch(pose, *grid.CellContaining(pose.p_m))};
    clearance_m = ClearanceFrom(last_static.nearest_m);
    clearance_exact = true;
    return clearance_m;
  }
  /// Whether the clearance after the last step exceeds `threshold_m`, its search made only when
  /// the bound does not tell.
  bool ClearanceAbove(double threshold_m) const {
    return clearance_m > threshold_m || (!clearance_exact && ExactClearance() > threshold_m);
  }

  /// The static part where CheapStaticNearest has none: near obstacles (where it matters) a
  /// disc's exact distance to the nearest blocked square from its centre, searched no farther
  /// than the distance field's value at `cell` (the pose's) plus a cell; a footprint's outline
  /// bound (FootprintStaticClearance) plus the robot's radius.
  double StaticSearch(const Pose2& pose, const Cell& cell) const {
    if (footprint) return FootprintStaticClearance(pose) + robot_spec.radius_m;
    return map::PointClearance(grid, *field, pose.p_m, field->Distance(cell) + grid.resolution_m());
  }
  /// A disc far from everything: the field's value at `cell` (the pose's) less the offset from
  /// its centre, a lower bound within one cell diagonal of the truth, at no search cost; else
  /// nullopt (a footprint: always).
  std::optional<double> CheapStaticNearest(const Pose2& pose, const Cell& cell) const {
    if (footprint) return std::nullopt;
    const double bound = field->Distance(cell) - (pose.p_m - grid.CellCenter(cell)).norm();
    if (bound > robot_spec.radius_m + kExactClearanceMarginM) return bound;
    return std::nullopt;
  }
  /// A lower bound of StaticSearch at `pose` from the last search. The true distance falls by at
  /// most how far the robot's outline moved since (a disc: its centre's travel; a footprint:
  /// that plus its farthest vertex's turn). A disc's search gives the true distance, and every
  /// earlier value was at most the truth; a footprint's outline bound is at least the truth less
  /// a cell diagonal (the field's lookup) and half of kFootprintMinSegmentM, or at least the
  /// search margin, and was at most the truth. 1e-9 m covers the roundings of the values
  /// compared.
  double StaticBound(const Pose2& pose) const {
    constexpr double kRoundingM = 1e-9;
    const double moved = (pose.p_m - last_static.at.p_m).norm();
    const double bound = last_static.nearest_m - moved - kRoundingM;
    if (!footprint) return bound;
    const double turned = std::abs(AngleDifference(pose.yaw_rad, last_static.at.yaw_rad)) *
                          footprint->circumscribed_m();
    const double short_m = std::sqrt(2.0) * grid.resolution_m() + 0.5 * kFootprintMinSegmentM;
    return std::min(bound - turned - short_m,
                    kExactClearanceMarginM + robot_spec.radius_m - kRoundingM);
  }

  /// The nearest moving body's surface from the robot's centre (+inf without one present).
  double MoversNearest(const Pose2& pose) const {
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& m : moving) {
      if (!m->present) continue;
      const Vec2 from_body = pose.p_m - m->spec.motion.position_m();
      // A body farther along either axis than the nearest so far cannot be the nearest (the
      // root below is at least that far), so no root is taken; the slack, 1e-12 of the
      // magnitudes involved, is far beyond any rounding of the root.
      const double ax = std::abs(from_body.x()) - m->spec.radius_m;
      const double ay = std::abs(from_body.y()) - m->spec.radius_m;
      const double slack = 1e-12 * (std::abs(nearest) + std::abs(from_body.x()) +
                                    std::abs(from_body.y()) + m->spec.radius_m);
      if (std::max(ax, ay) > nearest + slack) continue;
      double gap;
      if (m->spec.box) {  // axis-aligned square box
        gap = std::hypot(std::max(ax, 0.0), std::max(ay, 0.0));
      } else {
        gap = from_body.norm() - m->spec.radius_m;
      }
      nearest = std::min(nearest, gap);
    }
    return nearest;
  }

  /// The footprint's outline against the static grid (map::FieldLowerBound), m.
  double FootprintStaticClearance(const Pose2& pose) const {
    const auto lookup = [&](const Vec2& p) { return map::FieldLowerBound(grid, *field, p, 0.0); };
    return footprint->SurfaceLowerBound(pose.p_m, std::cos(pose.yaw_rad), std::sin(pose.yaw_rad),
                                        0.0, lookup, kExactClearanceMarginM);
  }

  Pose2 Pose() const {
    const btVector3& p = robot_body->getWorldTransform().getOrigin();
    return Pose2{Vec2(p.x(), p.y()), Yaw()};
  }

  std::shared_ptr<const map::DistanceField> field = map::SharedDistanceField(grid);
  std::shared_ptr<const map::BlockGrid> blocks =
      map::SharedBlockGrid(grid);  ///< for the grid lidar
  /// The beams of the lidar config asked for last (made again when another is asked for).
  std::optional<BeamPattern> beams;
  const BeamPattern& BeamsFor(const LidarConfig& lidar) {
    if (!beams || !beams->Fits(lidar)) beams.emplace(lidar);
    return *beams;
  }
};

World::World(map::OccupancyGrid grid, const WorldConfig& config, const RobotSpec& robot)
    : impl_(std::make_unique<Impl>(std::move(grid), config, robot)) {
  NAVBED_CHECK(config.physics_hz > 0 && config.obstacle_height_m > 0 && robot.radius_m > 0 &&
                   robot.height_m > 0,
               config.physics_hz, config.obstacle_height_m, robot.radius_m, robot.height_m);
}

World::~World() = default;

void World::CommandWheels(double left_radps, double right_radps) {
  impl_->motors.Command(time_s(), left_radps, right_radps);
}
void World::Step() { impl_->Step(); }
double World::time_s() const { return impl_->steps * impl_->dt_s; }
std::int64_t World::steps() const { return impl_->steps; }
Pose2 World::robot_pose() const { return impl_->Pose(); }
void World::SetRobotPose(const Pose2& pose) {
  btTransform transform = impl_->robot_body->getWorldTransform();
  transform.setOrigin(btVector3(static_cast<btScalar>(pose.p_m.x()), static_cast<btScalar>(pose.p_m.y()),
                                transform.getOrigin().z()));
  transform.setRotation(btQuaternion(btVector3(0, 0, 1), static_cast<btScalar>(pose.yaw_rad)));
  impl_->robot_body->setWorldTransform(transform);
  impl_->TransformChanged();
  impl_->UpdateClearance();  // the next step's contact-free test reads it
}
Twist2 World::robot_twist() const {
  const btVector3 v = impl_->robot_body->getLinearVelocity();
  return Twist2{v.x() * impl_->CosYaw() + v.y() * impl_->SinYaw(),
                impl_->robot_body->getAngularVelocity().z()};
}
const WheelMotors& World::motors() const { return impl_->motors; }
std::pair<double, double> World::wheel_angles_rad() const {
  return {impl_->left_angle_rad, impl_->right_angle_rad};
}
Pose2 World::odometry_pose() const { return impl_->odometry; }
const std::vector<CollisionEvent>& World::collisions() const { return impl_->collisions; }

void World::SetCrowd(std::unique_ptr<crowd::Crowd> crowd, bool robot_visible, double height_m) {
  impl_->SetCrowd(std::move(crowd), robot_visible, height_m);
}

const crowd::Crowd* World::crowd() const { return impl_->crowd.get(); }

int World::AddMovingBody(const MovingBodySpec& spec) {
  NAVBED_CHECK(impl_->steps == 0 && spec.radius_m > 0 && spec.height_m > 0, impl_->steps,
               spec.radius_m, spec.height_m);
  return impl_->AddMovingBody(spec);
}

std::vector<MovingBodyState> World::moving_bodies() const {
  std::vector<MovingBodyState> states;
  for (const auto& m : impl_->moving) {
    states.push_back(MovingBodyState{m->present, m->spec.motion.position_m(),
                                     m->spec.motion.velocity_mps(), m->spec.radius_m, m->spec.box,
                                     m->agent});
  }
  return states;
}
double World::robot_clearance_m() const { return impl_->ExactClearance(); }
double World::robot_clearance_lower_bound_m() const { return impl_->clearance_m; }
std::int64_t World::contact_free_steps() const { return impl_->contact_free_steps; }
std::size_t World::static_rectangles() const { return impl_->rectangles.size(); }
const map::OccupancyGrid& World::grid() const { return impl_->grid; }

WorldSnapshot World::Snapshot() const {
  return WorldSnapshot{time_s(),
                       robot_pose(),
                       robot_twist(),
                       impl_->robot_spec.radius_m,
                       moving_bodies(),
                       &impl_->rectangles,
                       impl_->grid.resolution_m(),
                       impl_->grid.origin_m(),
                       impl_->last_scan,
                       impl_->readings};
}

void World::RecordReading(const SensorReading& reading) {
  for (SensorReading& last : impl_->readings) {
    if (last.sensor == reading.sensor) {
      last = reading;
      return;
    }
  }
  impl_->readings.push_back(reading);
}

LidarScan World::ScanGrid(const LidarConfig& config, Rng& rng) {
  std::vector<CircleShape> circles;
  std::vector<BoxShape> boxes;
  for (const MovingBodyState& body : moving_bodies()) {
    if (!body.present) continue;
    if (body.box) {
      boxes.push_back(BoxShape{body.position_m, Vec2(body.radius_m, body.radius_m), 0.0});
    } else {
      circles.push_back(CircleShape{body.position_m, body.radius_m});
    }
  }
  // Every beam's walk starts at the origin's clearance on the static grid (a lower bound).
  const Pose2 pose = robot_pose();
  const double clear_m = map::FieldLowerBound(impl_->grid, *impl_->field, pose.p_m, 0.0);
  impl_->last_scan = sim::ScanGrid(config, impl_->BeamsFor(config), impl_->grid, pose, time_s(),
                                   circles, boxes, rng, impl_->blocks.get(), clear_m);
  return *impl_->last_scan;
}

LidarScan World::ScanBullet(const LidarConfig& config, Rng& rng, double lidar_height_m) {
  LidarScan scan;
  scan.time_s = time_s();
  scan.pose = robot_pose();
  scan.max_range_m = config.max_range_m;
  const BeamPattern& beams = impl_->BeamsFor(config);
  scan.angles_rad = beams.angles_rad;
  std::vector<const btCollisionObject*> targets{impl_->mesh_body.get()};
  for (const auto& m : impl_->moving) {
    if (m->present) targets.push_back(m->body.get());
  }
  const btVector3 from(scan.pose.p_m.x(), scan.pose.p_m.y(), lidar_height_m);
  btTransform from_transform, to_transform;
  from_transform.setIdentity();
  from_transform.setOrigin(from);
  to_transform.setIdentity();
  const double cos_yaw = std::cos(scan.pose.yaw_rad), sin_yaw = std::sin(scan.pose.yaw_rad);
  for (const Vec2& unit : beams.units) {
    const Vec2 direction = Rotated(unit, cos_yaw, sin_yaw);
    const btVector3 to = from + btVector3(direction.x(), direction.y(), 0) * config.max_range_m;
    to_transform.setOrigin(to);
    double range = config.max_range_m;
    for (const btCollisionObject* target : targets) {
      btCollisionWorld::ClosestRayResultCallback hit(from, to);
      btCollisionWorld::rayTestSingle(from_transform, to_transform,
                                      const_cast<btCollisionObject*>(target),
                                      target->getCollisionShape(), target->getWorldTransform(), hit);
      if (hit.hasHit()) range = std::min(range, static_cast<double>(hit.m_closestHitFraction) * config.max_range_m);
    }
    scan.ranges_m.push_back(range);
  }
  ApplySensorModel(config, scan.angles_rad, scan.ranges_m, rng);
  impl_->last_scan = scan;
  return scan;
}

std::uint64_t World::StateHash() const {
  const btTransform& t = impl_->robot_body->getWorldTransform();
  const btVector3 v = impl_->robot_body->getLinearVelocity();
  const btVector3 w = impl_->robot_body->getAngularVelocity();
  const btQuaternion q = t.getRotation();
  const btScalar values[] = {t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z(),
                             q.x(), q.y(), q.z(), q.w(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z()};
  std::uint64_t hash = Fnv1a(kFnv1aOffset, values, sizeof values);
  for (const auto& m : impl_->moving) {
    const Vec2 p = m->spec.motion.position_m();
    hash = Fnv1a(hash, p.data(), 2 * sizeof(double));
    hash = Fnv1a(hash, &m->present, sizeof m->present);
  }
  return hash;
}

}  // namespace navbed::sim
