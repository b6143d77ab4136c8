// The pedestrian models' invariants: the linear program against a brute force, ORCA's
// half-planes against the geometry of the velocity obstacle, collision-free swaps on a circle,
// walls never entered, determinism.

#include "crowd/crowd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>

#include "crowd/linear_program.hpp"
#include "crowd/orca.hpp"
#include "crowd/social_force.hpp"
#include "crowd/spawn.hpp"
#include "map/occupancy_grid.hpp"

namespace navbed::crowd {
namespace {

constexpr double kPi = 3.14159265358979323846;

HalfPlane PlaneThrough(const Vec2& point, double angle) {
  return HalfPlane{point, Vec2(std::cos(angle), std::sin(angle))};
}

TEST(LinearProgram, FeasibleOptimumSatisfiesEveryPlaneAndIsNearestByBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    // Planes that all contain `inside` (so the program is feasible), in random directions.
    const Vec2 inside(0.5 * u(rng), 0.5 * u(rng));
    std::vector<HalfPlane> planes;
    for (int k = 0; k < 6; ++k) {
      const double angle = kPi * u(rng);
      HalfPlane plane = PlaneThrough(Vec2::Zero(), angle);
      // Shift the line so that `inside` lies 0 to 0.3 inside it.
      const Vec2 left(-plane.direction.y(), plane.direction.x());
      plane.point = inside - (0.3 * (u(rng) + 1.0) / 2.0) * left;
      planes.push_back(plane);
    }
    const Vec2 preferred(2.0 * u(rng), 2.0 * u(rng));
    const Vec2 v = SolveVelocity(planes, 0, 1.0, preferred);
    for (const HalfPlane& plane : planes) EXPECT_LE(Violation(plane, v), 1e-9);
    EXPECT_LE(v.norm(), 1.0 + 1e-9);
    // No feasible point of a 2 mm grid over the speed disc is nearer the preferred velocity.
    double best = std::numeric_limits<double>::infinity();
    for (double x = -1.0; x <= 1.0; x += 0.002) {
      for (double y = -1.0; y <= 1.0; y += 0.002) {
        const Vec2 c(x, y);
        if (c.norm() > 1.0) continue;
        bool ok = true;
        for (const HalfPlane& plane : planes) ok = ok && Violation(plane, c) <= 0.0;
        if (ok) best = std::min(best, (c - preferred).norm());
      }
    }
    EXPECT_LE((v - preferred).norm(), best + 1e-9) << "trial " << trial;
  }
}

TEST(LinearProgram, InfeasibleKeepsHardPlanesAndMinimisesTheLargestViolation) {
  // A hard wall (v.x <= 0.2) and two soft planes that contradict each other: v.y >= 0.5 and
  // v.y <= -0.5. The least largest violation is 0.5 each, at v.y = 0.
  const std::vector<HalfPlane> planes{
      {Vec2(0.2, 0.0), Vec2(0.0, 1.0)},    // left of +y through x = 0.2: x <= 0.2
      {Vec2(0.0, 0.5), Vec2(1.0, 0.0)},    // y >= 0.5
      {Vec2(0.0, -0.5), Vec2(-1.0, 0.0)},  // y <= -0.5
  };
  const Vec2 v = SolveVelocity(planes, 1, 1.0, Vec2(1.0, 0.0));
  EXPECT_LE(Violation(planes[0], v), 1e-9);
  EXPECT_NEAR(std::max(Violation(planes[1], v), Violation(planes[2], v)), 0.5, 1e-9);
}

/// The closest approach of two discs over [0, tau] when a moves at relative velocity `rel`.
double ClosestApproach(const Vec2& p, const Vec2& rel, double tau) {
  const double t = std::clamp(p.dot(rel) / std::max(rel.squaredNorm(), 1e-300), 0.0, tau);
  return (p - rel * t).norm();
}

TEST(Orca, EachAgentTakesHalfAndTheFullChangeGrazesTheTruncatedObstacle) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double tau = 5.0;
  int grazing_checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Disc a{Vec2(4.0 * u(rng), 4.0 * u(rng)), Vec2(u(rng), u(rng)), 0.3};
    const Disc b{Vec2(4.0 * u(rng), 4.0 * u(rng)), Vec2(u(rng), u(rng)), 0.25};
    if ((a.p_m - b.p_m).norm() <= 0.6) continue;
    const HalfPlane pa = OrcaPlane(a, b, tau, 0.01, 0.5);
    const HalfPlane pb = OrcaPlane(b, a, tau, 0.01, 0.5);
    const Vec2 ua = pa.point - a.v_mps, ub = pb.point - b.v_mps;
    // Reciprocity: b's change is the opposite of a's, each half of the pair's.
    EXPECT_LT((ua + ub).norm(), 1e-9) << trial;
    // a's full change u = 2 ua puts the relative velocity on the boundary of the velocity
    // obstacle: followed for up to tau it grazes the grown disc (closest approach = r).
    const Vec2 p = b.p_m - a.p_m;
    const Vec2 rel = a.v_mps - b.v_mps + 2.0 * ua;
    EXPECT_NEAR(ClosestApproach(p, rel, tau), a.radius_m + b.radius_m, 1e-6) << trial;
    ++grazing_checked;
    // Both taking their half-planes' boundary velocities leaves the pair collision-free.
    const Vec2 both = pa.point - pb.point;
    EXPECT_GE(ClosestApproach(p, both, tau), a.radius_m + b.radius_m - 1e-6) << trial;
  }
  EXPECT_GT(grazing_checked, 300);
}

double MinPairDistance(const std::vector<AgentState>& agents) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < agents.size(); ++i) {
    for (std::size_t j = i + 1; j < agents.size(); ++j) {
      d = std::min(d, (agents[i].disc.p_m - agents[j].disc.p_m).norm() - agents[i].disc.radius_m -
                          agents[j].disc.radius_m);
    }
  }
  return d;
}

/// n agents on a circle, each walking to the opposite point, displaced by up to 0.25 m along
/// each axis (CrowdNav displaces by up to half the preferred speed's worth). A perfectly even
/// circle is a symmetric deadlock for ORCA, as for RVO2: the agents close into a ring in the
/// middle where each one's half-planes leave it only the velocity it has (8 and 10 agents do
/// so here without the displacement, and with 0.1 of the spacing in angle alone).
std::vector<AgentSpec> CircleSwap(int n, double radius_m) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(n));
  std::uniform_real_distribution<double> jitter(-0.25, 0.25);
  std::vector<AgentSpec> agents;
  for (int k = 0; k < n; ++k) {
    const double angle = 2.0 * kPi * k / n;
    const Vec2 at =
        radius_m * Vec2(std::cos(angle), std::sin(angle)) + Vec2(jitter(rng), jitter(rng));
    AgentSpec spec;
    spec.route_m = {at, -at};
    agents.push_back(spec);
  }
  return agents;
}

class OrcaCircle : public ::testing::TestWithParam<int> {};

TEST_P(OrcaCircle, AgentsSwapPlacesWithoutOverlapping) {
  const int n = GetParam();
  const double radius = std::max(4.0, 1.2 * n / (2 * kPi));  // 1.2 m of circle per agent
  Crowd crowd(CircleSwap(n, radius), std::make_unique<OrcaModel>(),
              std::make_shared<StaticObstacles>());
  const double dt = 1.0 / 240.0;
  double closest = std::numeric_limits<double>::infinity();
  int steps = 0;
  const int limit = static_cast<int>(120.0 / dt);
  auto all_arrived = [&] {
    return std::all_of(crowd.agents().begin(), crowd.agents().end(),
                       [](const AgentState& a) { return a.arrived; });
  };
  while (!all_arrived() && steps < limit) {
    crowd.Step(dt, std::nullopt);
    closest = std::min(closest, MinPairDistance(crowd.agents()));
    ++steps;
  }
  EXPECT_TRUE(all_arrived()) << "after " << steps * dt << " s";
  EXPECT_GE(closest, -1e-6) << n << " agents";
}

INSTANTIATE_TEST_SUITE_P(Counts, OrcaCircle, ::testing::Values(2, 5, 10, 20, 50));

map::OccupancyGrid Corridor() {
  // 12 m x 3 m, walls along the top and bottom rows (0.1 m cells): a 2.8 m corridor.
  map::OccupancyGrid grid(120, 30, 0.1, Vec2::Zero());
  for (int i = 0; i < 120; ++i) {
    grid.SetBlocked(Cell{i, 0}, true);
    grid.SetBlocked(Cell{i, 29}, true);
  }
  return grid;
}

template <typename Model>
double WalkIntoWalls(const map::OccupancyGrid& grid, bool* reached) {
  auto obstacles = std::make_shared<StaticObstacles>(grid);
  // Routes that cut across the corridor at steep angles, into the walls and along them.
  std::vector<AgentSpec> agents(3);
  // Waypoints in the walls (their cells' centre lines), reached within 1.2 m: the agent heads
  // straight into the wall until its surface is 0.85 m from it (the social force's walls hold
  // an agent 0.68 m from both walls of this corridor).
  agents[0].route_m = {Vec2(1.0, 1.5), Vec2(3.0, 0.05), Vec2(5.0, 2.95), Vec2(11.0, 1.5)};
  agents[1].route_m = {Vec2(11.0, 1.0), Vec2(8.0, 2.95), Vec2(1.0, 1.0)};
  agents[2].route_m = {Vec2(6.0, 2.0), Vec2(6.0, 0.05), Vec2(6.0, 2.95)};
  for (AgentSpec& a : agents) {
    a.preferred_speed_mps = 1.3;
    a.arrival_m = 1.2;
  }
  Crowd crowd(agents, std::make_unique<Model>(), obstacles);
  double closest = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 240 * 40; ++step) {
    crowd.Step(1.0 / 240.0, std::nullopt);
    for (const AgentState& a : crowd.agents())
      closest = std::min(closest, obstacles->Distance(a.disc.p_m, 1.0) - a.disc.radius_m);
  }
  *reached = crowd.agents()[0].arrived;
  return closest;
}

TEST(Walls, OrcaAgentsNeverEnterAWall) {
  bool reached = false;
  EXPECT_GE(WalkIntoWalls<OrcaModel>(Corridor(), &reached), -1e-9);
  EXPECT_TRUE(reached);
}

TEST(Walls, SocialForceAgentsNeverEnterAWall) {
  bool reached = false;
  EXPECT_GE(WalkIntoWalls<SocialForceModel>(Corridor(), &reached), -1e-9);
  EXPECT_TRUE(reached);
}

/// Agent 0's next velocity, 1 mm from a wall and rushing into it at 1.3 m/s.
template <typename Model>
double GapAfterOneStepIntoAWall() {
  const StaticObstacles obstacles(Corridor());  // the bottom wall's surface at y = 0.1
  const double dt = 1.0 / 240.0;
  std::vector<AgentView> agents(1);
  agents[0].disc = Disc{Vec2(5.0, 0.401), Vec2(0.3, -1.3), 0.3};
  agents[0].preferred_mps = Vec2(0.0, -1.3);
  agents[0].preferred_speed_mps = agents[0].max_speed_mps = 1.3;
  Model model;
  const Vec2 v = model.Velocity(0, CrowdView{&agents, std::nullopt, &obstacles}, dt);
  return obstacles.Distance(agents[0].disc.p_m + dt * v, 1.0) - 0.3;
}

TEST(Walls, NoModelStepsIntoAWallHoweverHardItIsPushed) {
  EXPECT_GE(GapAfterOneStepIntoAWall<OrcaModel>(), -1e-12);
  EXPECT_GE(GapAfterOneStepIntoAWall<SocialForceModel>(), -1e-12);
}

TEST(Walls, StaticObstaclesDistanceEqualsTheBruteForceOverCells) {
  map::OccupancyGrid grid(30, 20, 0.1, Vec2(-1.0, 2.0));
  std::mt19937_64 rng(3);
  for (int k = 0; k < 60; ++k)
    grid.SetBlocked(Cell{static_cast<int>(rng() % 30), static_cast<int>(rng() % 20)}, true);
  const StaticObstacles obstacles(grid);
  std::uniform_real_distribution<double> x(-1.5, 2.5), y(1.5, 4.5);
  for (int trial = 0; trial < 500; ++trial) {
    const Vec2 p(x(rng), y(rng));
    // Brute force: every blocked cell's square and the border's outside.
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 20; ++j) {
      for (int i = 0; i < 30; ++i) {
        if (!grid.IsBlocked(Cell{i, j})) continue;
        const Vec2 lo = grid.origin_m() + 0.1 * Vec2(i, j), hi = lo + Vec2(0.1, 0.1);
        best = std::min(best, (p.cwiseMax(lo).cwiseMin(hi) - p).norm());
      }
    }
    const Vec2 lo = grid.origin_m(), hi = lo + Vec2(3.0, 2.0);
    const bool outside = (p.array() < lo.array()).any() || (p.array() > hi.array()).any();
    const double border =
        outside ? 0.0 : std::min({p.x() - lo.x(), hi.x() - p.x(), p.y() - lo.y(), hi.y() - p.y()});
    best = std::min(best, border);
    EXPECT_NEAR(obstacles.Distance(p, 10.0), std::min(best, 10.0), 1e-12) << trial;
  }
}

TEST(SocialForce, TwoAgentsHeadOnPassEachOther) {
  std::vector<AgentSpec> agents(2);
  agents[0].route_m = {Vec2(0.0, 0.0), Vec2(10.0, 0.0)};
  agents[1].route_m = {Vec2(10.0, 0.05), Vec2(0.0, 0.05)};
  Crowd crowd(agents, std::make_unique<SocialForceModel>(), std::make_shared<StaticObstacles>());
  double closest = std::numeric_limits<double>::infinity();
  for (int step = 0; step < 240 * 30; ++step) {
    crowd.Step(1.0 / 240.0, std::nullopt);
    closest = std::min(closest, MinPairDistance(crowd.agents()));
  }
  EXPECT_TRUE(crowd.agents()[0].arrived && crowd.agents()[1].arrived);
  EXPECT_GT(closest, 0.0);  // they passed, not through each other
}

TEST(Crowd, SameInputsGiveTheSameStatesBitForBit) {
  auto run = [] {
    Crowd crowd(CircleSwap(12, 4.0), std::make_unique<OrcaModel>(),
                std::make_shared<StaticObstacles>());
    for (int step = 0; step < 2400; ++step)
      crowd.Step(1.0 / 240.0, Disc{Vec2(0.1, 0.2), Vec2(0.3, 0.0), 0.3});
    std::vector<double> out;
    for (const AgentState& a : crowd.agents()) {
      out.insert(out.end(), {a.disc.p_m.x(), a.disc.p_m.y(), a.disc.v_mps.x(), a.disc.v_mps.y()});
    }
    return out;
  };
  EXPECT_EQ(run(), run());
}

TEST(Spawn, CircleCrossingAgentsStartOnTheCircleWalkThroughItsCentreAndKeepClear) {
  const SpawnClearance clear{Vec2(1.0, -3.0), Vec2(1.0, 5.0), 0.3, 0.2};
  const Vec2 centre(1.0, 1.0);
  std::vector<AgentSpec> placed;
  AgentSpec prototype;
  for (int k = 0; k < 8; ++k) {
    Rng rng = Rng::ForStream(5, "crowd/" + std::to_string(k));
    const std::optional<AgentSpec> agent =
        CircleCrossingAgent(prototype, centre, 4.0, 1.0, placed, clear, rng);
    ASSERT_TRUE(agent.has_value());
    const Vec2 start = agent->route_m.front(), goal = agent->route_m.back();
    // On the circle within the noise (up to 0.5 m along each axis), the goal opposite.
    EXPECT_LE(std::abs((start - centre).norm() - 4.0), std::sqrt(0.5) + 1e-12);
    EXPECT_LT((start + goal - 2.0 * centre).norm(), 1e-12);
    const double keep = 0.3 + 0.3 + 0.2;
    EXPECT_GE((start - clear.robot_start_m).norm(), keep);
    EXPECT_GE((goal - clear.robot_goal_m).norm(), keep);
    for (const AgentSpec& other : placed) {
      EXPECT_GE((start - other.route_m.front()).norm(), keep);
      EXPECT_GE((goal - other.route_m.back()).norm(), keep);
    }
    placed.push_back(*agent);
  }
}

TEST(Spawn, SquareCrossingAgentsCrossFromOneHalfToTheOther) {
  const SpawnClearance clear{Vec2(0.0, -6.0), Vec2(0.0, 6.0), 0.3, 0.2};
  std::vector<AgentSpec> placed;
  for (int k = 0; k < 10; ++k) {
    Rng rng = Rng::ForStream(9, "crowd/" + std::to_string(k));
    const std::optional<AgentSpec> agent =
        SquareCrossingAgent(AgentSpec{}, Vec2::Zero(), 10.0, placed, clear, rng);
    ASSERT_TRUE(agent.has_value());
    const Vec2 start = agent->route_m.front(), goal = agent->route_m.back();
    EXPECT_LE(start.x() * goal.x(), 0.0);  // opposite halves
    EXPECT_LE(start.cwiseAbs().maxCoeff(), 5.0);
    EXPECT_LE(goal.cwiseAbs().maxCoeff(), 5.0);
    placed.push_back(*agent);
  }
}

TEST(Spawn, FlowAgentsStartAndEndInTheirAreasThroughTheViaPointsAtSpeedsInRange) {
  const SpawnClearance clear{Vec2(0.0, 0.0), Vec2(20.0, 0.0), 0.3, 0.2};
  const FlowRule flow{Vec2(10, -1), Vec2(12, 1), Vec2(1, -1), Vec2(3, 1), {Vec2(6, 0)}, 0.4, 0.6};
  std::vector<AgentSpec> placed;
  double slowest = 1.0, fastest = 0.0;
  for (int k = 0; k < 6; ++k) {
    Rng rng = Rng::ForStream(3, "crowd/" + std::to_string(k));
    const std::optional<AgentSpec> agent = FlowAgent(AgentSpec{}, flow, placed, clear, rng);
    ASSERT_TRUE(agent.has_value());
    ASSERT_EQ(agent->route_m.size(), 3u);
    const Vec2 start = agent->route_m.front(), goal = agent->route_m.back();
    EXPECT_TRUE((start.array() >= flow.from_lo_m.array()).all() &&
                (start.array() <= flow.from_hi_m.array()).all());
    EXPECT_TRUE((goal.array() >= flow.to_lo_m.array()).all() &&
                (goal.array() <= flow.to_hi_m.array()).all());
    EXPECT_EQ(agent->route_m[1], Vec2(6, 0));
    slowest = std::min(slowest, agent->preferred_speed_mps);
    fastest = std::max(fastest, agent->preferred_speed_mps);
    for (const AgentSpec& other : placed) {
      EXPECT_GE((start - other.route_m.front()).norm(), 0.3 + 0.3 + 0.2);
      EXPECT_GE((goal - other.route_m.back()).norm(), 0.3 + 0.3 + 0.2);
    }
    placed.push_back(*agent);
  }
  EXPECT_GE(slowest, 0.4);
  EXPECT_LE(fastest, 0.6);
  EXPECT_LT(slowest, fastest);  // drawn, not fixed
}

TEST(Spawn, AFlowGroupWalksSideBySideOneSpeedOneRoute) {
  const SpawnClearance clear{Vec2(0.0, 0.0), Vec2(20.0, 0.0), 0.3, 0.2};
  const FlowRule flow{Vec2(10, -2), Vec2(12, 2), Vec2(1, -2), Vec2(3, 2), {}, 0.4, 0.6};
  Rng rng = Rng::ForStream(4, "crowd/0");
  const std::optional<std::vector<AgentSpec>> group =
      FlowGroup(AgentSpec{}, flow, 3, {}, clear, rng);
  ASSERT_TRUE(group.has_value());
  ASSERT_EQ(group->size(), 3u);
  const AgentSpec& a = (*group)[0];
  for (const AgentSpec& m : *group) {
    EXPECT_EQ(m.preferred_speed_mps, a.preferred_speed_mps);
    ASSERT_EQ(m.route_m.size(), 2u);
  }
  // Neighbours 2 r + discomfort apart, across the walking direction, at both ends.
  for (std::size_t k = 1; k < 3; ++k) {
    for (const std::size_t end : {std::size_t{0}, std::size_t{1}}) {
      const Vec2 step = (*group)[k].route_m[end] - (*group)[k - 1].route_m[end];
      EXPECT_NEAR(step.norm(), 0.8, 1e-9);
      const Vec2 walk = (*group)[1].route_m[1] - (*group)[1].route_m[0];
      if (end == 0) {
        EXPECT_NEAR(step.dot(walk), 0.0, 1e-9);
      }
    }
  }
  // The middle member walks the drawn route: inside the flow's rectangles.
  EXPECT_TRUE(((*group)[1].route_m[0].array() >= flow.from_lo_m.array()).all() &&
              ((*group)[1].route_m[0].array() <= flow.from_hi_m.array()).all());
  EXPECT_TRUE(((*group)[1].route_m[1].array() >= flow.to_lo_m.array()).all() &&
              ((*group)[1].route_m[1].array() <= flow.to_hi_m.array()).all());
}

TEST(Spawn, NoRoomIsReportedNotLoopedOn) {
  // A circle of 0.5 m has room for no agent of 0.3 m beside the robot's start at its centre.
  const SpawnClearance clear{Vec2::Zero(), Vec2::Zero(), 0.3, 0.2};
  Rng rng(1);
  EXPECT_FALSE(
      CircleCrossingAgent(AgentSpec{}, Vec2::Zero(), 0.5, 0.0, {}, clear, rng).has_value());
}

}  // namespace
}  // namespace navbed::crowd
