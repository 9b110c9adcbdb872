// Admission control for simulations: at most `capacity` run or wait on the
// worker pool at once; beyond that a request is refused (429) at once instead
// of queueing without bound.
#pragma once

#include <atomic>
#include <cstddef>
#include <optional>

namespace flextune::server {

class SimulationSlots {
 public:
  explicit SimulationSlots(std::size_t capacity) : capacity_(capacity) {}

  /// Holds one slot until destroyed; movable so it can travel with the work.
  class Slot {
   public:
    explicit Slot(SimulationSlots* owner) : owner_(owner) {}
    Slot(Slot&& other) noexcept : owner_(other.owner_) { other.owner_ = nullptr; }
    Slot& operator=(Slot&&) = delete;
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;
    ~Slot() {
      if (owner_) owner_->in_use_.fetch_sub(1);
    }

   private:
    SimulationSlots* owner_;
  };

  /// A slot, or nullopt when all are taken.
  std::optional<Slot> try_acquire() {
    if (in_use_.fetch_add(1) >= capacity_) {
      in_use_.fetch_sub(1);
      return std::nullopt;
    }
    return Slot(this);
  }

  [[nodiscard]] std::size_t in_use() const { return in_use_.load(); }
  [[nodiscard]] std::size_t capacity() const { return capacity_; }

 private:
  std::size_t capacity_;
  std::atomic<std::size_t> in_use_{0};
};

}  // namespace flextune::server
