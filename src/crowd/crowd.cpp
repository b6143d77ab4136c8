#include "crowd/crowd.hpp"

#include <cmath>
#include <utility>

#include "core/check.hpp"

namespace navbed::crowd {

RouteEnd ParseRouteEnd(const std::string& name) {
  if (name == "cycle") return RouteEnd::kCycle;
  if (name == "pingpong") return RouteEnd::kPingPong;
  NAVBED_CHECK(name == "stop", name);
  return RouteEnd::kStop;
}

Crowd::Crowd(std::vector<AgentSpec> agents, std::unique_ptr<CrowdModel> model,
             std::shared_ptr<const StaticObstacles> obstacles, double decision_period_s)
    : specs_(std::move(agents)),
      model_(std::move(model)),
      obstacles_(std::move(obstacles)),
      decision_period_s_(decision_period_s) {
  NAVBED_CHECK(model_ != nullptr && obstacles_ != nullptr);
  for (const AgentSpec& spec : specs_) {
    NAVBED_CHECK(!spec.route_m.empty() && spec.radius_m > 0.0 && spec.preferred_speed_mps > 0.0,
                 spec.route_m.size(), spec.radius_m, spec.preferred_speed_mps);
    AgentState state;
    state.disc = Disc{spec.route_m.front(), Vec2::Zero(), spec.radius_m};
    state.arrived = spec.route_m.size() == 1;
    states_.push_back(state);
    target_.push_back(spec.route_m.size() > 1 ? 1 : 0);
    direction_.push_back(1);
  }
  views_.resize(specs_.size());
}

Vec2 Crowd::Preferred(std::size_t k) {
  const AgentSpec& spec = specs_[k];
  AgentState& state = states_[k];
  if (state.arrived) return Vec2::Zero();
  const std::size_t last = spec.route_m.size() - 1;
  if ((spec.route_m[target_[k]] - state.disc.p_m).norm() <= spec.arrival_m) {
    if (target_[k] == last && direction_[k] > 0 && spec.route_end == RouteEnd::kStop) {
      state.arrived = true;
      return Vec2::Zero();
    }
    if (spec.route_end == RouteEnd::kCycle) {
      target_[k] = (target_[k] + 1) % spec.route_m.size();
    } else {
      if ((target_[k] == last && direction_[k] > 0) || (target_[k] == 0 && direction_[k] < 0))
        direction_[k] = -direction_[k];
      target_[k] = static_cast<std::size_t>(static_cast<long>(target_[k]) + direction_[k]);
    }
  }
  // Towards the target at the preferred speed, slowing within one second of the last point of
  // a route that stops there (RVO2's examples: full speed until the goal is nearer than that).
  const Vec2 to = spec.route_m[target_[k]] - state.disc.p_m;
  const double distance = to.norm();
  if (distance == 0.0) return Vec2::Zero();
  const bool final_stop = spec.route_end == RouteEnd::kStop && target_[k] == last;
  const double speed =
      final_stop ? std::min(spec.preferred_speed_mps, distance) : spec.preferred_speed_mps;
  // Keep right: an agent held below half its preferred speed turns its wish to the right, by up
  // to kKeepRightRad when it stands: a symmetric standoff (head-on with a body that does not
  // give way, which ORCA's reciprocity expects to) is left as people leave it.
  const double held = 1.0 - std::min(1.0, 2.0 * state.disc.v_mps.norm() / spec.preferred_speed_mps);
  const double turn = -kKeepRightRad * held;
  const Vec2 wish = to * (speed / distance);
  return Vec2(std::cos(turn) * wish.x() - std::sin(turn) * wish.y(),
              std::sin(turn) * wish.x() + std::cos(turn) * wish.y());
}

void Crowd::Step(double dt_s, const std::optional<Disc>& robot) {
  // A decision is due when less than half a step of the period is left (steps that divide the
  // period then decide exactly every period, whatever the rounding).
  if (until_decision_s_ < 0.5 * dt_s) {
    const double period = std::max(decision_period_s_, dt_s);
    for (std::size_t k = 0; k < specs_.size(); ++k) {
      views_[k] = AgentView{states_[k].disc, Preferred(k), specs_[k].preferred_speed_mps,
                            specs_[k].preferred_speed_mps};
    }
    const CrowdView view{&views_, robot, obstacles_.get()};
    for (std::size_t k = 0; k < specs_.size(); ++k) {
      states_[k].disc.v_mps = model_->Velocity(k, view, period);
    }
    until_decision_s_ += period;
  }
  until_decision_s_ -= dt_s;
  for (AgentState& state : states_) state.disc.p_m += dt_s * state.disc.v_mps;
}

}  // namespace navbed::crowd
