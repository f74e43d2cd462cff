#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

namespace kitchensim::sim {

struct CameraSpec;  // sim/render/camera_sensor.h

/// The sensor's random numbers as a function of (frame seed, counter) alone, not a stream drawn
/// in raster order: pixel (u, v) of frame k gets the same noise whether the full frame or only a
/// window around it is exposed. The frame seed is CameraFrameSeed(episode seed, camera, k), the
/// counter is derived from the pixel's place in the full image.
namespace sensor_noise {

/// The n-th output of SplitMix64 seeded with `key` (Steele, Lea and Flood 2014), computed
/// directly: a 64-bit hash of (key, n) with full avalanche.
inline std::uint64_t CounterHash(std::uint64_t key, std::uint64_t n) {
  std::uint64_t z = key + (n + 1) * 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

/// A standard normal draw from 32 random bits: the normal quantile of the uniform
/// (bits + 1/2) / 2^32 in (0, 1), by linear interpolation in a table of 4096 quantiles (within
/// 2e-4 of the exact quantile), exactly (Wichura's AS 241, PPND7, relative error 1e-7) in the
/// outer 16 cells at each end, so that the tails reach 6.34 sigma. No rejection loop: the same
/// value for the same bits everywhere.
float StandardNormal(std::uint32_t bits);

/// StandardNormal of each of n words, z[i] = StandardNormal(bits[i]) to the bit, four at a time.
void StandardNormals(const std::uint32_t* bits, int n, float* z);

}  // namespace sensor_noise

/// The sensor model applied in one pass over a window of a rendered view: for each channel,
/// signal = 255 * exposure * radiance [DN], plus Gaussian noise of variance
/// shot_noise * signal + read_noise^2 (Poisson shot noise in its Gaussian approximation), clipped
/// and rounded to 8 bits, written in OpenCV's B, G, R order. Lens distortion is not applied here:
/// it is in the camera's rays (CameraRays), so a window's pixels carry it as the full frame's do.
///
/// @param radiance_rgb CV_32FC3 linear radiance in R, G, B order, the window's pixels only.
/// @param origin where the window's pixel (0, 0) lies in the full image [px].
/// @param image_width_px the full image's width: pixel (u, v) of the image draws its noise from
///        counter v * image_width_px + u, so a window's noise equals the full frame's there.
/// @param seed the frame's noise seed (CameraFrameSeed).
/// @return CV_8UC3 B, G, R, the size of radiance_rgb.
cv::Mat ExposeWindow(const cv::Mat& radiance_rgb, const CameraSpec& spec, std::uint64_t seed,
                     cv::Point origin, int image_width_px);

/// ExposeWindow on a whole image (origin (0, 0), the image's own width).
cv::Mat ExposeImage(const cv::Mat& radiance_rgb, const CameraSpec& spec, std::uint64_t seed);

}  // namespace kitchensim::sim
