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
#include <utility>
#include <vector>

namespace navbed {

template <typename Key, typename Value>
class SharedCache {
 public:
  /// bytes(value) estimates an entry's size; entries beyond max_entries or budget_bytes
  /// (newest first) go.
  SharedCache(std::size_t max_entries, std::size_t budget_bytes,
              std::function<std::size_t(const Value&)> bytes)
      : max_entries_(max_entries), budget_bytes_(budget_bytes), bytes_(std::move(bytes)) {}

  /// The value of `key`: the cached one, or make() (called without the lock held).
  template <typename Make>
  std::shared_ptr<const Value> Get(const Key& key, Make&& make) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const Entry& e : entries_) {
        if (e.key == key) return e.value;
      }
    }
    std::shared_ptr<const Value> value = std::make_shared<const Value>(make());
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.insert(entries_.begin(), Entry{key, value});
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
