// The critic conformance suite: every critic in CriticTable() (one line in
// control/critic_registry.cpp adds one here too) gives finite costs, vetoes exactly where its
// VetoRule says, and normalises to [0, 1] with the best at 0, invariantly under scaling and
// shifting its costs (with the span scaled alike), over random rollouts.

#include <gtest/gtest.h>

#include <cmath>

#include "control/critic.hpp"
#include "control/dwa_planner.hpp"
#include "core/rng.hpp"

namespace navbed::control {
namespace {

/// A random rollout from `start`: a few poses along an arc, a clearance that is sometimes
/// contact (<= 0).
Rollout RandomRollout(Rng& rng, const Pose2& start) {
  Rollout r;
  r.command = Twist2{rng.Uniform(0.0, 1.0), rng.Uniform(-2.0, 2.0)};
  Pose2 p = start;
  const int steps = static_cast<int>(rng.Uniform(0.0, 30.0));
  for (int k = 0; k < steps; ++k) {
    p.yaw_rad += r.command.w_radps * 0.05;
    p.p_m += r.command.v_mps * 0.05 * Vec2(std::cos(p.yaw_rad), std::sin(p.yaw_rad));
    r.poses.push_back(p);
  }
  r.min_clearance_m = rng.Uniform01() < 0.2 ? -rng.Uniform(0.0, 0.1) * (rng.Uniform01() < 0.5)
                                            : rng.Uniform(0.0, 3.0);
  if (r.min_clearance_m <= 0.0) r.distance_to_collision_m = rng.Uniform(0.0, 1.0);
  return r;
}

CriticContext RandomContext(Rng& rng) {
  CriticContext c;
  c.pose = Pose2{Vec2(rng.Uniform(-5, 5), rng.Uniform(-5, 5)), rng.Uniform(-3, 3)};
  c.guide_point_m = c.pose.p_m + Vec2(rng.Uniform(-3, 3), rng.Uniform(-3, 3));
  const int n = static_cast<int>(rng.Uniform(0.0, 20.0));
  for (int k = 0; k < n; ++k)
    c.path_m.push_back(c.pose.p_m + Vec2(0.1 * k, rng.Uniform(-0.5, 0.5)));
  c.max_speed_mps = 1.0;
  c.clearance_horizon_m = rng.Uniform(0.05, 2.0);
  return c;
}

class EveryCritic : public testing::TestWithParam<std::string> {};

TEST_P(EveryCritic, FiniteCostsAndVetoesOnlyWhereItsRuleSays) {
  const CriticInfo* info = FindCritic(GetParam());
  ASSERT_NE(info, nullptr);
  EXPECT_GT(info->min_span, 0.0);
  EXPECT_GE(info->paper_weight, 0.0);
  const auto critic = info->make();
  ASSERT_EQ(critic->name(), GetParam());
  Rng rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    const CriticContext context = RandomContext(rng);
    critic->Prepare(context);
    for (int k = 0; k < 20; ++k) {
      const Rollout r = RandomRollout(rng, context.pose);
      const std::optional<double> cost = critic->Score(r, context);
      const bool should_veto = info->veto == VetoRule::kOnContact && r.min_clearance_m <= 0.0;
      ASSERT_EQ(!cost.has_value(), should_veto) << "min clearance " << r.min_clearance_m;
      if (cost) {
        ASSERT_TRUE(std::isfinite(*cost));
        EXPECT_GE(*cost, 0.0);
      }
    }
  }
}

TEST_P(EveryCritic, NormalisationIsInvariantUnderScalingItsCosts) {
  const CriticInfo* info = FindCritic(GetParam());
  const auto critic = info->make();
  Rng rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const CriticContext context = RandomContext(rng);
    critic->Prepare(context);
    std::vector<double> costs, scaled;
    std::vector<bool> alive;
    for (int k = 0; k < 30; ++k) {
      const std::optional<double> cost = critic->Score(RandomRollout(rng, context.pose), context);
      costs.push_back(cost.value_or(0.0));
      alive.push_back(cost.has_value());
    }
    const double a = rng.Uniform(0.01, 100.0), b = rng.Uniform(-10.0, 10.0);
    for (double c : costs) scaled.push_back(a * c + b);
    const std::vector<double> n = NormaliseCosts(costs, alive, info->min_span);
    const std::vector<double> m = NormaliseCosts(scaled, alive, a * info->min_span);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < n.size(); ++k) {
      if (!alive[k]) {
        EXPECT_TRUE(std::isinf(n[k]));
        continue;
      }
      EXPECT_GE(n[k], 0.0);
      EXPECT_LE(n[k], 1.0 + 1e-12);
      EXPECT_NEAR(n[k], m[k], 1e-9);
      best = std::min(best, n[k]);
    }
    if (std::isfinite(best)) {
      EXPECT_EQ(best, 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryCritic, testing::ValuesIn(CriticNames()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

// The registry's defaults are the paper's: alpha, beta, sigma, delta = 0.3, 0.2, 0.3, 0.2
// (section 4.2), summed in that order; the traditional DWA drops the path term and rescales.
TEST(CriticTable, PaperWeightsAndTheTraditionalDwa) {
  const std::vector<CriticEntry> paper = PaperCritics();
  ASSERT_EQ(paper.size(), 4u);
  const char* names[] = {"heading", "velocity", "path", "clearance"};
  const double weights[] = {0.3, 0.2, 0.3, 0.2};
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(paper[c].name, names[c]);
    EXPECT_EQ(paper[c].weight, weights[c]);
  }
  const std::vector<CriticEntry> traditional = TraditionalCritics(paper);
  EXPECT_NEAR(traditional[0].weight, 0.3 / 0.7, 1e-15);
  EXPECT_NEAR(traditional[1].weight, 0.2 / 0.7, 1e-15);
  EXPECT_EQ(traditional[2].weight, 0.0);
  EXPECT_NEAR(traditional[3].weight, 0.2 / 0.7, 1e-15);
}

}  // namespace
}  // namespace navbed::control
