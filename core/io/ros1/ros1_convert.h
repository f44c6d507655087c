// Conversions between ROS 1 messages (Debian's sensor_msgs, nav_msgs, tf2_msgs headers) and
// agrimap's model types. Internal to agrimap_io: only the bag reader and writer include it,
// so ROS headers stay out of the public ones.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sensor_msgs/NavSatFix.h>
#include <sensor_msgs/PointCloud2.h>

#include <cstddef>

#include "model/cloud.h"
#include "model/expected.h"
#include "model/laser_scan.h"
#include "model/odometry.h"
#include "model/transform_tree.h"

namespace agrimap::io::ros1 {

// Ranges are copied as they are (+inf, -inf and NaN kept: REP 117).
LaserScan from_ros(const sensor_msgs::LaserScan& msg);
// Any field layout with x y z (float32/float64/ints); intensity (or reflectance), ring (or
// laser_id), time / t [ns when integer] / time_sec + time_nsec become the point's fields, time
// relative to the earliest point; `label` and `plant_id` (or `instance`) fill the frame's
// labels and instances; a packed `rgb` / `rgba` field (PCL's 0x00RRGGBB in FLOAT32, UINT32 or
// INT32, count 1) fills rgb, and a field of either name in another layout is an error.
// Non-finite points are dropped, with their labels and colour, and counted in `dropped`.
Expected<PointCloudFrame> from_ros(const sensor_msgs::PointCloud2& msg, std::size_t* dropped);
Odometry from_ros(const nav_msgs::Odometry& msg);
Imu from_ros(const sensor_msgs::Imu& msg);
GnssFix from_ros(const sensor_msgs::NavSatFix& msg);
StampedTransform from_ros(const geometry_msgs::TransformStamped& msg);

sensor_msgs::LaserScan to_ros(const LaserScan& scan);
// Fields x y z intensity ring time (float32, uint16 ring) in the order of PointXYZIRT, then
// `label` (uint8) and `plant_id` (uint32) when the frame has one of them per point, then
// `rgb` (float32 holding 0x00RRGGBB) when it has colour (has_rgb()).
sensor_msgs::PointCloud2 to_ros(const PointCloudFrame& frame);
nav_msgs::Odometry to_ros(const Odometry& odometry);
geometry_msgs::TransformStamped to_ros(const StampedTransform& transform);

ros::Time to_ros_time(double stamp);  // [s]; negative stamps clamp to 0

}  // namespace agrimap::io::ros1
