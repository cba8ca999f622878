// ece/granular/contact_table.hpp — allocation-free contact history (tangential/rolling springs).
//
// Usage:
//   ContactTable prev, cur;  prev.reserve(1024); cur.reserve(1024);
//   cur.clear();                                     // O(1): bumps a generation stamp
//   ContactState s = prev.find(key) ? *prev.find(key) : ContactState{};
//   cur.insert(key) = s;  ...  std::swap(prev, cur);
//
// Open addressing with linear probing; a slot is live only if its stamp equals the table's
// generation, so clearing costs nothing and contacts that were not re-inserted in the step
// (separated pairs) disappear from the history automatically.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace ece::granular {

struct ContactState {
  Eigen::Vector3d shear = Eigen::Vector3d::Zero();  ///< tangential spring xi [m]
  Eigen::Vector3d roll = Eigen::Vector3d::Zero();   ///< rolling spring angle [rad]
  double spin = 0.0;                                ///< spinning spring angle [rad]
  double sqrt_m = 0.0;                              ///< sqrt(m*) of the pair, cached
  double sqrt_i = 0.0;                              ///< sqrt(I_red) of the pair, cached
};

class ContactTable {
 public:
  /// Capacity rounds up to a power of two; reallocates (call between steps only).
  void reserve(std::size_t capacity) {
    std::size_t c = 16;
    shift_ = 60;
    while (c < capacity) {
      c <<= 1;
      --shift_;
    }
    keys_.assign(c, 0);
    stamps_.assign(c, 0);
    states_.assign(c, ContactState{});
    mask_ = c - 1;
    generation_ = 1;
    count_ = 0;
  }
  std::size_t capacity() const { return keys_.size(); }
  std::size_t size() const { return count_; }

  void clear() {
    count_ = 0;
    if (++generation_ == 0) {  // wrapped: old stamps could alias, so wipe once
      std::fill(stamps_.begin(), stamps_.end(), 0u);
      generation_ = 1;
    }
  }

  const ContactState* find(std::uint64_t key) const {
    for (std::size_t h = slot(key);; h = (h + 1) & mask_) {
      if (stamps_[h] != generation_) return nullptr;
      if (keys_[h] == key) return &states_[h];
    }
  }

  /// Inserts a key known to be absent; the table must have a free slot (size() < capacity()).
  ContactState& insert(std::uint64_t key) {
    std::size_t h = slot(key);
    while (stamps_[h] == generation_) h = (h + 1) & mask_;
    stamps_[h] = generation_;
    keys_[h] = key;
    ++count_;
    return states_[h];
  }

  template <class F>
  void forEach(F&& f) const {
    for (std::size_t h = 0; h < keys_.size(); ++h)
      if (stamps_[h] == generation_) f(keys_[h], states_[h]);
  }

 private:
  // Fibonacci hashing: the top bits of the product mix both halves of the key (i << 32 | j).
  // (Lower bits would ignore i, so every sphere resting on the same body would share a slot.)
  std::size_t slot(std::uint64_t key) const {
    return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint32_t> stamps_;
  std::vector<ContactState> states_;
  std::size_t mask_ = 0;
  int shift_ = 60;
  std::uint32_t generation_ = 1;
  std::size_t count_ = 0;
};

}  // namespace ece::granular
