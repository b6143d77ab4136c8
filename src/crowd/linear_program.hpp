#pragma once
/// The two-dimensional linear program of ORCA (van den Berg, Guy, Lin and Manocha, "Reciprocal
/// n-body collision avoidance", ISRR 2009, section 5.2), written from the paper: the velocity
/// inside the disc of the agent's top speed that is nearest its preferred velocity and lies in
/// every half-plane; when no velocity satisfies them all, the 3-D program's answer: the velocity
/// that keeps the hard half-planes (the walls) and violates the others by the least maximum
/// distance. Randomised incremental in the paper; here in the given order (deterministic),
/// O(n^2) worst case for n half-planes, which for the tens an agent has is nothing.

#include <vector>

#include "core/geometry.hpp"

namespace navbed::crowd {

/// The half-plane of velocities to the left of the directed line through `point` along unit
/// `direction`: det(direction, v - point) >= 0.
struct HalfPlane {
  Vec2 point = Vec2::Zero();
  Vec2 direction = Vec2(1.0, 0.0);
};

/// det(a, b) = a.x b.y - a.y b.x.
inline double Det(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// How far `v` lies outside `plane` (<= 0: inside), m/s.
inline double Violation(const HalfPlane& plane, const Vec2& v) {
  return Det(plane.direction, plane.point - v);
}

/// The velocity of |v| <= max_speed nearest `preferred` in every plane; when there is none,
/// the one that keeps planes[0, hard) (if they leave any) and minimises the largest violation of
/// the rest.
Vec2 SolveVelocity(const std::vector<HalfPlane>& planes, std::size_t hard, double max_speed,
                   const Vec2& preferred);

}  // namespace navbed::crowd
