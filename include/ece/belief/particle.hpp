// ece/belief/particle.hpp — one configuration hypothesis and the contacts it is in.
//
// Usage:
//   ece::belief::Particle<ece::robot::PlanarGripper> p{q};
//   for (const auto& c : p.contacts) use(c.body, c.obstacle, c.surface, c.normal);
//   if (!p.valid) ...;   // touched with a non-sensor, self-collided, left the joint limits
//
// A particle's contact list is the collision query that ended its last motion (original §2.1);
// it lives inline (no heap) because particles are copied in the simulation inner loop.
#pragma once

#include <algorithm>
#include <array>
#include <cassert>
#include <cstddef>

#include "ece/geometry/shapes.hpp"
#include "ece/robot/robot.hpp"

namespace ece::belief {

/// A fixed-capacity vector stored inline; push_back beyond capacity is ignored (and asserted).
template <class T, std::size_t N>
class InlineVector {
 public:
  using value_type = T;
  InlineVector() = default;
  // Copies only the used elements: particles (and their contact lists) are copied several
  // times per simulated action, and most lists hold zero to two contacts.
  InlineVector(const InlineVector& o) : size_(o.size_) {
    std::copy(o.data_.begin(), o.data_.begin() + static_cast<std::ptrdiff_t>(size_), data_.begin());
  }
  InlineVector& operator=(const InlineVector& o) {
    size_ = o.size_;
    std::copy(o.data_.begin(), o.data_.begin() + static_cast<std::ptrdiff_t>(size_), data_.begin());
    return *this;
  }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  static constexpr std::size_t capacity() { return N; }
  void clear() { size_ = 0; }
  bool push_back(const T& v) {
    assert(size_ < N && "InlineVector capacity exceeded");
    if (size_ >= N) return false;
    data_[size_++] = v;
    return true;
  }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* begin() { return data_.data(); }
  T* end() { return data_.data() + size_; }
  const T* begin() const { return data_.data(); }
  const T* end() const { return data_.data() + size_; }

 private:
  std::array<T, N> data_{};
  std::size_t size_ = 0;
};

/// One robot-body/obstacle contact (paper §3: the observable contact state).
struct ContactPoint {
  int body = -1;      ///< index into robot.bodies()
  int obstacle = -1;  ///< index into scene.obstacles()
  int surface = -1;   ///< index into scene.surfaces(), -1 when no listed face matches
  geometry::Vec3 normal = geometry::Vec3::UnitZ();  ///< out of the obstacle, toward the body
  geometry::Vec3 point = geometry::Vec3::Zero();
};

inline constexpr std::size_t kMaxContacts = 8;
using ContactList = InlineVector<ContactPoint, kMaxContacts>;

/// True when the list holds a contact between `body` and `obstacle`.
inline bool hasPair(const ContactList& l, int body, int obstacle) {
  for (const auto& c : l)
    if (c.body == body && c.obstacle == obstacle) return true;
  return false;
}

template <robot::Robot R>
struct Particle {
  typename R::Configuration q = R::Configuration::Zero();
  ContactList contacts;
  bool valid = true;

  bool inContact() const { return !contacts.empty(); }
};

}  // namespace ece::belief
