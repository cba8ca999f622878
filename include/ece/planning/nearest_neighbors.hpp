// ece/planning/nearest_neighbors.hpp — incremental k-nearest-neighbour index over configurations.
//
// Usage:
//   ece::planning::NearestNeighbors<2> nn;
//   nn.add(q);                       // index = insertion order
//   std::vector<std::uint32_t> ids;  nn.nearestK(q_rand, 16, ids);
//
// A nanoflann KDTreeSingleIndexDynamicAdaptor (logarithmic rebuilds, pre-1.5 API of Debian's
// 1.4.3) over Euclidean joint distance: sub-linear queries as the tree grows.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

// nanoflann 1.4.3's dynamic adaptor copies empty sub-indices whose root_bbox is never set (it is
// written before any read). GCC reports that at nanoflann's own lines after inlining, so the
// suppression must cover the include itself as well as this file's instantiating members.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>

namespace ece::planning {

template <int Dof>
class NearestNeighbors {
 public:
  using Point = Eigen::Matrix<double, Dof, 1>;

  NearestNeighbors()
      : index_(std::make_unique<Index>(Dof, data_, nanoflann::KDTreeSingleIndexAdaptorParams(10))) {
  }
  NearestNeighbors(const NearestNeighbors&) = delete;
  NearestNeighbors& operator=(const NearestNeighbors&) = delete;

  std::size_t size() const { return data_.points.size(); }

  void add(const Point& p) {
    data_.points.push_back(p);
    const auto i = static_cast<std::uint32_t>(data_.points.size() - 1);
    index_->addPoints(i, i);
  }

  /// The k nearest points (fewer when the index is smaller), closest first.
  void nearestK(const Point& q, std::size_t k, std::vector<std::uint32_t>& out) const {
    out.clear();
    k = std::min(k, size());
    if (k == 0) return;
    ids_.resize(k);
    dists_.resize(k);
    nanoflann::KNNResultSet<double, std::uint32_t> rs(k);
    rs.init(ids_.data(), dists_.data());
    index_->findNeighbors(rs, q.data(), nanoflann::SearchParams());
    out.assign(ids_.begin(), ids_.begin() + static_cast<std::ptrdiff_t>(rs.size()));
  }

 private:
  struct Data {
    std::vector<Point> points;
    std::size_t kdtree_get_point_count() const { return points.size(); }
    double kdtree_get_pt(std::size_t i, std::size_t d) const {
      return points[i][static_cast<int>(d)];
    }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Index =
      nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Data>, Data,
                                                 Dof, std::uint32_t>;

  Data data_;
  std::unique_ptr<Index> index_;
  mutable std::vector<std::uint32_t> ids_;
  mutable std::vector<double> dists_;
};

}  // namespace ece::planning

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
