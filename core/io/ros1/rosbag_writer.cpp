#include "io/ros1/rosbag_writer.h"

#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <functional>

#include "io/atomic_file.h"
#include "io/ros1/ros1_convert.h"

namespace agrimap::io {

Status write_ros1_bag(const std::string& path, const Ros1BagContent& content,
                      BagCompression compression) {
  // Messages in time order, so the chunks hold contiguous time ranges.
  struct Pending {
    double stamp;
    std::function<void(rosbag::Bag&)> write;
  };
  std::vector<Pending> pending;
  for (const auto& [topic, scans] : content.scans) {
    for (const auto& s : scans) {
      pending.push_back({s.stamp, [&topic = topic, &s](rosbag::Bag& b) {
                           b.write(topic, ros1::to_ros_time(s.stamp), ros1::to_ros(s));
                         }});
    }
  }
  for (const auto& [topic, clouds] : content.clouds) {
    for (const auto& c : clouds) {
      if (!c.cloud) return Error{path + ": a cloud on '" + topic + "' has no points array"};
      const std::size_t n = c.cloud->size();
      if ((!c.labels.empty() && c.labels.size() != n) ||
          (!c.instances.empty() && c.instances.size() != n)) {
        return Error{path + ": a cloud on '" + topic + "' has " + std::to_string(n) +
                     " points but " + std::to_string(c.labels.size()) + " labels and " +
                     std::to_string(c.instances.size()) + " plant ids"};
      }
      pending.push_back({c.stamp, [&topic = topic, &c](rosbag::Bag& b) {
                           b.write(topic, ros1::to_ros_time(c.stamp), ros1::to_ros(c));
                         }});
    }
  }
  for (const auto& [topic, odoms] : content.odometry) {
    for (const auto& o : odoms) {
      pending.push_back({o.stamp, [&topic = topic, &o](rosbag::Bag& b) {
                           b.write(topic, ros1::to_ros_time(o.stamp), ros1::to_ros(o));
                         }});
    }
  }
  for (const auto& t : content.tf) {
    pending.push_back({t.stamp, [&t](rosbag::Bag& b) {
                         tf2_msgs::TFMessage msg;
                         msg.transforms.push_back(ros1::to_ros(t));
                         b.write("/tf", ros1::to_ros_time(t.stamp), msg);
                       }});
  }
  if (!content.tf_static.empty()) {
    double first = content.tf_static.front().stamp;
    for (const auto& t : content.tf_static) first = std::min(first, t.stamp);
    pending.push_back({first, [&content, first](rosbag::Bag& b) {
                         tf2_msgs::TFMessage msg;
                         for (const auto& t : content.tf_static) {
                           msg.transforms.push_back(ros1::to_ros(t));
                         }
                         b.write("/tf_static", ros1::to_ros_time(first), msg);
                       }});
  }
  std::stable_sort(pending.begin(), pending.end(),
                   [](const Pending& a, const Pending& b) { return a.stamp < b.stamp; });
  return write_atomically(path, [&](const std::string& tmp) -> Status {
    try {
      rosbag::Bag bag;
      bag.open(tmp, rosbag::bagmode::Write);
      bag.setCompression(compression == BagCompression::kBz2   ? rosbag::compression::BZ2
                         : compression == BagCompression::kLz4 ? rosbag::compression::LZ4
                                                               : rosbag::compression::Uncompressed);
      for (const auto& p : pending) p.write(bag);
      bag.close();
    } catch (const std::exception& e) {
      return Error{path + ": cannot write the bag (" + e.what() + ")"};
    } catch (...) {
      return Error{path + ": cannot write the bag"};
    }
    return Status::Ok();
  });
}

}  // namespace agrimap::io
