#pragma once
// A map header that includes a module above it: tools/check_layers must reject it.
#include "episode/episode_runner.hpp"
