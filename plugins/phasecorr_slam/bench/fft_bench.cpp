// What one phase correlation costs and where the time goes (issue 16's speed aim: 200 scans/s
// at the paper's 1024 px). Times, on the calling thread, cv::dft of an N x N real image as the
// registration calls it (complex output), packed (CCS, half the output) and at
// cv::getOptimalDFTSize, the whole correlate() and register_scan() of a scan pair, for the
// paper's 1024 px and our 512 px, and prints each against the 512 px register_scan measured in
// the same run. Run it on one core: taskset -c 0 build/bench/phasecorr_fft_bench
#include <chrono>
#include <cstdio>
#include <opencv2/core.hpp>

#include "registration.h"
#include "scan_filter.h"
#include "scan_images.h"
#include "test_rows.h"

namespace pc = agrimap::phasecorr;

namespace {

// Mean wall time [ms] of `fn` over enough repetitions for ~0.5 s (at least 3).
template <typename Fn>
double time_ms(Fn fn) {
  using Clock = std::chrono::steady_clock;
  fn();  // warm-up: plans, thread-local windows
  int n = 0;
  const auto t0 = Clock::now();
  double elapsed = 0;
  while (n < 3 || elapsed < 0.5) {
    fn();
    ++n;
    elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return 1e3 * elapsed / n;
}

struct Pair {
  pc::ScanImages a, b;
  pc::RegistrationOptions o;
};

Pair scan_pair(int size, double cell) {
  Pair p;
  p.o.images.translation_size = size;
  p.o.images.cell_size = cell;
  p.o.correlation.crop = size / 10;
  for (auto* s : {&p.a, &p.b}) {
    const agrimap::Pose2 at = s == &p.a ? agrimap::Pose2{0, 0, 0} : agrimap::Pose2{0.033, 0, 0.005};
    s->points = pc::scan_points(pc::testing::scan_of_rows(at));
    s->translation = pc::translation_image(s->points, p.o.images);
    s->rotation = pc::rotation_image(s->points, p.o.images);
  }
  return p;
}

}  // namespace

int main() {
  cv::setNumThreads(1);
  const Pair p512 = scan_pair(512, 0.02);
  const double base =
      time_ms([&] { pc::register_scan(p512.a, p512.b, p512.o.images, p512.o.correlation); });
  std::printf("| what | ms | x of register_scan at 512 px |\n|---|---:|---:|\n");
  auto row = [&](const char* what, double ms) {
    std::printf("| %s | %.2f | %.2f |\n", what, ms, ms / base);
  };
  row("register_scan, 512 px (baseline)", base);
  for (int n : {512, 1024}) {
    const Pair p = scan_pair(n, n == 512 ? 0.02 : 0.01);
    cv::Mat out;
    char what[96];
    std::snprintf(what, sizeof what, "cv::dft %d^2, complex output (as used)", n);
    row(what, time_ms([&] { cv::dft(p.a.translation, out, cv::DFT_COMPLEX_OUTPUT); }));
    std::snprintf(what, sizeof what, "cv::dft %d^2, CCS packed", n);
    row(what, time_ms([&] { cv::dft(p.a.translation, out); }));
    const int opt = cv::getOptimalDFTSize(n + 1);  // the next size OpenCV likes above n
    std::snprintf(what, sizeof what, "cv::dft %d^2 (getOptimalDFTSize(%d)), CCS", opt, n + 1);
    const cv::Mat big = cv::Mat::zeros(opt, opt, CV_32F);
    row(what, time_ms([&] { cv::dft(big, out); }));
    std::snprintf(what, sizeof what, "correlate() translation %d^2 (2 dft + idft)", n);
    row(what, time_ms([&] {
          pc::correlate(p.a.translation, p.b.translation, p.o.correlation.crop, true);
        }));
    std::snprintf(what, sizeof what, "register_scan %d px (rotation 270^2 + translation)", n);
    row(what, time_ms([&] { pc::register_scan(p.a, p.b, p.o.images, p.o.correlation); }));
  }
  const Pair p = scan_pair(1024, 0.01);
  row("correlate() rotation 270^2",
      time_ms([&] { pc::correlate(p.a.rotation, p.b.rotation, 0, true); }));
  row("translation_image + rotation_image 1024 px", time_ms([&] {
        pc::translation_image(p.a.points, p.o.images);
        pc::rotation_image(p.a.points, p.o.images);
      }));
  return 0;
}
