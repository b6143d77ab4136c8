#pragma once
// Bullet outside sim: tools/check_layers must reject it.
#include <btBulletDynamicsCommon.h>
