#include "core/footprint.hpp"

#include "core/check.hpp"

namespace navbed {
namespace {

double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Twice the signed area: > 0 counter-clockwise.
double SignedArea2(const std::vector<Vec2>& v) {
  double area = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) area += Cross(v[k], v[(k + 1) % v.size()]);
  return area;
}

}  // namespace

std::optional<std::string> ConvexFootprint::Problem(const std::vector<Vec2>& vertices) {
  if (vertices.size() < 3) return "needs at least 3 vertices [x, y]";
  for (const Vec2& v : vertices) {
    if (!v.allFinite()) return "every vertex must be finite";
  }
  const double sign = SignedArea2(vertices) >= 0.0 ? 1.0 : -1.0;
  const std::size_t n = vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = vertices[k], b = vertices[(k + 1) % n], c = vertices[(k + 2) % n];
    if (sign * Cross(b - a, c - b) <= 0.0)
      return "must be convex, with no repeated or collinear vertex";
    // The origin strictly on the inner side of every edge.
    if (sign * Cross(b - a, -a) <= 0.0)
      return "must hold the robot's centre (0, 0) strictly inside";
  }
  return std::nullopt;
}

ConvexFootprint::ConvexFootprint(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  NAVBED_CHECK(!Problem(vertices_));
  if (SignedArea2(vertices_) < 0.0) std::reverse(vertices_.begin(), vertices_.end());
  inscribed_m_ = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < vertices_.size(); ++k) {
    const Vec2 a = vertices_[k], b = vertices_[(k + 1) % vertices_.size()];
    circumscribed_m_ = std::max(circumscribed_m_, a.norm());
    inscribed_m_ = std::min(inscribed_m_, Cross(b - a, -a) / (b - a).norm());
  }
}

}  // namespace navbed
