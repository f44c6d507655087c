// What one registration costs and where the time goes (issue 16's speed aim: 200 scans/s at the
// paper's 1024 px). Times, on the calling thread: register_scan() as the pipeline calls it (the
// reference's spectra kept from when it was the current scan, the current scan's images
// transformed once) and transforming both scans; the 1024^2 DFT by cv::dft (complex output,
// CCS packed, the inverse) and by FFTW (r2c / c2r, plans made once with FFTW_ESTIMATE,
// FFTW_MEASURE and FFTW_PATIENT; the registration uses FFTW_MEASURE, fft.h); the parts of a
// correlation. Each is printed against the pipeline's register_scan at 1024 px of the same run.
// Run it on one core: taskset -c 1 build/bench/phasecorr_fft_bench
#include <fftw3.h>

#include <chrono>
#include <cstdio>
#include <opencv2/core.hpp>

#include "fft.h"
#include "registration.h"
#include "scan_filter.h"
#include "scan_images.h"
#include "spectra.h"
#include "test_rows.h"

namespace pc = agrimap::phasecorr;

namespace {

using Clock = std::chrono::steady_clock;

// Mean wall time [ms] of `fn` over enough repetitions for ~0.5 s (at least 3).
template <typename Fn>
double time_ms(Fn fn) {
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
  pc::ScanSpectra reference;  // a's, as the pipeline keeps them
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
  p.reference = pc::with_reference(pc::current_spectra(p.a, p.o.images, p.o.correlation), p.a,
                                   p.o.correlation);
  return p;
}

// register_scan() of the pair as the pipeline calls it: the current scan's spectra made here.
double pipeline_ms(const Pair& p) {
  return time_ms([&] {
    const pc::ScanSpectra current = pc::current_spectra(p.b, p.o.images, p.o.correlation);
    pc::register_scan(p.reference, p.b, current, p.o.images, p.o.correlation);
  });
}

// FFTW r2c and c2r of an n x n image with plans made once by `flags`: planning [s], r2c, c2r [ms].
void fftw_times(int n, unsigned flags, double out[3]) {
  float* real = fftwf_alloc_real(static_cast<std::size_t>(n) * n);
  fftwf_complex* half = fftwf_alloc_complex(static_cast<std::size_t>(n) * (n / 2 + 1));
  const auto t0 = Clock::now();
  fftwf_plan f = fftwf_plan_dft_r2c_2d(n, n, real, half, flags);
  fftwf_plan b = fftwf_plan_dft_c2r_2d(n, n, half, real, flags);
  out[0] = std::chrono::duration<double>(Clock::now() - t0).count();
  cv::Mat noise(n, n, CV_32F, real);
  cv::randu(noise, 0.0f, 1.0f);
  out[1] = time_ms([&] { fftwf_execute(f); });
  out[2] = time_ms([&] { fftwf_execute(b); });  // c2r overwrites its input: timing only
  fftwf_destroy_plan(f);
  fftwf_destroy_plan(b);
  fftwf_free(real);
  fftwf_free(half);
}

}  // namespace

int main() {
  cv::setNumThreads(1);
  const Pair p = scan_pair(1024, 0.01), p512 = scan_pair(512, 0.02);
  const double base = pipeline_ms(p);
  std::printf("| what | ms | x of register_scan at 1024 px |\n|---|---:|---:|\n");
  auto row = [&](const char* what, double ms) {
    std::printf("| %s | %.3f | %.3f |\n", what, ms, ms / base);
  };
  row("register_scan 1024 px, as the pipeline calls it (baseline)", base);
  row("register_scan 1024 px, transforming both scans",
      time_ms([&] { pc::register_scan(p.a, p.b, p.o.images, p.o.correlation); }));
  row("register_scan 512 px, as the pipeline calls it", pipeline_ms(p512));
  row("register_scan 512 px, transforming both scans",
      time_ms([&] { pc::register_scan(p512.a, p512.b, p512.o.images, p512.o.correlation); }));

  const cv::Mat& image = p.a.translation;
  cv::Mat ccs, complex, back;
  row("cv::dft 1024^2, complex output",
      time_ms([&] { cv::dft(image, complex, cv::DFT_COMPLEX_OUTPUT); }));
  row("cv::dft 1024^2, CCS packed", time_ms([&] { cv::dft(image, ccs); }));
  row("cv::idft 1024^2, CCS to real",
      time_ms([&] { cv::idft(ccs, back, cv::DFT_REAL_OUTPUT | cv::DFT_SCALE); }));
  const struct {
    const char* name;
    unsigned flags;
  } planners[] = {{"FFTW_ESTIMATE", FFTW_ESTIMATE},
                  {"FFTW_MEASURE", FFTW_MEASURE},
                  {"FFTW_PATIENT", FFTW_PATIENT}};
  for (const auto& planner : planners) {
    double t[3];
    fftw_times(1024, planner.flags, t);
    char what[96];
    std::snprintf(what, sizeof what, "FFTW r2c 1024^2, %s (planned once in %.1f s)", planner.name,
                  t[0]);
    row(what, t[1]);
    std::snprintf(what, sizeof what, "FFTW c2r 1024^2, %s", planner.name);
    row(what, t[2]);
  }

  // The parts of the 1024 px translation correlation as register_scan runs them.
  const cv::Mat& fa = p.reference.translation;
  const cv::Mat fb = pc::spectrum_of(p.b.translation, p.o.correlation.crop, true);
  const double forward = time_ms([&] { pc::forward_dft(image); });
  cv::Mat spectrum = fa.clone(), surface(image.size(), CV_32F);
  const double inverse = time_ms([&] {
    fa.copyTo(spectrum);  // c2r overwrites it
    pc::inverse_dft(spectrum, surface);
  });
  row("floor: forward_dft + inverse_dft 1024^2 (fft.h)", forward + inverse);
  row("spectrum_of 1024^2 (crop, window, forward_dft)",
      time_ms([&] { pc::spectrum_of(p.b.translation, p.o.correlation.crop, true); }));
  row("phase_surface 1024^2 (cross-power, normalised, inverse_dft)",
      time_ms([&] { pc::phase_surface(fa, fb, image.size()); }));
  row("correlate_spectra 1024^2 (phase_surface + peak)",
      time_ms([&] { pc::correlate_spectra(fa, fb, image.size()); }));
  row("current_spectra 1024 px (translation + rotation 270^2)",
      time_ms([&] { pc::current_spectra(p.b, p.o.images, p.o.correlation); }));
  row("correlate() rotation 270^2 (both transformed)",
      time_ms([&] { pc::correlate(p.a.rotation, p.b.rotation, 0, true); }));
  row("translation_image + rotation_image 1024 px", time_ms([&] {
        pc::translation_image(p.a.points, p.o.images);
        pc::rotation_image(p.a.points, p.o.images);
      }));
  return 0;
}
