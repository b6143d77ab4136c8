// libFuzzer entry point; NAVBED_FUZZ_TARGET names one function of fuzz_targets.hpp.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_targets.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto failure = navbed::fuzz::CheckOne(
      navbed::fuzz::NAVBED_FUZZ_TARGET, std::string_view(reinterpret_cast<const char*>(data), size));
  if (failure) {
    std::fprintf(stderr, "fuzz target: %s\n", failure->c_str());
    std::abort();
  }
  return 0;
}
