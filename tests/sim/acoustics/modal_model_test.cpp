#include "sim/acoustics/modal_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/core.hpp>

namespace kitchensim::sim {
namespace {

constexpr double kRate = 16000.0;

ImpactEvent Impact(AcousticMaterial material, double mass_kg) {
  ImpactEvent impact;
  impact.time_s = 0.0;
  impact.impulse_Ns = 0.5;
  impact.normal_speed_mps = 2.0;
  impact.material_a = material;
  impact.mass_a_kg = mass_kg;
  impact.material_b = AcousticMaterial::kNone;  // only the struck object rings
  return impact;
}

struct Measured {
  double dominant_hz = 0.0;
  double centroid_hz = 0.0;
  double t20_s = 0.0;  ///< time until the 5 ms energy envelope is 20 dB below its peak
};

Measured Measure(const std::vector<float>& p) {
  Measured m;
  const int n = 8192;
  cv::Mat x(1, n, CV_32F, cv::Scalar(0));
  for (int i = 0; i < n && i < static_cast<int>(p.size()); ++i) x.at<float>(0, i) = p[i];
  cv::Mat spectrum;
  cv::dft(x, spectrum, cv::DFT_COMPLEX_OUTPUT);
  double best = 0.0, weighted = 0.0, total = 0.0;
  for (int k = 1; k < n / 2; ++k) {
    const cv::Vec2f v = spectrum.at<cv::Vec2f>(0, k);
    const double power = double(v[0]) * v[0] + double(v[1]) * v[1];
    if (power > best) {
      best = power;
      m.dominant_hz = k * kRate / n;
    }
    weighted += power * k * kRate / n;
    total += power;
  }
  m.centroid_hz = weighted / total;
  const int frame = 80;
  std::vector<double> energy;
  for (std::size_t i = 0; i + frame <= p.size(); i += frame) {
    double e = 0.0;
    for (int j = 0; j < frame; ++j) e += double(p[i + j]) * p[i + j];
    energy.push_back(e);
  }
  const auto peak = std::max_element(energy.begin(), energy.end());
  auto below = std::find_if(peak, energy.end(), [&](double e) { return e < *peak * 0.01; });
  m.t20_s = (below - energy.begin()) * frame / kRate;
  return m;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Impacts of each material, eleven randomised strikes each: the measured spectra and decays
// follow the material model (modal_model.cpp): mode frequencies rise from cardboard and wood
// through plastic, metal and stone to ceramic and glass; decays are longest for the lightly
// damped metal, then glass and ceramic, and shortest for the heavily damped cardboard.
TEST(ModalModelTest, MaterialsSoundWhereTheModelSaysTheyShould) {
  std::map<AcousticMaterial, Measured> median;
  for (AcousticMaterial material :
       {AcousticMaterial::kWood, AcousticMaterial::kCeramic, AcousticMaterial::kMetal,
        AcousticMaterial::kGlass, AcousticMaterial::kPlastic, AcousticMaterial::kCardboard,
        AcousticMaterial::kStone}) {
    std::vector<double> dominant, centroid, t20;
    for (int k = 0; k < 11; ++k) {
      RandomStream random(DeriveSeed(31, static_cast<std::uint64_t>(k)));
      const ImpactSound sound = SynthesizeImpact(Impact(material, 0.3), kRate, 0.0, 3.0, random);
      const Measured m = Measure(sound.pressure_pa);
      dominant.push_back(m.dominant_hz);
      centroid.push_back(m.centroid_hz);
      t20.push_back(m.t20_s);
    }
    median[material] = {Median(dominant), Median(centroid), Median(t20)};
    std::printf("%-10s dominant %6.0f Hz  centroid %6.0f Hz  T20 %6.3f s\n",
                std::string(AcousticMaterialName(material)).c_str(), median[material].dominant_hz,
                median[material].centroid_hz, median[material].t20_s);
  }
  using M = AcousticMaterial;
  // dominant mode: the first mode of each table carries the largest amplitude
  const std::vector<M> rising = {M::kCardboard, M::kWood,    M::kPlastic, M::kMetal,
                                 M::kStone,     M::kCeramic, M::kGlass};
  for (std::size_t i = 0; i + 1 < rising.size(); ++i) {
    EXPECT_LT(median[rising[i]].dominant_hz, median[rising[i + 1]].dominant_hz)
        << AcousticMaterialName(rising[i]) << " vs " << AcousticMaterialName(rising[i + 1]);
  }
  // ceramic and glass ring high: their centroids lie over twice those of wood and cardboard
  for (M high : {M::kCeramic, M::kGlass}) {
    for (M low : {M::kWood, M::kCardboard}) {
      EXPECT_GT(median[high].centroid_hz, 2.0 * median[low].centroid_hz);
    }
  }
  // decay: T20 = 2.3 / (pi f eta) for the dominant mode; metal (eta 6e-4) rings for most of a
  // second, glass and ceramic for a tenth or more, the heavily damped materials a few hundredths
  EXPECT_GT(median[M::kMetal].t20_s, 2.0 * median[M::kGlass].t20_s);
  for (M ringing : {M::kGlass, M::kCeramic}) {
    for (M damped : {M::kWood, M::kPlastic, M::kCardboard, M::kStone}) {
      EXPECT_GT(median[ringing].t20_s, 1.5 * median[damped].t20_s)
          << AcousticMaterialName(ringing) << " vs " << AcousticMaterialName(damped);
    }
  }
  for (M other : {M::kWood, M::kCeramic, M::kMetal, M::kGlass, M::kPlastic, M::kStone}) {
    EXPECT_LT(median[M::kCardboard].t20_s, median[other].t20_s) << AcousticMaterialName(other);
  }
}

TEST(ModalModelTest, ContactIsLongerForHeavierAndSofterBodies) {
  ImpactEvent light = Impact(AcousticMaterial::kCeramic, 0.1);
  light.material_b = AcousticMaterial::kStone;
  ImpactEvent heavy = light;
  heavy.mass_a_kg = 1.0;
  ImpactEvent soft = light;
  soft.material_a = AcousticMaterial::kCardboard;
  // Hertz: tau ~ m^(2/5) E*^(-2/5): ten times the mass gives 10^0.4 = 2.5 times the duration
  EXPECT_NEAR(ContactDuration(heavy) / ContactDuration(light), std::pow(10.0, 0.4), 1e-9);
  EXPECT_GT(ContactDuration(soft), 3.0 * ContactDuration(light));
  // a few tenths of a millisecond for a cup on stone, milliseconds for a box
  EXPECT_GT(ContactDuration(light), 1e-4);
  EXPECT_LT(ContactDuration(light), 5e-4);
  ImpactEvent box = soft;
  box.mass_a_kg = 0.5;
  EXPECT_GT(ContactDuration(box), 1e-3);
}

TEST(ModalModelTest, TheContactForceIntegratesToTheImpulseSoLoudnessScalesWithIt) {
  RandomStream a(5), b(5);
  ImpactEvent weak = Impact(AcousticMaterial::kGlass, 0.2);
  ImpactEvent strong = weak;
  strong.impulse_Ns = 2.0 * weak.impulse_Ns;
  const ImpactSound quiet = SynthesizeImpact(weak, kRate, 0.0, 1.0, a);
  const ImpactSound loud = SynthesizeImpact(strong, kRate, 0.0, 1.0, b);
  ASSERT_EQ(quiet.pressure_pa.size(), loud.pressure_pa.size());
  // the same random draws and a linear system: twice the impulse, twice the pressure
  for (std::size_t i = 0; i < quiet.pressure_pa.size(); i += 97) {
    EXPECT_NEAR(loud.pressure_pa[i], 2.0f * quiet.pressure_pa[i], 1e-5);
  }
}

}  // namespace
}  // namespace kitchensim::sim
