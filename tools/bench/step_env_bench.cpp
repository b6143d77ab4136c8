// The reinforcement-learning environment's speed in C++ (issue "Python"), one run:
//  - StepEnv: steps per second on one core with two policies: the expert's actions of each
//    seed (1..SEEDS, cycled) recorded first and replayed open loop (the robot drives to the
//    goal as in `navbed run`, resets included), and uniform random actions (the robot soon
//    collides: resets are frequent);
//  - its parts: the reset alone, and a step with the wheels held (no motion);
//  - two StepEnvs on two threads without any synchronisation: what two threads can give
//    this work on this machine;
//  - VectorStepEnv with n = 2, 4 and 8 on 1 and on 2 threads.
// tools/bench/python_env adds the Python layer's cost beside these.
//
//   build/release/tools/bench/step_env_bench [SCENARIO [STEPS [SEEDS]]]   (default: the
//   paper's fusion scenario, 40000 steps, seeds 1..100)

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "core/rng.hpp"
#include "episode/step_env.hpp"
#include "scenario/scenario_io.hpp"

using namespace navbed;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

using Actions = std::vector<std::array<double, 2>>;
std::uint64_t kRecordedSeeds = 100;  // argv[3]

/// Step k of seed's recorded expert actions (the last one past the episode's end).
const std::array<double, 2>& ExpertAt(const std::vector<Actions>& expert, std::uint64_t seed,
                                      long k) {
  const Actions& a = expert[(seed - 1) % expert.size()];
  return a[std::min<std::size_t>(static_cast<std::size_t>(k), a.size() - 1)];
}

/// The expert's actions along seed's episode.
Actions RecordExpert(episode::StepEnv& env, std::uint64_t seed) {
  Actions actions;
  env.Reset(seed);
  while (env.running()) {
    actions.push_back(env.ExpertAction());
    env.Step(actions.back()[0], actions.back()[1]);
  }
  return actions;
}

/// Steps per second over `steps` steps, policy(k, step) giving the action.
template <typename Policy>
double StepsPerSecond(episode::StepEnv& env, long steps, std::uint64_t first_seed, Policy policy) {
  std::uint64_t seed = first_seed;
  env.Reset(seed);
  long in_episode = 0;
  const auto started = Clock::now();
  for (long k = 0; k < steps; ++k) {
    const auto a = policy(seed, in_episode++);
    if (const auto s = env.Step(a[0], a[1]); s.terminated || s.truncated) {
      seed = seed % kRecordedSeeds + 1;
      env.Reset(seed);
      in_episode = 0;
    }
  }
  return steps / Seconds(started);
}

/// VectorStepEnv of n envs on `threads` threads, each env replaying its seed's expert actions
/// (env k runs seeds k + 1, k + 1 + n, ...: VectorEnv's autoreset rule): steps/s of all envs.
double VectorStepsPerSecond(const std::shared_ptr<const scenario::LoadedScenario>& loaded,
                            const std::vector<Actions>& expert, int n, int threads, long steps) {
  episode::VectorStepEnv vec(loaded, {}, n, threads);
  std::vector<std::uint64_t> seeds(n), next(n);
  for (int e = 0; e < n; ++e) seeds[e] = e + 1, next[e] = e + 1 + n;
  vec.Reset(seeds);
  std::vector<long> k(n, 0);
  std::vector<episode::StepStatus> status;
  const std::size_t beams = vec.env(0).beams();
  std::vector<float> scan(n * beams), goal(2 * n), twist(2 * n), fscan(n * beams), fgoal(2 * n),
      ftwist(2 * n);
  std::vector<double> dist(n), fdist(n), actions(2 * n);
  episode::VectorStepEnv::Output out;
  out.scan = scan.data(), out.goal = goal.data(), out.twist = twist.data();
  out.distance_m = dist.data();
  out.final_scan = fscan.data(), out.final_goal = fgoal.data(), out.final_twist = ftwist.data();
  out.final_distance_m = fdist.data();
  const long vector_steps = steps / n;
  const auto started = Clock::now();
  for (long t = 0; t < vector_steps; ++t) {
    for (int e = 0; e < n; ++e) {
      const auto& x = ExpertAt(expert, seeds[e], k[e]++);
      actions[2 * e] = x[0];
      actions[2 * e + 1] = x[1];
    }
    vec.Step(actions.data(), next, status, out);
    for (int e = 0; e < n; ++e) {
      if (status[e].terminated || status[e].truncated) {
        seeds[e] = next[e];
        next[e] += n;
        k[e] = 0;
      }
    }
  }
  return static_cast<double>(n) * vector_steps / Seconds(started);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : NAVBED_SOURCE_DIR "/scenarios/paper/fusion_unknown_obstacles.yaml";
  const long steps = argc > 2 ? std::atol(argv[2]) : 40000;
  if (argc > 3) kRecordedSeeds = std::strtoull(argv[3], nullptr, 10);
  auto loaded = std::make_shared<const scenario::LoadedScenario>(scenario::LoadScenario(path));
  episode::StepEnv env(loaded, {});
  // Every seed the runs below reach gets its own expert actions (a seed's unknown obstacles
  // differ: another seed's actions would soon collide).
  std::vector<Actions> expert;
  for (std::uint64_t seed = 1; seed <= kRecordedSeeds; ++seed)
    expert.push_back(RecordExpert(env, seed));

  const auto replay_policy = [&](std::uint64_t seed, long k) { return ExpertAt(expert, seed, k); };
  const double replay = StepsPerSecond(env, steps, 1, replay_policy);
  Rng rng(7);
  const auto lo = env.action_low(), hi = env.action_high();
  const double random = StepsPerSecond(env, steps, 1, [&](std::uint64_t, long) {
    return std::array<double, 2>{lo[0] + (hi[0] - lo[0]) * rng.Uniform01(),
                                 lo[1] + (hi[1] - lo[1]) * rng.Uniform01()};
  });
  const double held = StepsPerSecond(env, steps / 4, 1, [](std::uint64_t, long) {
    return std::array<double, 2>{0.0, 0.0};
  });
  const auto reset_started = Clock::now();
  for (int k = 0; k < 50; ++k) env.Reset(100 + k);
  const double reset_ms = Seconds(reset_started) / 50 * 1e3;

  std::printf("| StepEnv, one core | steps/s |\n|---|---|\n");
  std::printf("| expert actions replayed (arrives; resets included) | %.0f |\n", replay);
  std::printf("| uniform random actions (collides; resets included) | %.0f |\n", random);
  std::printf("| wheels held (no motion, no reset) | %.0f |\n", held);
  std::printf("| reset alone | %.2f ms |\n\n", reset_ms);

  // The ceiling for two threads on this machine for this very work: two StepEnvs replaying
  // on two threads with no synchronisation at all (each its own seeds).
  {
    episode::StepEnv second(loaded, {});
    double rates[2] = {0.0, 0.0};
    std::thread other([&] { rates[1] = StepsPerSecond(second, steps, 2, replay_policy); });
    rates[0] = StepsPerSecond(env, steps, 1, replay_policy);
    other.join();
    std::printf("| two StepEnvs on two threads, no lockstep (the ceiling) | %.0f (%.2fx one) |\n\n",
                rates[0] + rates[1], (rates[0] + rates[1]) / replay);
  }
  std::printf("| VectorStepEnv, expert replay | steps/s (all envs) |\n|---|---|\n");
  for (int n : {2, 4, 8}) {
    for (int threads : {1, 2}) {
      std::printf("| n=%d, %d thread%s | %.0f |\n", n, threads, threads > 1 ? "s" : "",
                  VectorStepsPerSecond(loaded, expert, n, threads, steps));
    }
  }
  return 0;
}
