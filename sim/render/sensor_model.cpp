#include "sim/render/sensor_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/core/hal/intrin.hpp>
#include <vector>

#include "sim/render/camera_sensor.h"

namespace kitchensim::sim {
namespace sensor_noise {
namespace {

// AS 241 PPND7 (Wichura 1988, Applied Statistics 37(3)): a rational approximation in q for
// |q| <= 0.425, and in sqrt(-log(tail)) beyond; relative error about 1e-7.
double Ppnd7(double p) {
  const double q = p - 0.5;
  if (std::abs(q) <= 0.425) {
    const double r = 0.180625 - q * q;
    return q * (((59.109374720 * r + 159.29113202) * r + 50.434271938) * r + 3.3871327179) /
           (((67.187563600 * r + 78.757757664) * r + 17.895169469) * r + 1.0);
  }
  double r = std::sqrt(-std::log(q < 0.0 ? p : 1.0 - p));
  double z;
  if (r <= 5.0) {
    r -= 1.6;
    z = (((0.17023821103 * r + 1.3067284816) * r + 2.7568153900) * r + 1.4234372777) /
        ((0.12021132975 * r + 0.73700164250) * r + 1.0);
  } else {
    r -= 5.0;
    z = (((0.017337203997 * r + 0.42868294337) * r + 3.0812263860) * r + 6.6579051150) /
        ((0.012258202635 * r + 0.24197894225) * r + 1.0);
  }
  return q < 0.0 ? -z : z;
}

// The quantile at p = i / 4096, i = 1 .. 4095, for linear interpolation in between: 16 KB,
// resident in L1 while a frame is exposed. Immutable once built.
constexpr int kTableBits = 12;
constexpr int kTableSize = 1 << kTableBits;
constexpr int kExactTail = 16;  // table cells at each end evaluated exactly (0.8 % of draws)

const std::array<float, kTableSize + 1>& QuantileTable() {
  static const std::array<float, kTableSize + 1> table = [] {
    std::array<float, kTableSize + 1> t{};
    for (int i = 1; i < kTableSize; ++i) t[i] = static_cast<float>(Ppnd7(double(i) / kTableSize));
    return t;
  }();
  return table;
}

bool InTail(std::uint32_t cell) { return cell < kExactTail || cell >= kTableSize - kExactTail; }

float TailNormal(std::uint32_t bits) {
  return static_cast<float>(Ppnd7((static_cast<double>(bits) + 0.5) * 0x1.0p-32));
}

}  // namespace

float StandardNormal(std::uint32_t bits) {
  const std::uint32_t cell = bits >> (32 - kTableBits);
  if (InTail(cell)) return TailNormal(bits);
  const std::array<float, kTableSize + 1>& t = QuantileTable();
  const float fraction =
      (static_cast<float>(bits & ((1u << (32 - kTableBits)) - 1)) + 0.5f) * 0x1.0p-20f;
  return t[cell] + (t[cell + 1] - t[cell]) * fraction;
}

void StandardNormals(const std::uint32_t* bits, int n, float* z) {
  using cv::v_float32x4;
  using cv::v_int32x4;
  const float* t = QuantileTable().data();
  const v_int32x4 fraction_mask = cv::v_setall_s32((1 << (32 - kTableBits)) - 1);
  // a tail cell is below kExactTail or above the last inner one
  const v_int32x4 first_inner = cv::v_setall_s32(kExactTail);
  const v_int32x4 last_inner = cv::v_setall_s32(kTableSize - kExactTail - 1);
  const v_float32x4 half = cv::v_setall_f32(0.5f), scale = cv::v_setall_f32(0x1.0p-20f);
  int j = 0;
  for (; j + 4 <= n; j += 4) {
    const v_int32x4 b = cv::v_reinterpret_as_s32(cv::v_load(bits + j));
    const v_float32x4 fraction = (cv::v_cvt_f32(b & fraction_mask) + half) * scale;
    alignas(16) float lo[4], hi[4];
    for (int q = 0; q < 4; ++q) {
      const std::uint32_t cell = bits[j + q] >> (32 - kTableBits);
      lo[q] = t[cell];
      hi[q] = t[cell + 1];
    }
    const v_float32x4 t0 = cv::v_load(lo);
    cv::v_store(z + j, t0 + (cv::v_load(hi) - t0) * fraction);
    const v_int32x4 cell =
        cv::v_reinterpret_as_s32(cv::v_reinterpret_as_u32(b) >> (32 - kTableBits));
    if (cv::v_check_any((cell < first_inner) | (cell > last_inner))) {
      for (int q = 0; q < 4; ++q) {
        if (InTail(bits[j + q] >> (32 - kTableBits))) z[j + q] = TailNormal(bits[j + q]);
      }
    }
  }
  for (; j < n; ++j) z[j] = StandardNormal(bits[j]);
}

}  // namespace sensor_noise

namespace {

// The arithmetic of the sensor model on n floats (n a multiple of 16, B, G, R interleaved):
// vectorised, and the same for every pixel wherever it lies in a row, so that a window's pixels
// are the full frame's whatever the compiler does with scalar code.
void ExposeRow(const float* radiance, const float* noise, int n, float gain, float shot,
               float read2, uchar* out) {
  using cv::v_float32x4;
  const v_float32x4 g = cv::v_setall_f32(gain), k = cv::v_setall_f32(shot),
                    r2 = cv::v_setall_f32(read2), zero = cv::v_setzero_f32();
  for (int j = 0; j < n; j += 16) {
    cv::v_int32x4 dn[4];
    for (int q = 0; q < 4; ++q) {
      const v_float32x4 signal = g * cv::v_load(radiance + j + 4 * q);
      const v_float32x4 sigma = cv::v_sqrt(cv::v_max(signal, zero) * k + r2);
      dn[q] = cv::v_round(signal + sigma * cv::v_load(noise + j + 4 * q));
    }
    // rounded to nearest, clipped to 0 .. 255 as cv::saturate_cast does
    cv::v_store(out + j, cv::v_pack_u(cv::v_pack(dn[0], dn[1]), cv::v_pack(dn[2], dn[3])));
  }
}

}  // namespace

cv::Mat ExposeWindow(const cv::Mat& radiance_rgb, const CameraSpec& spec, std::uint64_t seed,
                     cv::Point origin, int image_width_px) {
  CV_Assert(radiance_rgb.type() == CV_32FC3);
  CV_Assert(origin.x >= 0 && origin.y >= 0 && origin.x + radiance_rgb.cols <= image_width_px);
  const float gain = static_cast<float>(255.0 * spec.exposure);
  const float shot = static_cast<float>(spec.shot_noise);
  const float read2 = static_cast<float>(spec.read_noise * spec.read_noise);
  const int w = radiance_rgb.cols;
  const int n = (3 * w + 15) / 16 * 16;  // padded to whole vectors
  // padding words draw from the table's middle, not its exact tails
  std::vector<std::uint32_t> bits_bgr(n, 0x80000000u);
  std::vector<float> radiance_bgr(n, 0.0f), noise_bgr(n, 0.0f);
  std::vector<uchar> row_bgr(n);
  cv::Mat bgr(radiance_rgb.size(), CV_8UC3);
  // one pass over the image, a row at a time: each pixel's random words from its place in the
  // full image (two hashes give four 32-bit words, three of them used) and its radiance, both in
  // B, G, R order, then the normal draws and the arithmetic on the whole row
  for (int v = 0; v < radiance_rgb.rows; ++v) {
    const float* radiance = radiance_rgb.ptr<float>(v);
    const std::uint64_t row =
        static_cast<std::uint64_t>(origin.y + v) * static_cast<std::uint64_t>(image_width_px) +
        static_cast<std::uint64_t>(origin.x);
    for (int u = 0; u < w; ++u) {
      const std::uint64_t counter = 2 * (row + static_cast<std::uint64_t>(u));
      const std::uint64_t h0 = sensor_noise::CounterHash(seed, counter);
      const std::uint64_t h1 = sensor_noise::CounterHash(seed, counter + 1);
      std::uint32_t* b = &bits_bgr[3 * u];
      b[2] = static_cast<std::uint32_t>(h0);        // R
      b[1] = static_cast<std::uint32_t>(h0 >> 32);  // G
      b[0] = static_cast<std::uint32_t>(h1);        // B
      for (int c = 0; c < 3; ++c) radiance_bgr[3 * u + 2 - c] = radiance[3 * u + c];
    }
    sensor_noise::StandardNormals(bits_bgr.data(), n, noise_bgr.data());
    ExposeRow(radiance_bgr.data(), noise_bgr.data(), n, gain, shot, read2, row_bgr.data());
    std::copy(row_bgr.begin(), row_bgr.begin() + 3 * w, bgr.ptr<uchar>(v));
  }
  return bgr;
}

cv::Mat ExposeImage(const cv::Mat& radiance_rgb, const CameraSpec& spec, std::uint64_t seed) {
  return ExposeWindow(radiance_rgb, spec, seed, {0, 0}, radiance_rgb.cols);
}

}  // namespace kitchensim::sim
