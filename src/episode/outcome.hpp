#pragma once
/// How an episode ended. The names are DESIGN.md's contract (the JSON's `outcome`, the report's
/// columns): OutcomeName() is the one place they are spelt.

#include <ostream>
#include <string>
#include <string_view>

namespace navbed::episode {

enum class Outcome {
  kArrived,      ///< within the goal tolerance, no collision
  kCollision,    ///< the contact monitor recorded a contact
  kTimeout,      ///< sim.time_limit_s passed
  kStuck,        ///< the fusion planner gave up (max_recoveries in a row)
  kNoPath,       ///< no global path from the start on the known map
  kSimInvalid,   ///< a NaN or inf in a scan, a command or the robot's state: the run is void
  kInterrupted,  ///< stopped from outside (Ctrl-C): no measurement
};

inline std::string_view OutcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::kArrived:
      return "arrived";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kStuck:
      return "stuck";
    case Outcome::kNoPath:
      return "no_path";
    case Outcome::kSimInvalid:
      return "sim_invalid";
    case Outcome::kInterrupted:
      return "interrupted";
  }
  return "?";
}

/// Compares with a contract name ("arrived"), as scripts and tests spell it.
inline bool operator==(Outcome outcome, std::string_view name) {
  return OutcomeName(outcome) == name;
}
inline bool operator!=(Outcome outcome, std::string_view name) { return !(outcome == name); }
inline std::ostream& operator<<(std::ostream& out, Outcome outcome) {
  return out << OutcomeName(outcome);
}
inline std::string ToString(Outcome outcome) { return std::string(OutcomeName(outcome)); }

}  // namespace navbed::episode
