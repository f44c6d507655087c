// Real 2D DFTs of the phase correlation by FFTW (single precision, r2c / c2r). FFTW rather than
// cv::dft: on a 1024^2 image a forward plus an inverse transform costs ~3.5 ms here against
// ~19 ms with OpenCV's (bench/fft_bench.cpp, docs/benchmarks/phasecorr.md "Speed on one core").
// A plan is made once per image size and shared by every thread (FFTW's planner is serialised,
// its execution is thread-safe). FFTW_ESTIMATE, not FFTW_MEASURE: a measured plan is chosen by
// timing, so two runs can get different plans, whose rounding differs, and a registration's
// near-tie peaks then make two runs of the same recording end in different places.
#pragma once

#include <opencv2/core.hpp>

namespace agrimap::phasecorr {

// The half spectrum of a real CV_32F image: rows x (cols / 2 + 1), CV_32FC2 (FFTW's layout; the
// other half is the complex conjugate).
cv::Mat forward_dft(const cv::Mat& image);

// The real image of a half spectrum into `image` (its size and CV_32F; reallocated only when it
// is not), unscaled: image.total() times the inverse DFT. Overwrites `spectrum`.
void inverse_dft(cv::Mat& spectrum, cv::Mat& image);

}  // namespace agrimap::phasecorr
