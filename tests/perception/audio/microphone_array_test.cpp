#include "perception/audio/microphone_array.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/input_error.h"

namespace kitchensim::perception {
namespace {

std::filesystem::path Write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path;
}

TEST(MicrophoneArrayTest, LoadsPositionsAndAperture) {
  const auto path = Write("mics_ok.yaml", "microphones:\n  - [0.1, 0, 0]\n  - [-0.1, 0, 0]\n");
  const MicrophoneArray array = LoadMicrophoneArray(path);
  ASSERT_EQ(array.p_MMic.size(), 2u);
  EXPECT_NEAR(array.Aperture(), 0.2, 1e-12);
}

TEST(MicrophoneArrayTest, MalformedFilesNameTheLine) {
  const auto one = Write("mics_one.yaml", "microphones:\n  - [0, 0, 0]\n");
  EXPECT_THROW(LoadMicrophoneArray(one), InputError);
  const auto bad = Write("mics_bad.yaml", "microphones:\n  - [0, 0]\n  - [1, 0, 0]\n");
  try {
    LoadMicrophoneArray(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
  }
  const auto typo = Write("mics_typo.yaml", "microphone:\n  - [0, 0, 0]\n");
  EXPECT_THROW(LoadMicrophoneArray(typo), InputError);
}

TEST(MicrophoneArrayTest, AnglesFollowTheDocumentedFrame) {
  // azimuth counter-clockwise from +x: 90 degrees is +y (left); elevation up is +z
  EXPECT_TRUE(DirectionFromAngles(M_PI / 2, 0).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(DirectionFromAngles(0, M_PI / 2).isApprox(Eigen::Vector3d(0, 0, 1), 1e-12));
}

}  // namespace
}  // namespace kitchensim::perception
