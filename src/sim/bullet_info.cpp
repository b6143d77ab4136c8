#include "sim/bullet_info.hpp"

#include <LinearMath/btScalar.h>

// Debian's default Bullet (pkg-config module 'bullet') is single precision. Defining
// BT_USE_DOUBLE_PRECISION against it links and then corrupts memory, so refuse to build.
static_assert(sizeof(btScalar) == sizeof(float),
              "navbed links Debian's single-precision Bullet: do not define "
              "BT_USE_DOUBLE_PRECISION");

namespace navbed::sim {

std::string BulletVersionString() {
  const int version = btGetVersion();
  return "Bullet " + std::to_string(version / 100) + "." + std::to_string(version % 100) +
         (sizeof(btScalar) == sizeof(double) ? ", double precision" : ", single precision");
}

}  // namespace navbed::sim
