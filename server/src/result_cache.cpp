#include "flextune/server/result_cache.hpp"

namespace flextune::server {

std::optional<std::string> ResultCache::find(const std::string& key) {
  const std::lock_guard lock(mutex_);
  const auto it = index_.find(key);
  if (it == index_.end()) return std::nullopt;
  entries_.splice(entries_.begin(), entries_, it->second);
  ++hits_;
  return it->second->second;
}

void ResultCache::store(const std::string& key, std::string body) {
  const std::size_t size = key.size() + body.size();
  if (size > max_bytes_ / 4) return;
  const std::lock_guard lock(mutex_);
  if (const auto it = index_.find(key); it != index_.end()) {
    bytes_ -= it->second->first.size() + it->second->second.size();
    entries_.erase(it->second);
    index_.erase(it);
  }
  entries_.emplace_front(key, std::move(body));
  index_[key] = entries_.begin();
  bytes_ += size;
  while (bytes_ > max_bytes_) {
    const Entry& last = entries_.back();
    bytes_ -= last.first.size() + last.second.size();
    index_.erase(last.first);
    entries_.pop_back();
  }
}

std::size_t ResultCache::bytes() const {
  const std::lock_guard lock(mutex_);
  return bytes_;
}

std::size_t ResultCache::hits() const {
  const std::lock_guard lock(mutex_);
  return hits_;
}

}  // namespace flextune::server
