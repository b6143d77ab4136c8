#pragma once
/// A small process-wide cache of values that are pure functions of their key and costly to
/// make (a map's fine distance field, the shortest path between two cells of a map): made
/// once, shared read-only (shared_ptr<const V>) by every episode and thread that asks for the
/// same key. Keys are compared with ==, so a hit is never a collision; the newest entries are
/// kept, at most `max_entries` of them and up to a byte budget (the newest one always); a
/// lookup compares with each, so keep max_entries small. Thread-safe; a value may be made twice
/// when two threads miss at once (both results are equal, one is kept).

#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <tuple>
#include <utility>
#include <vector>

namespace navbed {

/// A SharedCache key of one large part (a map, compared whole) and small ones, with its Probe:
/// the same parts with the large one by reference. A lookup passes the probe; the large part
/// is copied into a key only when the lookup misses (a 0.02 m map is 640 KB: its copy cost
/// more than its comparison, most of it in the first writes to fresh pages).
template <typename Large, typename... Small>
struct LargeKey {
  struct Probe {
    const Large& large;
    std::tuple<Small...> small;
  };
  explicit LargeKey(const Probe& probe) : large(probe.large), small(probe.small) {}
  bool operator==(const Probe& probe) const { return small == probe.small && large == probe.large; }

  Large large;
  std::tuple<Small...> small;
};

template <typename Key, typename Value>
class SharedCache {
 public:
  /// bytes(value) estimates an entry's size; entries beyond max_entries or budget_bytes
  /// (newest first) go.
  SharedCache(std::size_t max_entries, std::size_t budget_bytes,
              std::function<std::size_t(const Value&)> bytes)
      : max_entries_(max_entries), budget_bytes_(budget_bytes), bytes_(std::move(bytes)) {}

  /// The value of the key `probe` stands for: the cached one, or make() (called without the
  /// lock held). `probe` is a Key or what a Key compares with (`key == probe`) and is made from
  /// (`Key(probe)`), say a LargeKey's Probe: made only on a miss, so that a hit copies no map.
  template <typename Probe, typename Make>
  std::shared_ptr<const Value> Get(const Probe& probe, Make&& make) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const Entry& e : entries_) {
        if (e.key == probe) return e.value;
      }
    }
    std::shared_ptr<const Value> value = std::make_shared<const Value>(make());
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.insert(entries_.begin(), Entry{Key(probe), value});
    std::size_t total = 0, keep = 0;
    for (; keep < entries_.size() && keep < max_entries_; ++keep) {
      total += bytes_(*entries_[keep].value);
      if (keep > 0 && total > budget_bytes_) break;
    }
    entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(keep), entries_.end());
    return value;
  }

 private:
  struct Entry {
    Key key;
    std::shared_ptr<const Value> value;
  };
  std::size_t max_entries_, budget_bytes_;
  std::function<std::size_t(const Value&)> bytes_;
  std::mutex mutex_;
  std::vector<Entry> entries_;
};

}  // namespace navbed
