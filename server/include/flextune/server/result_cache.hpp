// Recent simulation responses by request, so that a run the page asked for
// before (a reload, an undo, a slider back where it was) is answered without
// simulating it again: a run is a pure function of its scenario, except one
// cut short by its wall-clock budget, which the handler does not store.
// Bounded in bytes; the least recently used entry goes first. Thread-safe.
#pragma once

#include <cstddef>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>

namespace flextune::server {

class ResultCache {
 public:
  /// `max_bytes`: the bodies held at most (keys included); 0 stores nothing.
  explicit ResultCache(std::size_t max_bytes) : max_bytes_(max_bytes) {}

  /// The body stored under `key`, now the most recently used; nullopt when absent.
  std::optional<std::string> find(const std::string& key);

  /// Stores `body` under `key`, dropping the least recently used entries to
  /// stay within the bound; a body larger than a quarter of it is not stored.
  void store(const std::string& key, std::string body);

  [[nodiscard]] std::size_t bytes() const;
  [[nodiscard]] std::size_t hits() const;

 private:
  using Entry = std::pair<std::string, std::string>;  // key, body
  mutable std::mutex mutex_;
  std::list<Entry> entries_;  // most recently used first
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  std::size_t bytes_ = 0;
  std::size_t hits_ = 0;
  std::size_t max_bytes_;
};

}  // namespace flextune::server
