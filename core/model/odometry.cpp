#include "model/odometry.h"

namespace agrimap {

std::size_t product_bytes(const Odometry& o) {
  return sizeof(Odometry) + o.frame_id.size() + o.child_frame_id.size();
}
std::size_t product_bytes(const Imu& imu) { return sizeof(Imu) + imu.frame_id.size(); }
std::size_t product_bytes(const GnssFix& fix) { return sizeof(GnssFix) + fix.frame_id.size(); }

}  // namespace agrimap
