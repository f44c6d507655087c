#include "io/ros2/ros2_dataset.h"

#include <algorithm>

#include "io/ros1/rosbag_dataset.h"
#include "io/ros2/ros2_messages.h"
#include "pipeline/hash.h"

namespace agrimap::io {

std::size_t Ros2Dataset::topic(const std::string& name, const std::string& ros_type,
                               const std::string& encoding) {
  for (std::size_t i = 0; i < topics_.size(); ++i) {
    if (topics_[i].info.name == name) return i;
  }
  Topic t;
  t.info.name = name;
  t.ros_type = ros_type;
  t.encoding = encoding;
  topics_.push_back(std::move(t));
  return topics_.size() - 1;
}

void Ros2Dataset::finish_index() {
  std::sort(topics_.begin(), topics_.end(),
            [](const Topic& x, const Topic& y) { return x.info.name < y.info.name; });
  for (auto& t : topics_) {
    std::stable_sort(t.entries.begin(), t.entries.end(),
                     [](const Entry& x, const Entry& y) { return x.stamp_ns < y.stamp_ns; });
    const std::string ros1 = ros2::ros1_type_name(t.ros_type);
    const std::string mapped = stream_type_for_ros_type(ros1);
    t.info.type = mapped == ros1 ? t.ros_type : mapped;
    t.info.readable = t.encoding == "cdr" && ros2::can_decode(t.ros_type);
    t.info.count = t.entries.size();
    if (!t.entries.empty()) {
      t.info.first_stamp = static_cast<double>(t.entries.front().stamp_ns) * 1e-9;
      t.info.last_stamp = static_cast<double>(t.entries.back().stamp_ns) * 1e-9;
    }
  }
}

const Ros2Dataset::Topic* Ros2Dataset::find(const std::string& name) const {
  for (const auto& t : topics_) {
    if (t.info.name == name) return &t;
  }
  return nullptr;
}

std::vector<StreamInfo> Ros2Dataset::streams() const {
  std::vector<StreamInfo> out;
  for (const auto& t : topics_) out.push_back(t.info);
  return out;
}

std::string Ros2Dataset::ros_type(const std::string& topic) const {
  const Topic* t = find(topic);
  return t ? t->ros_type : std::string();
}

double Ros2Dataset::stamp(const std::string& stream, std::size_t index) const {
  const Topic* t = find(stream);
  if (!t || index >= t->entries.size()) return 0.0;
  return static_cast<double>(t->entries[index].stamp_ns) * 1e-9;
}

Expected<std::string> Ros2Dataset::raw(const std::string& stream, std::size_t index) {
  const Topic* t = find(stream);
  if (!t) return Error{path() + ": no stream '" + stream + "'"};
  if (index >= t->entries.size()) {
    return Error{path() + ": no message " + std::to_string(index) + " on '" + stream + "' (" +
                 std::to_string(t->entries.size()) + " messages)"};
  }
  std::lock_guard<std::mutex> lock(mutex_);
  return fetch(*t, t->entries[index]);
}

Expected<std::shared_ptr<const TransformTree>> Ros2Dataset::transform_tree(pipeline::Context& ctx) {
  std::lock_guard<std::mutex> tree_lock(tree_mutex_);
  if (tree_) return tree_;
  auto tree = std::make_shared<TransformTree>();
  std::size_t total = 0, done = 0, rejected = 0;
  for (const auto& t : topics_) total += t.info.type == "TF" ? t.entries.size() : 0;
  for (const auto& t : topics_) {
    if (t.info.type != "TF") continue;
    if (t.encoding != "cdr") {
      return Error{path() + ": topic '" + t.info.name + "' is encoded as '" + t.encoding +
                   "', not CDR"};
    }
    const bool is_static = is_static_tf_topic(t.info.name);
    for (std::size_t i = 0; i < t.entries.size(); ++i) {
      if (ctx.cancelled()) return Error{path() + ": cancelled while reading transforms"};
      const std::string where = path() + ": " + t.info.name + " #" + std::to_string(i);
      auto bytes = [&] {
        std::lock_guard<std::mutex> lock(mutex_);
        return fetch(t, t.entries[i]);
      }();
      auto tfs = bytes.ok() ? ros2::decode_tf(reinterpret_cast<const std::uint8_t*>(bytes->data()),
                                              bytes->size(), where)
                            : Error{where + ": " + bytes.error()};
      if (!tfs.ok()) ctx.warn("skipped " + tfs.error());
      for (const auto& ts : tfs.ok() ? *tfs : std::vector<StampedTransform>{}) {
        if (!tree->add(ts, is_static).ok()) ++rejected;
      }
      ctx.progress(static_cast<double>(++done) / static_cast<double>(total), "transforms");
    }
  }
  if (rejected) ctx.warn(path() + ": rejected " + std::to_string(rejected) + " transforms");
  tree_ = tree;
  return tree_;
}

Expected<pipeline::Product> Ros2Dataset::read(const std::string& stream, std::size_t index,
                                              pipeline::Context& ctx) {
  auto bytes = raw(stream, index);
  if (!bytes.ok()) return Error{bytes.error()};
  const Topic* t = find(stream);
  const std::string where = path() + ": " + stream + " #" + std::to_string(index);
  if (!t->info.readable) {
    return Error{where + ": no decoder for " + t->ros_type + " (" + t->encoding + ")"};
  }
  if (t->info.type == "TF") {
    auto tree = transform_tree(ctx);
    if (!tree.ok()) return Error{tree.error()};
    return pipeline::Product::make(**tree, content_key_);
  }
  pipeline::Hasher h;
  h.add(content_key_).add(stream).add(static_cast<std::uint64_t>(index));
  auto product = ros2::decode(t->ros_type, reinterpret_cast<const std::uint8_t*>(bytes->data()),
                              bytes->size(), h.digest(), where, ctx);
  if (product.ok()) note_invalid_ranges(ctx, stream, index, *product);
  return product;
}

}  // namespace agrimap::io
