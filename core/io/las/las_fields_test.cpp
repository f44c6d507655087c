// The LAS record fields a viewer colours by, decoded from a frame's kept records, against
// synthetic files whose every field has a value of its own (synthetic_las_test_util.h).
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "io/cloud/point_fields.h"
#include "io/io_test_util.h"
#include "io/las/las_reader.h"
#include "io/las/synthetic_las_test_util.h"

namespace agrimap::io {
namespace {

PointCloudFrame frame_of(const std::string& bytes, const std::string& name) {
  const std::string dir = test::temp_dir(name);
  auto data = read_las(test::write_bytes(dir + "/in.las", bytes));
  EXPECT_TRUE(data.ok()) << data.error();
  std::filesystem::remove_all(dir);
  return data.ok() ? data->frame : PointCloudFrame{};
}

std::vector<std::string> names(const PointCloudFrame& f) {
  std::vector<std::string> out;
  for (const auto& p : point_fields(f)) out.push_back(p.name);
  return out;
}

std::vector<float> values(const PointCloudFrame& f, const std::string& name) {
  auto v = point_field_values(f, name);
  EXPECT_TRUE(v.has_value()) << name;
  return v ? v->values : std::vector<float>{};
}

TEST(LasFields, ExtendedFormat8WithExtraBytes) {
  const PointCloudFrame f = frame_of(test::synthetic_las_14(), "las_fields_8");
  EXPECT_EQ(names(f), (std::vector<std::string>{
                          "return_number", "number_of_returns", "scan_angle", "user_data",
                          "point_source_id", "gps_time", "scanner_channel", "synthetic",
                          "key_point", "withheld", "overlap", "nir", "tree_id", "height"}));
  EXPECT_EQ(values(f, "return_number"), (std::vector<float>{1, 2, 3}));
  EXPECT_EQ(values(f, "number_of_returns"), (std::vector<float>{3, 3, 3}));
  const auto angle = values(f, "scan_angle");  // int16 in 0.006 deg: -1500, -500, 500
  ASSERT_EQ(angle.size(), 3u);
  EXPECT_NEAR(angle[0], -9.0, 1e-5);
  EXPECT_NEAR(angle[2], 3.0, 1e-5);
  EXPECT_EQ(values(f, "user_data"), (std::vector<float>{40, 41, 42}));
  EXPECT_EQ(values(f, "point_source_id"), (std::vector<float>{7, 8, 9}));
  EXPECT_EQ(values(f, "scanner_channel"), (std::vector<float>{0, 1, 2}));
  // Flags 0x0A: key-point and overlap set, synthetic and withheld not.
  EXPECT_EQ(values(f, "key_point"), (std::vector<float>{1, 1, 1}));
  EXPECT_EQ(values(f, "overlap"), (std::vector<float>{1, 1, 1}));
  EXPECT_EQ(values(f, "synthetic"), (std::vector<float>{0, 0, 0}));
  EXPECT_EQ(values(f, "nir"), (std::vector<float>{60000, 60001, 60002}));
  EXPECT_EQ(values(f, "tree_id"), (std::vector<float>{900, 901, 902}));
  EXPECT_EQ(values(f, "height"), (std::vector<float>{12.5f, 13.5f, 14.5f}));
  // GPS time 3.5e8 + 0.123456789 i: relative to the earliest, to the microsecond.
  const auto gps = point_field_values(f, "gps_time");
  ASSERT_TRUE(gps);
  EXPECT_DOUBLE_EQ(gps->origin, 3.5e8);
  EXPECT_NEAR(gps->values[1], 0.123456789, 1e-6);
  EXPECT_NEAR(gps->values[2], 0.246913578, 1e-6);
  EXPECT_EQ(gps->field.unit, "s");
  EXPECT_FALSE(point_field_values(f, "tree_height"));
  for (const auto& p : point_fields(f)) {
    const bool flag = p.name == "synthetic" || p.name == "key_point" || p.name == "withheld" ||
                      p.name == "overlap";
    EXPECT_EQ(p.record.flag(), flag) << p.name;
  }
}

TEST(LasFields, LegacyFormat1BitsAndOffsets) {
  const PointCloudFrame f = frame_of(test::synthetic_las_12_format1(), "las_fields_1");
  EXPECT_EQ(names(f), (std::vector<std::string>{"return_number", "number_of_returns", "scan_angle",
                                                "user_data", "point_source_id", "gps_time",
                                                "synthetic", "key_point", "withheld"}));
  EXPECT_EQ(values(f, "return_number"), (std::vector<float>{1, 1, 1}));
  EXPECT_EQ(values(f, "number_of_returns"), (std::vector<float>{2, 2, 2}));
  EXPECT_EQ(values(f, "scan_angle"), (std::vector<float>{-10, 0, 10}));  // int8 degrees
  EXPECT_EQ(values(f, "user_data"), (std::vector<float>{0, 1, 2}));
  EXPECT_EQ(values(f, "point_source_id"), (std::vector<float>{3, 4, 5}));
  EXPECT_EQ(values(f, "gps_time"), (std::vector<float>{0, 1000.25f, 2000.5f}));
  EXPECT_EQ(values(f, "synthetic"), (std::vector<float>{1, 0, 0}));  // class byte 0x20
  EXPECT_EQ(values(f, "withheld"), (std::vector<float>{0, 1, 0}));   // class byte 0x80
  EXPECT_EQ(f.labels, (std::vector<std::uint8_t>{2, 6, 31}));
}

TEST(LasFields, SurviveASubsetAndReadExtraBytesFromEvlrs) {
  const PointCloudFrame f = frame_of(test::synthetic_las_14(), "las_fields_subset");
  const PointCloudFrame s = subset_points(f, {2, 0});
  EXPECT_EQ(values(s, "tree_id"), (std::vector<float>{902, 900}));
  EXPECT_EQ(values(s, "point_source_id"), (std::vector<float>{9, 7}));
  // The same descriptors as a LAS 1.4 EVLR (kept in the trailer), no VLR in the header.
  auto records = std::make_shared<PointRecords>(*f.records);
  const std::uint32_t none = 0;
  std::memcpy(&records->header[100], &none, 4);
  const std::string spec =
      test::las_extra_descriptor("tree_id", 3) + test::las_extra_descriptor("height", 9);
  std::string evlr(60, '\0');
  std::memcpy(&evlr[2], "LASF_Spec", 9);
  test::las_put<std::uint16_t>(evlr, 18, 4);
  test::las_put<std::uint64_t>(evlr, 20, spec.size());
  records->trailer = evlr + spec;
  PointCloudFrame e = f;
  e.records = records;
  EXPECT_EQ(values(e, "height"), (std::vector<float>{12.5f, 13.5f, 14.5f}));
  records->trailer.clear();
  EXPECT_FALSE(point_field_values(e, "height")) << "no descriptors, no extra-bytes fields";
}

TEST(PointFields, PlantIdsAndLabelsOfASensorCloud) {
  PointCloudFrame f;
  auto cloud = std::make_shared<Cloud>();
  cloud->resize(3);
  f.cloud = cloud;
  f.instances = {4, 4, 9};
  f.labels = {1, 2, 1};
  EXPECT_EQ(names(f), (std::vector<std::string>{"plant_id", "label"}));
  EXPECT_EQ(values(f, "plant_id"), (std::vector<float>{4, 4, 9}));
  EXPECT_TRUE(point_fields(f)[0].categorical);
  f.instances.pop_back();  // a vector that does not match the cloud is no field
  EXPECT_EQ(names(f), (std::vector<std::string>{"label"}));
}

}  // namespace
}  // namespace agrimap::io
