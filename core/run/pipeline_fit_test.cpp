#include "run/pipeline_fit.h"

#include <gtest/gtest.h>

namespace agrimap::run {
namespace {

// A recording that only lists its streams.
class Listing : public io::Dataset {
 public:
  explicit Listing(std::vector<io::StreamInfo> s) : Dataset("rec.bag"), streams_(std::move(s)) {}
  std::string format() const override { return "listing"; }
  std::vector<io::StreamInfo> streams() const override { return streams_; }
  double stamp(const std::string&, std::size_t) const override { return 0.0; }
  Expected<pipeline::Product> read(const std::string&, std::size_t, pipeline::Context&) override {
    return Error{"not read"};
  }

 private:
  std::vector<io::StreamInfo> streams_;
};

std::shared_ptr<const pipeline::PipelineDef> def(const std::string& id,
                                                 std::vector<pipeline::InputSpec> inputs) {
  auto d = std::make_shared<pipeline::PipelineDef>();
  d->id = id;
  d->inputs = std::move(inputs);
  return d;
}

const std::vector<std::shared_ptr<const pipeline::PipelineDef>> kDefs{
    def("agrisim_greenhouse", {}),
    def("afpcp", {{"cloud", "PointCloud2", false, ""}, {"odom", "Odometry", true, ""}}),
    def("cartographer2d_scan", {{"scan", "LaserScan", false, ""}}),
    def("hector", {{"scan", "LaserScan", false, ""}}),
    def("cloud_preprocess", {{"cloud", "PointCloud2", false, ""}}),
};

io::StreamInfo stream(const std::string& name, const std::string& type, std::size_t count) {
  io::StreamInfo s;
  s.name = name;
  s.type = type;
  s.count = count;
  return s;
}

TEST(PipelineFit, GreysWhatCannotRunWithTheReason) {
  const Listing laser({stream("/scan", "LaserScan", 300)});
  EXPECT_TRUE(pipeline_fit(*kDefs[2], laser).runnable);
  const PipelineFit afpcp = pipeline_fit(*kDefs[1], laser);
  EXPECT_FALSE(afpcp.runnable);
  EXPECT_EQ(afpcp.reason, "needs a PointCloud2 stream for its input 'cloud'; rec.bag has none");
  EXPECT_FALSE(pipeline_fit(*kDefs[0], laser).runnable);  // simulators make their own data
  io::StreamInfo unreadable = stream("/scan", "LaserScan", 3);
  unreadable.readable = false;
  EXPECT_FALSE(pipeline_fit(*kDefs[2], Listing({unreadable})).runnable);
}

TEST(PipelineFit, PreselectsWhatSuitsTheRecording) {
  EXPECT_EQ(best_pipeline(kDefs, Listing({stream("/scan", "LaserScan", 300)})),
            "cartographer2d_scan");
  EXPECT_EQ(best_pipeline(kDefs, Listing({stream("cloud", "PointCloud2", 1)})), "cloud_preprocess");
  EXPECT_EQ(best_pipeline(kDefs, Listing({stream("/points", "PointCloud2", 400),
                                          stream("/odom", "Odometry", 2000)})),
            "afpcp");
  // Clouds without odometry: the first runnable one in the registry's order.
  EXPECT_EQ(best_pipeline(kDefs, Listing({stream("/points", "PointCloud2", 400)})), "afpcp");
  EXPECT_EQ(best_pipeline(kDefs, Listing({stream("/imu", "Imu", 400)})), "");
  // A preferred pipeline that is not installed: the first that runs.
  EXPECT_EQ(best_pipeline({kDefs[3]}, Listing({stream("/scan", "LaserScan", 3)})), "hector");
}

}  // namespace
}  // namespace agrimap::run
