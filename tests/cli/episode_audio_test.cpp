// The episode's audio pipeline: sounds the physics and the scenario make are heard, localised and
// classified, and land in events.csv with their true source; the `audio:` key is validated.
#include "cli/episode_audio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "cli/episode.h"
#include "cli/scenario.h"
#include "common/atomic_file.h"
#include "common/csv.h"
#include "sim/acoustics/scene_room.h"
#include "tests/cli/cli_runner.h"

namespace kitchensim::cli {
namespace {

namespace fs = std::filesystem;

// one row of events.csv with the columns its detail pairs became
struct SoundRow {
  double time_s = 0.0;
  std::string kind;
  std::string other;
  double value = 0.0;
  std::map<std::string, std::string> detail;
  double Number(const std::string& key) const { return std::stod(detail.at(key)); }
};

std::vector<SoundRow> SoundRows(const std::string& csv, const std::string& category = "sound") {
  const CsvTable table = ParseCsvTable(csv, "events.csv");
  // the detail columns follow z_m, the prose note is last
  const std::size_t first_detail = *table.Column("z_m") + 1, note = *table.Column("note");
  std::vector<SoundRow> rows;
  for (const auto& f : table.rows) {
    if (f[1] != category) continue;
    SoundRow r;
    r.time_s = std::stod(f[0]);
    r.kind = f[2];
    r.other = f[4];
    r.value = f[5].empty() ? 0.0 : std::stod(f[5]);
    for (std::size_t c = first_detail; c < note; ++c) {
      if (!f[c].empty()) r.detail[table.header[c]] = f[c];
    }
    rows.push_back(r);
  }
  return rows;
}

double AngleDifferenceDeg(double a_deg, double b_deg) {
  return std::abs(std::remainder(a_deg - b_deg, 360.0));
}

class EpisodeAudioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "kitchensim_episode_audio" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  fs::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static std::string Kitchen() {
    return (fs::path(KITCHENSIM_SOURCE_DIR) / "assets/scenes/kitchen.yaml").string();
  }
  // runs a scenario and returns its events.csv
  std::string Run(const fs::path& scenario_file) {
    sim::MeshCache meshes;
    const Scenario scenario = LoadScenario(scenario_file, meshes);
    EpisodeOutputs outputs;
    outputs.dir = dir_ / "out";
    outputs.trace = false;
    outputs.run_json = false;
    const EpisodeSummary s = RunEpisode(scenario, {}, outputs);
    EXPECT_EQ(s.outcome, "completed") << s.failure_reason;
    return ReadFile(dir_ / "out" / "events.csv");
  }
  fs::path dir_;
};

// the white mug dropped 0.3 m onto the counter top in front of the robot
std::string MugOnCounter(const std::string& kitchen, double duration_s = 1.5) {
  return "scene: " + kitchen + "\nseed: 3\nduration_s: " + std::to_string(duration_s) + R"(
disturbances:
  - drop: {node: white_mug, time: 0.3, pose: {xyz: [0.9, -0.3, 1.2]}}
)";
}

TEST_F(EpisodeAudioTest, MugFallingOnTheCounterIsAnImpactFromItsDirection) {
  const std::string csv = Run(Write("mug.yaml", MugOnCounter(Kitchen())));
  // the mug's first contact with the counter
  const auto impacts = SoundRows(csv, "impact");
  const auto first = std::find_if(impacts.begin(), impacts.end(), [](const SoundRow& r) {
    return r.time_s > 0.3 && r.detail.at("materials").find("ceramic") != std::string::npos;
  });
  ASSERT_NE(first, impacts.end()) << csv;
  const auto sounds = SoundRows(csv);
  const auto heard = std::find_if(sounds.begin(), sounds.end(), [&](const SoundRow& r) {
    return std::abs(r.time_s - first->time_s) < 0.05;
  });
  ASSERT_NE(heard, sounds.end()) << csv;
  EXPECT_EQ(heard->kind, "impact") << csv;
  EXPECT_EQ(heard->detail.at("true_kind"), "impact");
  EXPECT_NE(heard->other.find("ceramic"), std::string::npos);
  EXPECT_GT(heard->value, 0.5);  // the class confidence
  // The head array's aperture is 16 cm: one sample of TDOA across it (2.1 cm at 16 kHz) is 7.7
  // degrees of direction. SRP-PHAT over the 28 pairs with sub-sample refinement does far better
  // once the onset stands 20 dB over the noise (the acceptance statistics in the reflecting
  // kitchen: p95 1.3 degrees at 20 dB), and the mug 1 m from the head rises some 50 dB over the
  // 36 dB SPL floor. 5 degrees, two thirds of a whole sample across the aperture, fails only
  // when localisation loses its sub-sample accuracy or the world direction its frame.
  EXPECT_GT(heard->Number("snr_db"), 20.0);
  EXPECT_LT(AngleDifferenceDeg(heard->Number("azimuth_deg"), heard->Number("true_azimuth_deg")),
            5.0);
  EXPECT_LT(AngleDifferenceDeg(heard->Number("elevation_deg"), heard->Number("true_elevation_deg")),
            10.0);
}

// A microphone array whose link is down (sensor_off) delivers silence: the mug's fall while it is
// off is not heard; with the link back before the fall it is.
TEST_F(EpisodeAudioTest, AMicrophoneArrayThatIsOffHearsNothing) {
  const std::string off = "  - sensor_off: {sensor: head_mics, from: 0.0, to: 1.5}\n";
  const std::string csv = Run(Write("deaf.yaml", MugOnCounter(Kitchen()) + off));
  EXPECT_FALSE(SoundRows(csv, "impact").empty()) << "the mug did strike the counter";
  EXPECT_TRUE(SoundRows(csv).empty()) << csv;
  const std::string back = "  - sensor_off: {sensor: head_mics, from: 0.0, to: 0.2}\n";
  EXPECT_FALSE(SoundRows(Run(Write("back.yaml", MugOnCounter(Kitchen()) + back))).empty());
}

// What the listener gets from the pipeline, tick by tick (kEarlyAndFinal): a mug striking the
// counter and the scenario's alarm are each reported early, one event_id, in the tick that
// completes the 64 ms early window (within 120 ms of the sound's arrival) with the early class,
// then final with the whole event's class; kFinal (the default) gives the same final reports
// alone.
TEST_F(EpisodeAudioTest, EachEventIsReportedEarlyWithin120MsThenFinalWithOneId) {
  sim::MeshCache meshes;
  const Scenario scenario = LoadScenario(Write("alarm.yaml", "scene: " + Kitchen() + R"(
duration_s: 4
audio:
  sounds:
    - alarm: {time: 2.2, node: microwave, beep_count: 3}
)"),
                                         meshes);
  struct Heard {
    SoundEventRecord record;
    double tick_s;
  };
  const auto listen = [&](perception::SoundEventReports reports) {
    const auto audio = EpisodeAudio::Create(scenario, 5, false, reports);
    // the mug (0.3 kg of ceramic) lands on the counter in front of the robot at 1 m/s
    sim::ImpactEvent impact;
    impact.time_s = 0.3;
    impact.p_W = Eigen::Vector3d(0.9, -0.3, 0.9);
    impact.n_W = Eigen::Vector3d::UnitZ();
    impact.impulse_Ns = 0.35;
    impact.normal_speed_mps = 1.0;
    impact.node_a = "white_mug";
    impact.node_b = "counter";
    impact.material_a = sim::AcousticMaterial::kCeramic;
    impact.material_b = sim::AcousticMaterial::kStone;
    impact.mass_a_kg = 0.3;
    audio->AddImpact(impact);
    const Eigen::Isometry3d X_WM = scenario.scene->initial_world_poses()[audio->array_node()];
    std::vector<Heard> heard;
    // (the mug rings for about a second: the alarm starts once its sound has ended)
    for (int tick = 1; tick <= 400; ++tick) {
      for (SoundEventRecord& r : audio->Advance(tick * 0.01, X_WM)) {
        heard.push_back({std::move(r), tick * 0.01});
      }
    }
    for (SoundEventRecord& r : audio->Finish()) heard.push_back({std::move(r), 4.0});
    return heard;
  };
  const std::vector<Heard> both = listen(perception::SoundEventReports::kEarlyAndFinal);
  ASSERT_EQ(both.size(), 4u);
  const std::vector<std::pair<std::string, perception::SoundEventStage>> expected = {
      {"impact", perception::SoundEventStage::kEarly},
      {"impact", perception::SoundEventStage::kFinal},
      {"alarm", perception::SoundEventStage::kEarly},
      {"alarm", perception::SoundEventStage::kFinal}};
  for (std::size_t i = 0; i < both.size(); ++i) {
    const SoundEventRecord& r = both[i].record;
    EXPECT_EQ(perception::SoundClassName(r.event.classification.sound_class), expected[i].first)
        << i;
    EXPECT_EQ(r.event.stage, expected[i].second) << i;
    EXPECT_EQ(r.event.id, static_cast<std::int64_t>(i / 2 + 1)) << i;
    ASSERT_TRUE(r.truth) << i;
    EXPECT_EQ(sim::SoundKindName(r.truth->kind), expected[i].first) << i;
    // a report is made with the block that ends at its tick
    EXPECT_NEAR(r.event.reported_s, both[i].tick_s, 1e-9) << i;
  }
  for (std::size_t i = 0; i < both.size(); i += 2) {
    const SoundEventRecord& early = both[i].record;
    const SoundEventRecord& final = both[i + 1].record;
    // the sound arrives 1 to 2 m from the array: 3 to 6 ms after its start
    EXPECT_NEAR(early.true_arrival_s, early.truth->start_time_s + 0.0045, 0.0015) << i;
    // the detector's budget from the arrival: 150 ms to the transition less 30 ms for the ticks
    // that act on it; and not before the window was heard
    EXPECT_LE(early.event.reported_s - early.true_arrival_s, 0.120) << i;
    EXPECT_GE(early.event.reported_s, early.event.time_s + 0.064 - 0.008) << i;
    EXPECT_EQ(early.event.time_s, final.event.time_s) << i;
    EXPECT_TRUE(early.world.u_W.isApprox(final.world.u_W)) << i;
    EXPECT_LT(early.error_rad, 5.0 * M_PI / 180) << i;
    EXPECT_GT(final.event.reported_s, early.event.reported_s + 0.3) << i;  // then the hangover
    const EventRow row = SoundEventRow(early, "head_mics");
    EXPECT_NE(row.detail.find(";stage=early;event_id=" + std::to_string(early.event.id) + ";"),
              std::string::npos)
        << row.detail;
  }
  // the default: the same final reports, alone
  const std::vector<Heard> finals = listen(perception::SoundEventReports::kFinal);
  ASSERT_EQ(finals.size(), 2u);
  for (std::size_t i = 0; i < finals.size(); ++i) {
    EXPECT_EQ(finals[i].record.event.stage, perception::SoundEventStage::kFinal);
    EXPECT_EQ(finals[i].record.event.time_s, both[2 * i + 1].record.event.time_s);
    EXPECT_EQ(finals[i].record.event.classification.confidence,
              both[2 * i + 1].record.event.classification.confidence);
    EXPECT_EQ(finals[i].tick_s, both[2 * i + 1].tick_s);
  }
}

TEST_F(EpisodeAudioTest, AlarmOfTheScenarioIsHeardAsAnAlarm) {
  const std::string csv = Run(Write("alarm.yaml", "scene: " + Kitchen() + R"(
duration_s: 3
audio:
  sounds:
    - alarm: {time: 0.5, node: microwave, beep_count: 4}
)"));
  const auto sounds = SoundRows(csv);
  // the episode reports each sound at its onset, then when it has ended: the final report
  const auto alarm = std::find_if(sounds.begin(), sounds.end(), [](const SoundRow& r) {
    return r.time_s > 0.5 && r.detail.at("stage") == "final";
  });
  ASSERT_NE(alarm, sounds.end()) << csv;
  EXPECT_EQ(alarm->kind, "alarm") << csv;
  EXPECT_EQ(alarm->detail.at("event_id"), "1");
  EXPECT_EQ(alarm->detail.at("true_kind"), "alarm");
  EXPECT_EQ(alarm->other, "alarm");
  // the sound travels 1.4 m from the microwave: 4 ms, and the onset frame is 8 ms long
  EXPECT_NEAR(alarm->time_s, 0.5, 0.02);
  // a tone localises as well as a click once its onset is seen
  EXPECT_LT(AngleDifferenceDeg(alarm->Number("azimuth_deg"), alarm->Number("true_azimuth_deg")),
            5.0);
}

TEST_F(EpisodeAudioTest, SceneWithoutArrayHearsNothing) {
  const fs::path scene = Write("bare.yaml", R"(
nodes:
  - name: floor
    shape: {box: [4, 4, 0.1]}
    body: {type: static}
    tags: [floor, room]
  - name: block
    pose: {xyz: [0, 0, 0.5]}
    shape: {box: [0.1, 0.1, 0.1]}
    body: {type: dynamic, mass: 0.5}
    acoustic: wood
)");
  const fs::path scenario_file = Write("bare_scenario.yaml", "scene: bare.yaml\nduration_s: 1\n");
  sim::MeshCache meshes;
  const Scenario scenario = LoadScenario(scenario_file, meshes);
  EXPECT_FALSE(scenario.audio.enabled);
  EXPECT_EQ(EpisodeAudio::Create(scenario, 1, false), nullptr);
  const std::string csv = Run(scenario_file);
  EXPECT_GT(SoundRows(csv, "impact").size(), 0u);  // the block lands
  EXPECT_EQ(SoundRows(csv).size(), 0u);
  // asking for audio where there is no array is the user's mistake
  const fs::path asked = Write("asked.yaml", "scene: bare.yaml\naudio: {reflection_order: 1}\n");
  std::string out, err;
  EXPECT_EQ(RunCli({"run", asked.string(), "--out", (dir_ / "x").string()}, &out, &err), 2);
  EXPECT_NE(err.find("asked.yaml:2: audio"), std::string::npos) << err;
}

TEST_F(EpisodeAudioTest, ScenarioReadsTheAudioKeyAndTheRoomOfTheScene) {
  const fs::path file = Write("audio.yaml", "scene: " + Kitchen() + R"(
audio:
  sample_rate_hz: 24000
  reflection_order: 1
  background_level_db_spl: 40
  self_noise_db_spl: 25
  sounds:
    - unknown: {time: 1.0, position: [-3.0, 1.5, 1.2], kind: clatter, duration_s: 0.5}
    - alarm: {time: 2.0, node: microwave, frequency_hz: 3000}
)");
  sim::MeshCache meshes;
  const Scenario s = LoadScenario(file, meshes);
  ASSERT_TRUE(s.audio.enabled);
  EXPECT_EQ(s.audio.acoustics.sample_rate_hz, 24000.0);
  EXPECT_EQ(s.audio.acoustics.reflection_order, 1);
  EXPECT_EQ(s.audio.acoustics.background_level_db_spl, 40.0);
  EXPECT_EQ(s.audio.acoustics.self_noise_db_spl, 25.0);
  EXPECT_EQ(s.audio.array.p_MMic.size(), 8u);
  ASSERT_EQ(s.audio.sounds.size(), 2u);
  const auto& clatter = std::get<sim::UnknownSource>(s.audio.sounds[0]);
  EXPECT_EQ(clatter.kind, sim::UnknownSource::Kind::kClatter);
  EXPECT_EQ(clatter.duration_s, 0.5);
  const auto& alarm = std::get<sim::AlarmSource>(s.audio.sounds[1]);
  EXPECT_EQ(alarm.frequency_hz, 3000.0);
  // the microwave's origin in kitchen.yaml
  EXPECT_TRUE(alarm.p_W.isApprox(Eigen::Vector3d(1.05, 0.9, 1.05), 1e-12));
  // the room is the kitchen's, not the standard one
  const sim::Room room = *sim::RoomFromScene(*s.scene);
  EXPECT_TRUE(s.audio.acoustics.room.min_W.isApprox(room.min_W));
  EXPECT_TRUE(s.audio.acoustics.room.max_W.isApprox(room.max_W));
}

TEST_F(EpisodeAudioTest, BadAudioKeysAreInputErrorsWithFileLineAndKey) {
  struct Case {
    std::string audio;
    std::string where;  // "file:line: key"
  };
  const std::vector<Case> cases = {
      {"audio:\n  sample_rate: 16000\n", "bad.yaml:4: audio.sample_rate"},
      {"audio:\n  reflection_order: 9\n", "bad.yaml:4: audio.reflection_order"},
      {"audio:\n  sample_rate_hz: 16050\n", "bad.yaml:4: audio.sample_rate_hz"},
      {"audio:\n  array: nowhere.yaml\n", "bad.yaml:4: audio.array"},
      {"audio:\n  array_node: head_ears\n", "bad.yaml:4: audio.array_node"},
      {"audio:\n  sounds:\n    - alarm: {time: 1, node: no_such_node}\n",
       "bad.yaml:5: audio.sounds"},
      {"audio:\n  sounds:\n    - alarm: {time: 1, position: [0, 0, 1], pitch: 3}\n",
       "bad.yaml:5: audio.sounds"},
      {"audio:\n  sounds:\n    - siren: {time: 1, position: [0, 0, 1]}\n",
       "bad.yaml:5: audio.sounds"},
      {"audio:\n  sounds:\n    - unknown: {time: 1, position: [0, 0, 1], kind: music}\n",
       "bad.yaml:5: audio.sounds"},
  };
  for (const Case& c : cases) {
    const fs::path file =
        Write("bad.yaml", "scene: " + Kitchen() + "\nduration_s: 0.1\n" + c.audio);
    std::string out, err;
    EXPECT_EQ(RunCli({"run", file.string(), "--out", (dir_ / "x").string()}, &out, &err), 2)
        << c.audio;
    EXPECT_NE(err.find(c.where), std::string::npos) << c.audio << " -> " << err;
  }
}

TEST_F(EpisodeAudioTest, SoundEventRowCarriesEstimateAndTruth) {
  SoundEventRecord r;
  r.event.time_s = 1.25;
  r.event.classification.sound_class = perception::SoundClass::kImpact;
  r.event.classification.confidence = 0.9;
  r.event.snr_db = 30.0;
  r.event.stage = perception::SoundEventStage::kEarly;
  r.event.id = 3;
  r.event.reported_s = 1.32;
  r.true_arrival_s = 1.245;
  r.X_WM.translation() = Eigen::Vector3d(1, 2, 1.5);
  r.world.u_W = Eigen::Vector3d(0, 1, 0);
  r.world.azimuth_rad = M_PI / 2;
  sim::SoundSourceRecord truth;
  truth.label = "ceramic/stone";
  r.truth = truth;
  r.true_W.azimuth_rad = M_PI / 2;
  const EventRow row = SoundEventRow(r, "head_mics");
  EXPECT_EQ(row.category, "sound");
  EXPECT_EQ(row.kind, "impact");
  EXPECT_EQ(row.subject, "head_mics");
  EXPECT_EQ(row.other, "ceramic/stone");
  EXPECT_EQ(row.value, 0.9);
  EXPECT_TRUE(row.p_W.isApprox(Eigen::Vector3d(1, 3, 1.5)));  // 1 m along the direction
  EXPECT_NE(row.detail.find("azimuth_deg=90;"), std::string::npos) << row.detail;
  EXPECT_NE(row.detail.find("true_azimuth_deg=90;"), std::string::npos) << row.detail;
  EXPECT_NE(row.detail.find("snr_db=30;"), std::string::npos) << row.detail;
  EXPECT_NE(row.detail.find("true_kind=impact"), std::string::npos) << row.detail;
  EXPECT_NE(row.detail.find(";stage=early;event_id=3;reported_s=1.32;true_arrival_s=1.245"),
            std::string::npos)
      << row.detail;
}

}  // namespace
}  // namespace kitchensim::cli
