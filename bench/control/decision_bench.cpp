// Cost of the decision unit (sec. 4.1).
//
// 1. Decentralisation: the paper claims the decision's complexity grows negligibly with the
//    number of alternatives because the intelligence sits in every PS. A net with one marked
//    place and N alternative skills: local and global decisions against the floor of a bare loop
//    taking the maximum of N utilities. Linear growth shows as a constant time per alternative.
// 2. A control tick on the case-study net (assets/tasks/case_study.yaml, its places and
//    transitions as printed) with every skill's fuzzy evaluations: SkillState::Evaluate +
//    ScorePlaces + Decide, against the floor of the bare fuzzylite engine runs the tick needs.
//
// Run: build-*/bench/control/control_decision_bench (9 repetitions, medians reported).

#include <benchmark/benchmark.h>
#include <fl/Headers.h>

#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench/common/ratio_reporter.h"
#include "common/atomic_file.h"
#include "common/random.h"
#include "control/decision/decision_unit.h"
#include "control/petri/net_loader.h"
#include "control/skills/skill_library.h"
#include "control/skills/skill_state.h"

namespace kitchensim::control {
namespace {

const std::string kSource = KITCHENSIM_SOURCE_DIR;

// start -> alt_i -> goal for i < n: one conflict of n transitions
petri::PetriNet AlternativesNet(int n) {
  std::string yaml = "net: fan\ngoal: goal\nplaces:\n  - {name: start, skill: s, tokens: 1}\n";
  for (int i = 0; i < n; ++i) {
    yaml += "  - {name: alt" + std::to_string(i) + ", skill: k" + std::to_string(i) + "}\n";
  }
  yaml += "  - goal\ntransitions:\n";
  for (int i = 0; i < n; ++i) {
    const std::string id = std::to_string(i);
    yaml += "  - {name: to" + id + ", from: [start], to: [alt" + id + "], guard: leave}\n";
    yaml += "  - {name: done" + id + ", from: [alt" + id + "], to: [goal], guard: leave}\n";
  }
  return petri::LoadNetString(yaml, "fan.yaml");
}

std::vector<decision::PlaceScore> RandomScores(std::size_t places) {
  RandomStream random(DeriveSeed(20261212, "decision_bench"));
  std::vector<decision::PlaceScore> scores(places);
  for (auto& s : scores) s = {random.Uniform(0.0, 1.0), random.Uniform(0.5, 1.0)};
  return scores;
}

void BM_Floor_MaxOfUtilities(benchmark::State& state) {
  const auto scores = RandomScores(static_cast<std::size_t>(state.range(0)) + 2);
  for (auto _ : state) {
    double best = -1.0;
    int arg = -1;
    for (std::size_t i = 1; i + 1 < scores.size(); ++i) {
      const double u = scores[i].utility();
      if (u > best) {
        best = u;
        arg = static_cast<int>(i);
      }
    }
    benchmark::DoNotOptimize(arg);
  }
  state.counters["alternatives"] = static_cast<double>(state.range(0));
}

void RunDecision(benchmark::State& state, decision::DecisionPolicy policy) {
  const petri::PetriNet net = AlternativesNet(static_cast<int>(state.range(0)));
  const auto scores = RandomScores(net.places().size());
  decision::DecisionUnit unit(net, {policy, 0.0, 0.0});
  const petri::Marking marking = net.InitialMarking();
  const petri::NetSignals signals = petri::SignalsFromNames(net, {}, {}, {"s"});
  for (auto _ : state) {
    decision::DecisionStep step = unit.Decide(marking, signals, scores, 0.0);
    benchmark::DoNotOptimize(step.fire.data());
  }
  state.counters["alternatives"] = static_cast<double>(state.range(0));
}

void BM_LocalDecision(benchmark::State& state) {
  RunDecision(state, decision::DecisionPolicy::kLocal);
}
void BM_GlobalDecision(benchmark::State& state) {
  RunDecision(state, decision::DecisionPolicy::kGlobal);
}

const std::vector<std::int64_t> kSizes = {2, 8, 32, 128, 512};

struct CaseStudy {
  SkillLibrary library;
  petri::PetriNet net;
  std::vector<int> skill_of_place;
  ResourceReadings readings;
  petri::Marking marking;

  static CaseStudy Make() {
    // the shipped skills of the case study, every place of its net
    CaseStudy cs{SkillLibrary::LoadDirectory(kSource + "/assets/skills"),
                 petri::LoadNetFile(kSource + "/assets/tasks/case_study.yaml"),
                 {},
                 {},
                 {}};
    cs.skill_of_place = decision::BindSkills(cs.net, cs.library);
    const auto camera = [](double noise) {
      return ResourceReading{true, true, {{"illumination", 0.7}, {"noise", noise}, {"range", 0.4}}};
    };
    cs.readings = {{"head_stereo_camera", camera(0.006)},
                   {"palm_camera", camera(0.003)},
                   {"microphone_array", {true, true, {{"snr_db", 12.0}, {"peak_sharpness", 0.6}}}},
                   {"wrist_force_torque", {true, true, {{"snr", 30.0}, {"saturation", 0.3}}}},
                   {"arm", {true, true, {}}}};
    // the approach phase: a switch decision between head stereo and palm camera every tick
    cs.marking = cs.net.InitialMarking();
    cs.net.Fire(cs.marking, cs.net.TransitionIndex("located_head"));
    return cs;
  }
};

void BM_CaseStudyTick(benchmark::State& state) {
  const CaseStudy cs = CaseStudy::Make();
  SkillState skills(cs.library);
  decision::DecisionUnit unit(cs.net, {decision::DecisionPolicy::kGlobal, 0.0, 0.0});
  double t = 0.0;
  for (auto _ : state) {
    const auto& utilities = skills.Evaluate(cs.readings);
    const auto scores = decision::ScorePlaces(cs.skill_of_place, utilities);
    decision::DecisionStep step = unit.Decide(cs.marking, {}, scores, t);
    benchmark::DoNotOptimize(step.records.data());
    t += 0.01;
  }
  state.counters["skills"] = static_cast<double>(cs.library.skills().size());
  state.counters["places"] = static_cast<double>(cs.net.places().size());
  state.counters["transitions"] = static_cast<double>(cs.net.transitions().size());
}

// The floor: the fuzzylite engine runs one tick needs (one per distinct resource and rule base:
// head and palm camera, microphone array, force-torque), on bare engines.
void BM_Floor_FuzzyliteEngines(benchmark::State& state) {
  const std::string fuzzy = kSource + "/assets/fuzzy/";
  const auto load = [&](const std::string& file) {
    fl::fuzzylite::setLogging(false);
    return std::unique_ptr<fl::Engine>(fl::FllImporter().fromString(ReadFile(fuzzy + file)));
  };
  auto head = load("camera_quality.fll");
  auto palm = load("camera_quality.fll");
  auto mic = load("microphone_array_quality.fll");
  auto ft = load("force_torque_quality.fll");
  for (auto _ : state) {
    for (fl::Engine* camera : {head.get(), palm.get()}) {
      camera->getInputVariable(0)->setValue(0.7);
      camera->getInputVariable(1)->setValue(0.004);
      camera->getInputVariable(2)->setValue(0.4);
      camera->process();
    }
    mic->getInputVariable(0)->setValue(12.0);
    mic->getInputVariable(1)->setValue(0.6);
    mic->process();
    ft->getInputVariable(0)->setValue(30.0);
    ft->getInputVariable(1)->setValue(0.3);
    ft->process();
    benchmark::DoNotOptimize(ft->getOutputVariable(0)->getValue());
  }
}

}  // namespace
}  // namespace kitchensim::control

using kitchensim::control::kSizes;
BENCHMARK(kitchensim::control::BM_Floor_MaxOfUtilities)->ArgsProduct({kSizes});
BENCHMARK(kitchensim::control::BM_LocalDecision)->ArgsProduct({kSizes});
BENCHMARK(kitchensim::control::BM_GlobalDecision)->ArgsProduct({kSizes});
BENCHMARK(kitchensim::control::BM_CaseStudyTick);
BENCHMARK(kitchensim::control::BM_Floor_FuzzyliteEngines);

int main(int argc, char** argv) {
  return kitchensim::bench::RunAndReport(
      argc, argv,
      [](const kitchensim::bench::MedianReporter& reporter) {
        // medians are in the benchmarks' time unit, nanoseconds
        std::printf(
            "\nDecision cost per alternative (median CPU ns / N; constant = linear growth):\n");
        std::printf("%6s %12s %12s %12s %12s %12s\n", "N", "floor", "local", "global",
                    "local/floor", "global/floor");
        for (const std::int64_t n : kSizes) {
          const std::string arg = "/" + std::to_string(n);
          const double floor =
              reporter.Median("kitchensim::control::BM_Floor_MaxOfUtilities" + arg);
          const double local = reporter.Median("kitchensim::control::BM_LocalDecision" + arg);
          const double global = reporter.Median("kitchensim::control::BM_GlobalDecision" + arg);
          std::printf("%6lld %12.2f %12.2f %12.2f %12.1f %12.1f\n", static_cast<long long>(n),
                      floor / n, local / n, global / n, local / floor, global / floor);
        }
        const double tick = reporter.Median("kitchensim::control::BM_CaseStudyTick");
        const double fuzzy = reporter.Median("kitchensim::control::BM_Floor_FuzzyliteEngines");
        std::printf(
            "\nCase-study control tick (%.0f skills, %.0f places, %.0f transitions, global "
            "policy):\n",
            reporter.Counter("kitchensim::control::BM_CaseStudyTick", "skills"),
            reporter.Counter("kitchensim::control::BM_CaseStudyTick", "places"),
            reporter.Counter("kitchensim::control::BM_CaseStudyTick", "transitions"));
        std::printf("  decision + fuzzy evaluations: %.2f us CPU per tick\n", tick / 1000.0);
        std::printf("  floor, bare fuzzylite engines: %.2f us CPU per tick (ratio %.1f)\n",
                    fuzzy / 1000.0, tick / fuzzy);
        std::printf("  share of a 10 ms control period (100 Hz) in real time: %.3f %%\n",
                    100.0 * tick / 1e7);
      },
      9);
}
