#include "kdtree.h"

#include <algorithm>
#include <nanoflann.hpp>
#include <utility>

namespace agrimap::maize {

struct KdTree::Impl {
  std::vector<Eigen::Vector3f> pts;
  // nanoflann's dataset adaptor interface.
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  float kdtree_get_pt(std::size_t i, std::size_t dim) const { return pts[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, Impl>, Impl,
                                                   3, std::size_t>;
  std::unique_ptr<Tree> tree;
};

KdTree::KdTree(std::vector<Eigen::Vector3f> points) : impl_(std::make_unique<Impl>()) {
  impl_->pts = std::move(points);
  impl_->tree =
      std::make_unique<Impl::Tree>(3, *impl_, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  impl_->tree->buildIndex();
}

KdTree::~KdTree() = default;

void KdTree::radius(const Eigen::Vector3f& q, float r, std::vector<int>* out) const {
  out->clear();
  if (impl_->pts.empty()) return;
  std::vector<std::pair<std::size_t, float>> matches;
  nanoflann::SearchParams params;
  params.sorted = false;
  impl_->tree->radiusSearch(q.data(), r * r, matches, params);
  out->reserve(matches.size());
  for (const auto& m : matches) out->push_back(static_cast<int>(m.first));
  std::sort(out->begin(), out->end());
}

const std::vector<Eigen::Vector3f>& KdTree::points() const { return impl_->pts; }

}  // namespace agrimap::maize
