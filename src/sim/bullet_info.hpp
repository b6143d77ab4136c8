#pragma once
/// Facts about the Bullet build navbed links, for `navbed --version` and bug reports.
/// (The physics world itself arrives with the issue "Physics world"; only src/sim includes
/// Bullet.)

#include <string>

namespace navbed::sim {

/// "Bullet 3.24, single precision", from btGetVersion() and sizeof(btScalar).
std::string BulletVersionString();

}  // namespace navbed::sim
