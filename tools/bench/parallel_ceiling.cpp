// What two threads can gain on this machine at best: the same pure arithmetic (no memory
// traffic, no sharing) on one thread, then on two at once; the ratio bounds every parallel
// figure measured here (VectorEnv, batch). Median of ROUNDS rounds.
//
//   build/release/tools/bench/parallel_ceiling [ROUNDS]   (default 5)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

double Work(long n) {
  double s = 0.0;
  for (long i = 0; i < n; ++i) s += std::sqrt(static_cast<double>(i));
  return s;
}

double Seconds(const std::chrono::steady_clock::time_point& since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::atoi(argv[1]) : 5;
  constexpr long kN = 100'000'000;
  std::vector<double> gains;
  volatile double sink = 0.0;
  for (int r = 0; r < rounds; ++r) {
    auto started = std::chrono::steady_clock::now();
    sink = sink + Work(kN);
    const double one = Seconds(started);
    started = std::chrono::steady_clock::now();
    double other = 0.0;
    std::thread worker([&] { other = Work(kN); });
    sink = sink + Work(kN);
    worker.join();
    sink = sink + other;
    gains.push_back(2.0 * one / Seconds(started));
  }
  std::sort(gains.begin(), gains.end());
  std::printf("two threads of pure arithmetic against one: %.2fx (median of %d; %.2f-%.2f)\n",
              gains[gains.size() / 2], rounds, gains.front(), gains.back());
  return 0;
}
