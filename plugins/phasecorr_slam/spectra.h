// The spectra a phase correlation multiplies (Sec. 3.3.2): each scan's images windowed and
// transformed once (fft.h) and kept with the scan, so that a registration transforms the
// current scan's images only, the reference's having been transformed when it was current.
#pragma once

#include <array>
#include <opencv2/core.hpp>

#include "config.h"

namespace agrimap::phasecorr {

struct ScanImages;

// The DFT (fft.h's half spectrum) of `image` with its border of `crop` px zeroed and, when
// `hanning`, multiplied by a Hanning window (cv::createHanningWindow).
cv::Mat spectrum_of(const cv::Mat& image, int crop, bool hanning);

// The rotation image's spectra: the whole image ([1] empty), or with RotationMethod::kSides
// each half of its rows ([0] the first, [1] the second) with the other half zeroed.
std::array<cv::Mat, 2> rotation_spectra(const cv::Mat& rotation, RotationMethod method,
                                        bool hanning);

// A scan's spectra. The current scan's translation image is correlated with its border
// cropped, the reference's uncropped; when the border is blank (a 4 m scan in the paper's
// 1024 px at 0.01 m, 100 px crop) both are one transform, else the uncropped one is made only
// for a scan that becomes the reference (with_reference).
struct ScanSpectra {
  cv::Mat translation;  // uncropped: as the reference
  cv::Mat cropped;      // as the current scan
  std::array<cv::Mat, 2> rotation;
};

// The spectra of `scan` as the current scan (cropped and rotation).
ScanSpectra current_spectra(const ScanImages& scan, const ImageOptions& images,
                            const CorrelationOptions& options);
// `spectra` (of `scan`) with the uncropped translation spectrum it needs as the reference.
ScanSpectra with_reference(ScanSpectra spectra, const ScanImages& scan,
                           const CorrelationOptions& options);

// The normalised cross-power spectrum's inverse (real, `size`, peak at minus the shift of
// `current` against `reference`, periodic) of two spectra_of()'s. In a buffer of this thread:
// valid until its next phase_surface() of that size.
const cv::Mat& phase_surface(const cv::Mat& reference, const cv::Mat& current, cv::Size size);

}  // namespace agrimap::phasecorr
