#include "crowd/static_obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "map/rectangles.hpp"

namespace navbed::crowd {

StaticObstacles::StaticObstacles(const map::OccupancyGrid& grid) {
  const double res = grid.resolution_m();
  const Vec2 o = grid.origin_m();
  for (const map::CellRect& r : map::MergeBlockedCells(grid)) {
    boxes_.push_back({o + res * Vec2(r.i0, r.j0), o + res * Vec2(r.i1, r.j1)});
  }
  // The closed border, one metre thick (agents never go beyond it).
  const Vec2 size(grid.width() * res, grid.height() * res);
  const double t = 1.0;
  boxes_.push_back({o + Vec2(-t, -t), o + Vec2(size.x() + t, 0.0)});
  boxes_.push_back({o + Vec2(-t, size.y()), o + Vec2(size.x() + t, size.y() + t)});
  boxes_.push_back({o + Vec2(-t, 0.0), o + Vec2(0.0, size.y())});
  boxes_.push_back({o + Vec2(size.x(), 0.0), o + Vec2(size.x() + t, size.y())});
  origin_ = o - Vec2(t, t);
  columns_ = static_cast<int>(std::ceil((size.x() + 2 * t) / kBucketM));
  rows_ = static_cast<int>(std::ceil((size.y() + 2 * t) / kBucketM));
  buckets_.assign(static_cast<std::size_t>(columns_) * rows_, {});
  for (int k = 0; k < static_cast<int>(boxes_.size()); ++k) {
    const Box& b = boxes_[k];
    const int i0 =
        std::clamp(static_cast<int>((b.lo.x() - origin_.x()) / kBucketM), 0, columns_ - 1);
    const int i1 =
        std::clamp(static_cast<int>((b.hi.x() - origin_.x()) / kBucketM), 0, columns_ - 1);
    const int j0 = std::clamp(static_cast<int>((b.lo.y() - origin_.y()) / kBucketM), 0, rows_ - 1);
    const int j1 = std::clamp(static_cast<int>((b.hi.y() - origin_.y()) / kBucketM), 0, rows_ - 1);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i)
        buckets_[static_cast<std::size_t>(j) * columns_ + i].push_back(k);
    }
  }
}

std::vector<NearObstacle> StaticObstacles::Near(const Vec2& p, double range_m) const {
  // The candidates: every box when there are few (an open floor has its four walls), else
  // those of the buckets the range meets, each once (a stamp per box, per thread: the
  // obstacles are shared read-only).
  // Scratch buffers per thread (the obstacles are shared read-only): no allocation per query.
  thread_local std::vector<int> candidates;
  thread_local std::vector<std::pair<NearObstacle, int>> found;
  candidates.clear();
  found.clear();
  if (boxes_.size() <= kFewBoxes) {
    for (int k = 0; k < static_cast<int>(boxes_.size()); ++k) candidates.push_back(k);
  } else {
    thread_local std::vector<std::uint32_t> stamps;
    thread_local std::uint32_t query = 0;
    if (stamps.size() < boxes_.size()) stamps.assign(boxes_.size(), 0);
    if (++query == 0) std::fill(stamps.begin(), stamps.end(), query++);  // wrapped: reset
    const auto bucket = [&](double v, double lo, int n) {
      return std::clamp(static_cast<int>(std::floor((v - lo) / kBucketM)), 0, n - 1);
    };
    const int i0 = bucket(p.x() - range_m, origin_.x(), columns_),
              i1 = bucket(p.x() + range_m, origin_.x(), columns_);
    const int j0 = bucket(p.y() - range_m, origin_.y(), rows_),
              j1 = bucket(p.y() + range_m, origin_.y(), rows_);
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        for (int k : buckets_[static_cast<std::size_t>(j) * columns_ + i]) {
          if (stamps[static_cast<std::size_t>(k)] == query) continue;
          stamps[static_cast<std::size_t>(k)] = query;
          candidates.push_back(k);
        }
      }
    }
  }
  for (int k : candidates) {
    const Box& b = boxes_[k];
    const Vec2 nearest = p.cwiseMax(b.lo).cwiseMin(b.hi);
    const double d = (nearest - p).norm();
    if (d <= range_m) found.push_back({{nearest, d}, k});
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first.distance_m != b.first.distance_m ? a.first.distance_m < b.first.distance_m
                                                    : a.second < b.second;
  });
  std::vector<NearObstacle> out;
  out.reserve(found.size());
  for (const auto& f : found) out.push_back(f.first);
  return out;
}

double StaticObstacles::Distance(const Vec2& p, double range_m) const {
  const std::vector<NearObstacle> near = Near(p, range_m);
  return near.empty() ? range_m : near.front().distance_m;
}

}  // namespace navbed::crowd
