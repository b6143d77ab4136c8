#include "episode/episode_io.hpp"

#include <nlohmann/json.hpp>

#include <sstream>

namespace navbed::episode {

std::string EpisodeJson(const EpisodeResult& r, int indent) {
  nlohmann::json unknown = nlohmann::json::array();
  for (const Cell& c : r.unknown_cells) unknown.push_back({c.i, c.j});
  nlohmann::json collisions = nlohmann::json::array();
  for (const sim::CollisionEvent& e : r.collision_events) {
    collisions.push_back({{"t_s", e.time_s},
                          {"with", e.static_obstacle ? "static" : "moving"},
                          {"body", e.other_index},
                          {"point_m", {e.point_m.x(), e.point_m.y()}},
                          {"penetration_m", e.penetration_m},
                          {"approach_speed_mps", e.approach_speed_mps},
                          {"robot_at_fault", e.robot_at_fault}});
  }
  nlohmann::json events = nlohmann::json::array();
  for (const EpisodeEvent& e : r.events) events.push_back({{"t_s", e.t_s}, {"kind", e.kind}, {"detail", e.detail}});
  nlohmann::json json = {{"scenario", r.scenario},
                         {"seed", r.seed},
                         {"outcome", ToString(r.outcome)},
                         {"outcome_detail", r.outcome_detail},
                         {"collisions", r.collisions},
                         {"time_s", r.time_s},
                         {"path_length_m", r.path_length_m},
                         {"shortest_path_m", r.shortest_path_m},
                         {"path_efficiency", r.path_efficiency},
                         {"min_clearance_m", r.min_clearance_m},
                         {"p5_clearance_m", r.p5_clearance_m},
                         {"time_in_danger_s", r.time_in_danger_s},
                         {"total_turning_rad", r.total_turning_rad},
                         {"mean_abs_angular_accel_radps2", r.mean_abs_angular_accel_radps2},
                         {"linear_jerk_sq_integral", r.linear_jerk_sq_integral},
                         {"angular_jerk_sq_integral", r.angular_jerk_sq_integral},
                         {"replans", r.replans},
                         {"recoveries", r.recoveries},
                         {"non_stoppable_cycles", r.non_stoppable_cycles},
                         {"escapes", r.escapes},
                         {"yields", r.yields},
                         {"local_rejections", r.local_rejections},
                         {"control_overruns", r.control_overruns},
                         {"control_ms_mean", r.control_ms_mean},
                         {"control_ms_p99", r.control_ms_p99},
                         {"wall_s", r.wall_s},
                         {"setup_s", r.setup_s},
                         {"metric_s", r.metric_s},
                         {"real_time_factor", r.real_time_factor},
                         {"cpu_s", r.cpu_s},
                         {"run_hash", std::to_string(r.run_hash)},
                         {"unknown_cells", unknown},
                         {"collision_events", collisions},
                         {"events", events}};
  if (r.barn_score) json["barn_score"] = *r.barn_score;
  if (r.social) {
    const SocialResult& c = *r.social;
    json["person_collisions"] = c.person_collisions;
    json["person_collisions_at_fault"] = c.person_collisions_at_fault;
    json["min_person_distance_m"] = c.min_person_distance_m;
    json["personal_space_s"] = c.personal_space_s;
    json["personal_space_intrusions"] = c.personal_space_intrusions;
    json["discomfort_s"] = c.discomfort_s;
    json["discomfort_intrusions"] = c.discomfort_intrusions;
    json["path_irregularity_rad"] = c.path_irregularity_rad;
    json["agent_delay_s"] = c.agent_delay_s;
  }
  return json.dump(indent);
}

std::array<double, kTraceColumns.size()> TraceValues(const TraceRow& row) {
  return {row.t_s,   row.x_m,     row.y_m,     row.yaw_rad,          row.v_mps,
          row.w_radps, row.wheel_left_radps, row.wheel_right_radps, row.cmd_v_mps,
          row.cmd_w_radps, row.clearance_m};
}

std::string TraceCsv(const EpisodeResult& r) {
  std::ostringstream csv;
  for (std::size_t k = 0; k < kTraceColumns.size(); ++k) csv << (k ? "," : "") << kTraceColumns[k];
  csv << '\n';
  csv.precision(9);
  for (const TraceRow& row : r.trace) {
    const auto values = TraceValues(row);
    for (std::size_t k = 0; k < values.size(); ++k) csv << (k ? "," : "") << values[k];
    csv << '\n';
  }
  return csv.str();
}

}  // namespace navbed::episode
