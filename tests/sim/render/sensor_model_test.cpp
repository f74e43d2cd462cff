#include "sim/render/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "sim/render/camera_config.h"
#include "sim/render/camera_sensor.h"

namespace kitchensim::sim {
namespace {

// The standard normal's CDF.
double Phi(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

TEST(SensorNoiseTest, StandardNormalIsTheNormalQuantileOfItsUniform) {
  // the table's interpolation is within 2e-4 of the exact quantile, AS 241 PPND7 in the tails
  // within about 1e-7 (relative); an error dz in z is dz * density(z) in probability. Covers
  // both tails down to the smallest uniform 2^-33 and the cells' edges.
  std::vector<std::uint32_t> bits = {0u,          1u,          1000u,       0xffffffffu,
                                     0xfffffc17u, 0x80000000u, 0x00fffffu,  0x0100000u,
                                     0x00ffffffu, 0x01000000u, 0xfeffffffu, 0xff000000u};
  for (std::uint64_t k = 0; k < 4000; ++k) {
    bits.push_back(static_cast<std::uint32_t>(sensor_noise::CounterHash(17, k)));
  }
  for (const std::uint32_t b : bits) {
    const double p = (b + 0.5) * 0x1.0p-32;
    const double z = sensor_noise::StandardNormal(b);
    const double density = std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI);
    EXPECT_NEAR(Phi(z), p, 2e-4 * density) << b;
  }
  EXPECT_NEAR(sensor_noise::StandardNormal(0u), -6.34, 0.01);  // the quantile of 2^-33
  EXPECT_NEAR(sensor_noise::StandardNormal(0x7fffffffu), -sensor_noise::StandardNormal(0x80000000u),
              1e-6);  // symmetric about p = 1/2
}

TEST(SensorNoiseTest, DrawsFourAtATimeAreTheScalarDrawsToTheBit) {
  // every cell's first and last word (the exact tails' edges among them), then hashed words;
  // an odd count so that the last draws are not a whole vector
  std::vector<std::uint32_t> bits;
  for (std::uint32_t cell = 0; cell < 4096; ++cell) {
    bits.push_back(cell << 20);
    bits.push_back((cell << 20) | 0xfffffu);
  }
  for (std::uint64_t k = 0; k < 20001; ++k) {
    bits.push_back(static_cast<std::uint32_t>(sensor_noise::CounterHash(5, k)));
  }
  std::vector<float> z(bits.size());
  sensor_noise::StandardNormals(bits.data(), static_cast<int>(bits.size()), z.data());
  for (std::size_t i = 0; i < bits.size(); ++i) {
    const float scalar = sensor_noise::StandardNormal(bits[i]);
    ASSERT_EQ(std::memcmp(&z[i], &scalar, sizeof(float)), 0) << bits[i];
  }
}

TEST(SensorNoiseTest, DrawsAreStandardNormalAndUncorrelatedAcrossPixelsAndFrames) {
  // adjacent counters (neighbouring pixels) and adjacent frame seeds: the sample correlation of
  // N independent pairs has standard deviation 1 / sqrt(N); 4 of them is a bound that a
  // correlated generator fails and a good one passes with probability 1 - 6e-5
  const int n = 100000;
  double sum = 0, sum2 = 0, next = 0, frame = 0;
  for (int i = 0; i < n; ++i) {
    const auto draw = [](std::uint64_t seed, std::uint64_t k) {
      return sensor_noise::StandardNormal(
          static_cast<std::uint32_t>(sensor_noise::CounterHash(seed, k)));
    };
    const double z = draw(CameraFrameSeed(1, "head_left", 0), i);
    sum += z;
    sum2 += z * z;
    next += z * draw(CameraFrameSeed(1, "head_left", 0), i + 1);
    frame += z * draw(CameraFrameSeed(1, "head_left", 1), i);
  }
  const double bound = 4.0 / std::sqrt(n);
  EXPECT_NEAR(sum / n, 0.0, bound);
  EXPECT_NEAR(sum2 / n, 1.0, 4.0 * std::sqrt(2.0 / n));  // var of z^2 is 2
  EXPECT_NEAR(next / n, 0.0, bound);
  EXPECT_NEAR(frame / n, 0.0, bound);
}

TEST(SensorModelTest, AWindowIsExposedAsTheSamePixelsOfTheFullImage) {
  CameraSpec spec = DefaultCameraSpec("head_left");
  cv::Mat radiance(48, 64, CV_32FC3);
  cv::randu(radiance, cv::Scalar::all(0.0), cv::Scalar::all(0.8));
  const cv::Mat full = ExposeImage(radiance, spec, 99);
  for (const cv::Rect w : {cv::Rect(0, 0, 64, 48), cv::Rect(5, 7, 13, 9), cv::Rect(63, 47, 1, 1),
                           cv::Rect(0, 20, 64, 3)}) {
    const cv::Mat window = ExposeWindow(radiance(w).clone(), spec, 99, w.tl(), 64);
    EXPECT_EQ(cv::norm(window, full(w), cv::NORM_INF), 0.0) << w;
  }
}

TEST(SensorModelTest, NoiseIsTheModelledVarianceAndClipsToEightBits) {
  // a uniform radiance: the spread of the pixels is sqrt(shot * signal + read^2)
  CameraSpec spec = DefaultCameraSpec("head_left");
  spec.exposure = 1.0;
  spec.read_noise = 2.0;
  spec.shot_noise = 0.5;
  const cv::Mat radiance(200, 200, CV_32FC3, cv::Scalar(0.4, 0.4, 0.4));
  const cv::Mat bgr = ExposeImage(radiance, spec, 11);
  cv::Scalar mean, stddev;
  cv::meanStdDev(bgr.reshape(1), mean, stddev);
  const double signal = 255 * 0.4;
  const double sigma = std::sqrt(0.5 * signal + 4.0);
  // 120000 samples: the sample mean is within 0.1 DN (5 standard errors) and the spread within
  // 1 % of sigma; rounding adds 1/12 DN^2
  EXPECT_NEAR(mean[0], signal, 0.1);
  EXPECT_NEAR(stddev[0], std::sqrt(sigma * sigma + 1.0 / 12.0), 0.05 * sigma);
  // beyond full scale every pixel saturates; no light at all leaves read noise around 0
  const cv::Mat bright = ExposeImage(cv::Mat(20, 20, CV_32FC3, cv::Scalar::all(3.0)), spec, 11);
  EXPECT_EQ(cv::countNonZero(bright.reshape(1) == 255), 20 * 20 * 3);
  const cv::Mat dark = ExposeImage(cv::Mat(20, 20, CV_32FC3, cv::Scalar::all(0.0)), spec, 11);
  EXPECT_LT(cv::mean(dark)[0], 2.0);  // half of N(0, 2) clips to 0: mean 2 / sqrt(2 pi) = 0.8
}

TEST(SensorModelTest, ChannelsComeOutInBgrOrder) {
  CameraSpec spec = DefaultCameraSpec("head_left");
  spec.read_noise = 0.0;
  spec.shot_noise = 0.0;
  spec.exposure = 1.0;
  const cv::Mat bgr = ExposeImage(cv::Mat(2, 2, CV_32FC3, cv::Scalar(0.2, 0.4, 0.6)), spec, 1);
  EXPECT_EQ(bgr.at<cv::Vec3b>(1, 1), cv::Vec3b(153, 102, 51));  // 255 * (0.6, 0.4, 0.2)
}

}  // namespace
}  // namespace kitchensim::sim
