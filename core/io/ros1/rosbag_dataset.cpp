#include "io/ros1/rosbag_dataset.h"

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <map>

#include "io/file_key.h"
#include "io/read_ahead.h"
#include "io/ros1/ros1_convert.h"
#include "pipeline/hash.h"

namespace agrimap::io {

struct RosBagDataset::Impl {
  struct Topic {
    StreamInfo info;
    std::string ros_type;
    std::vector<rosbag::MessageInstance> messages;  // index entries only, no data read
  };
  rosbag::Bag bag;
  std::vector<Topic> topics;         // sorted by name
  std::unique_ptr<ReadAhead> ahead;  // over `topics`, made by the first read()
  const Topic* find(const std::string& name) const {
    for (const auto& t : topics) {
      if (t.info.name == name) return &t;
    }
    return nullptr;
  }
};

std::string stream_type_for_ros_type(const std::string& ros_type) {
  static const std::map<std::string, std::string> kTypes = {
      {"sensor_msgs/LaserScan", "LaserScan"}, {"sensor_msgs/PointCloud2", "PointCloud2"},
      {"nav_msgs/Odometry", "Odometry"},      {"sensor_msgs/Imu", "Imu"},
      {"sensor_msgs/NavSatFix", "NavSatFix"}, {"tf2_msgs/TFMessage", "TF"}};
  auto it = kTypes.find(ros_type);
  return it == kTypes.end() ? ros_type : it->second;
}

bool is_static_tf_topic(const std::string& topic) {
  return topic.size() >= 7 && topic.compare(topic.size() - 7, 7, "_static") == 0;
}

RosBagDataset::RosBagDataset(std::string path)
    : Dataset(std::move(path)), impl_(std::make_unique<Impl>()) {}
RosBagDataset::~RosBagDataset() = default;

Expected<std::shared_ptr<Dataset>> RosBagDataset::open(const std::string& path) {
  auto hash = quick_file_key(path);
  if (!hash.ok()) return Error{hash.error()};
  std::shared_ptr<RosBagDataset> ds(new RosBagDataset(path));
  ds->content_key_ = *hash;
  try {
    auto& impl = *ds->impl_;
    impl.bag.open(path, rosbag::bagmode::Read);
    rosbag::View all(impl.bag);
    std::map<std::string, Impl::Topic> by_name;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      auto& t = by_name[c->topic];
      if (!t.ros_type.empty() && t.ros_type != c->datatype) {
        return Error{path + ": topic '" + c->topic + "' carries two types, " + t.ros_type +
                     " and " + c->datatype};
      }
      t.ros_type = c->datatype;
    }
    for (auto& [name, t] : by_name) {
      rosbag::View view(impl.bag, rosbag::TopicQuery(name));
      t.messages.reserve(view.size());
      for (const rosbag::MessageInstance& m : view) t.messages.push_back(m);
      t.info.name = name;
      t.info.type = stream_type_for_ros_type(t.ros_type);
      t.info.readable = t.info.type != t.ros_type;
      t.info.count = t.messages.size();
      if (!t.messages.empty()) {
        t.info.first_stamp = t.messages.front().getTime().toSec();
        t.info.last_stamp = t.messages.back().getTime().toSec();
      }
      impl.topics.push_back(std::move(t));
    }
  } catch (const std::exception& e) {
    return Error{path + ": not a readable ROS 1 bag (" + e.what() + ")"};
  } catch (...) {
    return Error{path + ": not a readable ROS 1 bag"};
  }
  return std::shared_ptr<Dataset>(ds);
}

std::vector<StreamInfo> RosBagDataset::streams() const {
  std::vector<StreamInfo> out;
  for (const auto& t : impl_->topics) out.push_back(t.info);
  return out;
}

std::string RosBagDataset::ros_type(const std::string& topic) const {
  const auto* t = impl_->find(topic);
  return t ? t->ros_type : std::string();
}

double RosBagDataset::stamp(const std::string& stream, std::size_t index) const {
  const auto* t = impl_->find(stream);
  if (!t || index >= t->messages.size()) return 0.0;
  return t->messages[index].getTime().toSec();
}

Expected<std::shared_ptr<const TransformTree>> RosBagDataset::transform_tree(
    pipeline::Context& ctx) {
  std::lock_guard<std::mutex> tree_lock(tree_mutex_);
  if (tree_) return tree_;
  auto tree = std::make_shared<TransformTree>();
  std::size_t total = 0, done = 0, rejected = 0;
  for (const auto& t : impl_->topics) total += t.info.type == "TF" ? t.messages.size() : 0;
  for (const auto& t : impl_->topics) {
    if (t.info.type != "TF") continue;
    const bool is_static = is_static_tf_topic(t.info.name);
    for (const auto& m : t.messages) {
      if (ctx.cancelled()) return Error{path() + ": cancelled while reading transforms"};
      std::lock_guard<std::mutex> lock(mutex_);
      try {
        auto msg = m.instantiate<tf2_msgs::TFMessage>();
        if (!msg) return Error{path() + ": topic '" + t.info.name + "' is not a TFMessage"};
        for (const auto& ts : msg->transforms) {
          if (!tree->add(ros1::from_ros(ts), is_static).ok()) ++rejected;
        }
      } catch (const std::exception& e) {
        ctx.warn(path() + ": skipped a corrupt message on '" + t.info.name + "': " + e.what());
      }
      ctx.progress(static_cast<double>(++done) / static_cast<double>(total), "transforms");
    }
  }
  if (rejected) ctx.warn(path() + ": rejected " + std::to_string(rejected) + " transforms");
  tree_ = tree;
  return tree_;
}

ReadAhead::Decoded RosBagDataset::decode(std::size_t topic, std::size_t index) const {
  const auto& t = impl_->topics[topic];
  const std::string where = path() + ": " + t.info.name + " #" + std::to_string(index);
  pipeline::Hasher h;
  h.add(content_key_).add(t.info.name).add(static_cast<std::uint64_t>(index));
  const std::uint64_t key = h.digest();
  const std::string& type = t.info.type;
  const rosbag::MessageInstance& m = t.messages[index];
  ReadAhead::Decoded out;
  auto wrong = [&]() {
    out.error = where + ": cannot decode " + m.getDataType() + " as " + type;
    return out;
  };
  try {
    if (type == "LaserScan") {
      auto msg = m.instantiate<sensor_msgs::LaserScan>();
      if (!msg) return wrong();
      out.product = pipeline::Product::make(ros1::from_ros(*msg), key);
    } else if (type == "PointCloud2") {
      auto msg = m.instantiate<sensor_msgs::PointCloud2>();
      if (!msg) return wrong();
      std::size_t dropped = 0;
      auto frame = ros1::from_ros(*msg, &dropped);
      if (!frame.ok()) {
        out.error = where + ": " + frame.error();
        return out;
      }
      out.product = pipeline::Product::make(std::move(*frame), key);
      if (dropped) {
        out.warnings.push_back(where + ": dropped " + std::to_string(dropped) +
                               " non-finite points");
      }
    } else if (type == "Odometry") {
      auto msg = m.instantiate<nav_msgs::Odometry>();
      if (!msg) return wrong();
      out.product = pipeline::Product::make(ros1::from_ros(*msg), key);
    } else if (type == "Imu") {
      auto msg = m.instantiate<sensor_msgs::Imu>();
      if (!msg) return wrong();
      out.product = pipeline::Product::make(ros1::from_ros(*msg), key);
    } else if (type == "NavSatFix") {
      auto msg = m.instantiate<sensor_msgs::NavSatFix>();
      if (!msg) return wrong();
      out.product = pipeline::Product::make(ros1::from_ros(*msg), key);
    } else {
      out.error = where + ": no decoder for " + t.ros_type;
    }
  } catch (const std::exception& e) {
    out.error = where + ": corrupt message (" + e.what() + ")";
  } catch (...) {
    out.error = where + ": corrupt message";
  }
  return out;
}

Expected<pipeline::Product> RosBagDataset::read(const std::string& stream, std::size_t index,
                                                pipeline::Context& ctx) {
  const auto* t = impl_->find(stream);
  if (!t) return Error{path() + ": no stream '" + stream + "'"};
  if (index >= t->messages.size()) {
    return Error{path() + ": no message " + std::to_string(index) + " on '" + stream + "' (" +
                 std::to_string(t->messages.size()) + " messages)"};
  }
  if (t->info.type == "TF") {
    auto tree = transform_tree(ctx);
    if (!tree.ok()) return Error{tree.error()};
    return pipeline::Product::make(**tree, content_key_);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (!impl_->ahead) {  // built on the first read: opening stays an index-only pass
    std::vector<std::vector<double>> stamps;
    std::vector<int> tie_rank;
    for (const auto& topic : impl_->topics) {
      // Equal stamps (common in simulated recordings): scans and clouds first, the order
      // write_ros1_bag stores them in. A chunk ends after the big message that filled it, so
      // the other order would switch chunks at every frame.
      const auto& type = topic.info.type;
      tie_rank.push_back(type == "LaserScan" || type == "PointCloud2" ? 0 : 1);
      auto& s = stamps.emplace_back();
      // TF is read by transform_tree(), other unreadable topics not at all: never decoded.
      if (topic.info.type == "TF" || !topic.info.readable) continue;
      s.reserve(topic.messages.size());
      for (const auto& m : topic.messages) s.push_back(m.getTime().toSec());
    }
    impl_->ahead = std::make_unique<ReadAhead>(
        stamps, [this](std::size_t s, std::size_t i) { return decode(s, i); }, ReadAheadOptions{},
        tie_rank);
  }
  if (!t->info.readable) return Error{decode(t - impl_->topics.data(), index).error};
  auto d = impl_->ahead->fetch(static_cast<std::size_t>(t - impl_->topics.data()), index);
  for (const auto& w : d.warnings) ctx.warn(w);
  if (!d.error.empty()) return Error{d.error};
  note_invalid_ranges(ctx, stream, index, d.product);
  return d.product;
}

}  // namespace agrimap::io
