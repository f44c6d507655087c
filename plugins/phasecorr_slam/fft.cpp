#include "fft.h"

#include <fftw3.h>

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>

namespace agrimap::phasecorr {
namespace {

struct Plans {
  fftwf_plan forward = nullptr, inverse = nullptr;
};

// The plans of one image size, made on first use and kept for the process. They are made on
// FFTW's own (aligned) arrays and run on ours by the new-array functions, which need the same
// alignment: see aligned().
const Plans& plans_for(cv::Size size) {
  static std::mutex mutex;
  static std::map<std::pair<int, int>, Plans> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  Plans& p = cache[{size.height, size.width}];
  if (!p.forward) {
    float* real = fftwf_alloc_real(static_cast<std::size_t>(size.area()));
    fftwf_complex* half =
        fftwf_alloc_complex(static_cast<std::size_t>(size.height) * (size.width / 2 + 1));
    p.forward = fftwf_plan_dft_r2c_2d(size.height, size.width, real, half, FFTW_ESTIMATE);
    p.inverse = fftwf_plan_dft_c2r_2d(size.height, size.width, half, real, FFTW_ESTIMATE);
    fftwf_free(real);
    fftwf_free(half);
    if (!p.forward || !p.inverse) {
      throw std::runtime_error("FFTW could not plan a " + std::to_string(size.width) + " x " +
                               std::to_string(size.height) + " transform");
    }
  }
  return p;
}

// `m` itself when FFTW can run on its data (continuous, SIMD-aligned as cv::Mat's allocator
// makes it), else a copy that can.
cv::Mat aligned(const cv::Mat& m) {
  const bool ok = m.isContinuous() && fftwf_alignment_of(reinterpret_cast<float*>(m.data)) == 0;
  return ok ? m : m.clone();
}

}  // namespace

cv::Mat forward_dft(const cv::Mat& image) {
  CV_Assert(image.type() == CV_32F && !image.empty());
  const cv::Mat in = aligned(image);
  cv::Mat out(image.rows, image.cols / 2 + 1, CV_32FC2);
  fftwf_execute_dft_r2c(plans_for(image.size()).forward, reinterpret_cast<float*>(in.data),
                        reinterpret_cast<fftwf_complex*>(out.data));
  return out;
}

void inverse_dft(cv::Mat& spectrum, cv::Mat& image) {
  CV_Assert(image.type() == CV_32F && spectrum.type() == CV_32FC2 && spectrum.rows == image.rows &&
            spectrum.cols == image.cols / 2 + 1);
  spectrum = aligned(spectrum);
  if (!image.isContinuous() || fftwf_alignment_of(reinterpret_cast<float*>(image.data)) != 0) {
    image = cv::Mat(image.size(), CV_32F);
  }
  fftwf_execute_dft_c2r(plans_for(image.size()).inverse,
                        reinterpret_cast<fftwf_complex*>(spectrum.data),
                        reinterpret_cast<float*>(image.data));
}

}  // namespace agrimap::phasecorr
