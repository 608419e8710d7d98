// A Recording written by write_recording reads back the same, in full (`seatsim report`) and
// without its channels (`seatsim render`: RecordingParts{.channels = false}).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sim/core/error.h"
#include "sim/io/recording_io.h"
#include "sim/io/recording_json.h"

namespace {

// Two snapshots with every kind of part, two channel groups, a criterion and a test overlay.
// An FE seat's margins, two verdicts (one not assessed) and a warning.
void add_structure(sim::Recording& r) {
  r.structure.seat = sim::SeatStructure::FiniteElement;
  r.structure.assessed_until = 0.3;
  sim::ElementMargin m;
  m.element = 19;
  m.material = "2024-T3 Al";
  m.section = "rear leg";
  m.declared_elastic = true;
  m.stress = {-1.379e9, 0.2964, 1, 0.0099, -0.0011};
  m.strain = {-0.0199, 0.2964, 1, 0.0099, -0.0011};
  m.ultimate = 440e6;
  m.yield_for_warning = 307.5e6;
  r.structure.elements.push_back(m);
  sim::AttachmentLoad fitting;
  fitting.kind = "support";
  fitting.name = "node 9";
  fitting.force_S = {1580.0, 2269.3, 11415.0};
  fitting.peak = fitting.force_S.norm();
  fitting.time = 0.0468;
  fitting.allowable = 20e3;
  fitting.fitting_factor = 1.33;
  r.structure.attachments.push_back(fitting);
  sim::Verdict v;
  v.id = "25.562(c)(7)";
  v.requirement = "14 CFR 25.562(c)(7)";
  v.title = "Every seat attachment holds";
  v.value = 1.33 * fitting.peak;
  v.limit = 20e3;
  v.unit = "N";
  v.pass = true;
  v.where = "support node 9";
  r.verdicts.push_back(v);
  sim::Verdict open = v;
  open.id = "seat.members.elongation";
  open.value.reset();
  open.limit.reset();
  open.pass.reset();  // not assessed survives the round trip as not assessed
  open.note = "not assessed: elements 19 have no elongation at break";
  r.verdicts.push_back(open);
  r.warnings.push_back({"seat.elastic_past_yield", "element 19 ... past yield", 0.2964, "element 19", 4.48});
}

sim::Recording sample_recording() {
  sim::Recording r;
  r.scene.title = "io test";
  r.scene.subtitle = "two snapshots";
  r.scene.occupants.push_back({"center", "somta-part572-3d", 77.0});
  r.scene.strip_times = {0.0, 0.01};
  r.scene.animation_time_scale = 10.0;  // not the default: the round trip keeps it
  sim::ViewSpec v;
  v.name = v.preset = "oblique";
  r.scene.views.push_back(v);
  r.facts.deck_path = "deck.yaml";
  r.facts.steps = 12;
  r.facts.t_end = 0.01;
  r.facts.integrator = "bs3 (Bogacki–Shampine 3(2)), rtol 0.0001, atol 1e-06, steps ≤ 100 µs, landing on every 100 µs channel sample";
  for (int k = 0; k < 2; ++k) {
    const double t = 0.01 * k;
    sim::Snapshot s;
    s.time = t;
    s.p_WS = {0.1 * k, 0.0, 0.0};
    s.bodies.push_back({0, "pelvis", -1, {0.2, 0.0, 0.3 + t}, Eigen::Matrix3d::Identity(), {0.2, 0.0, 0.3}});
    s.bodies.push_back({0, "head", 0, {0.25, 0.0, 0.9}, Eigen::Matrix3d::Identity(), {0.22, 0.0, 0.7}});
    sim::SnapEllipsoid e;
    e.body = e.name = "head";
    e.region = sim::BodyRegion::Head;
    e.p_WE = {0.25, 0.01 * k, 0.9};
    e.semi_axes = {0.1, 0.08, 0.12};
    s.ellipsoids.push_back(e);
    s.belts.push_back({"lap", {{0, -0.2, 0.2}, {0.1, 0, 0.3 + t}, {0, 0.2, 0.2}}, 1234.5 * k, 0.048});
    sim::SnapBeam b;
    b.element = 7;
    b.centerline_W = {{0, 0, 0}, {0.1, 0, 0.01 * k}, {0.2, 0, 0}};
    b.stress = 1.5e8 * k;
    b.plastic_strain = 0.002 * k;
    s.beams.push_back(b);
    sim::SnapSurface f;
    f.name = "cushion";
    f.kind = sim::SurfaceKind::Cushion;
    f.corners_W[0] = {0, -0.2, 0.25}, f.corners_W[1] = {0.4, -0.2, 0.25};
    f.corners_W[2] = {0.4, 0.2, 0.25}, f.corners_W[3] = {0, 0.2, 0.25};
    f.deflection = 0.01 * k;
    s.surfaces.push_back(f);
    s.forces.push_back({"center.pelvis/cushion", {0.2, 0, 0.25}, {0, 0, 900.0 * k}});
    r.snapshots.push_back(s);
  }
  for (int i = 0; i < 5; ++i) r.time.push_back(0.0025 * i);
  const size_t a = r.add_channel("center.head.accel.x", "m/s^2", "center_accel", "acceleration");
  const size_t f = r.add_channel("belt.lap.force", "N", "belts", "force");
  for (int i = 0; i < 5; ++i) {
    r.channels[a].values.push_back(9.81 * i);
    r.channels[f].values.push_back(100.0 * i * i);
  }
  sim::CriterionResult c;
  c.occupant = "center";
  c.id = "hic15";
  c.label = "HIC (15 ms window)";
  c.value = 321.0;
  c.unit = "1";
  c.limit = 1000.0;
  r.criteria.push_back(c);
  r.test_data.push_back({"belt.lap.force", "LAPBELT", "test.csv", "N", {0.0, 0.01}, {0.0, 150.0}, std::nullopt});
  r.test_data.back().cfc = 600;
  r.test_data.back().cfc_source = "deck";
  add_structure(r);
  return r;
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("seatsim_io_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Snapshots compared through their JSON form: every field, exactly (the JSON keeps doubles to
// the last bit: nlohmann writes the shortest text that reads back the same value).
void expect_same_snapshots(const std::vector<sim::Snapshot>& a, const std::vector<sim::Snapshot>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(sim::to_json(a[i]), sim::to_json(b[i])) << "snapshot " << i;
}

TEST(RecordingIo, FullReadGivesBackWhatWasWritten) {
  const sim::Recording written = sample_recording();
  const auto dir = fresh_dir("full");
  sim::write_recording(written, dir);
  const sim::Recording read = sim::read_recording(dir);
  expect_same_snapshots(read.snapshots, written.snapshots);
  EXPECT_EQ(sim::to_json(read.scene), sim::to_json(written.scene));
  EXPECT_EQ(sim::to_json(read.facts), sim::to_json(written.facts));
  ASSERT_EQ(read.channels.size(), 2u);
  ASSERT_EQ(read.time.size(), written.time.size());
  for (size_t i = 0; i < read.time.size(); ++i) EXPECT_DOUBLE_EQ(read.time[i], written.time[i]);  // 10 digits in the CSV
  const sim::Channel* force = read.find("belt.lap.force");
  ASSERT_NE(force, nullptr);
  EXPECT_EQ(force->unit, "N");
  EXPECT_EQ(force->quantity, "force");
  EXPECT_EQ(force->values, written.channels[1].values);  // integers: exact in 10 digits
  ASSERT_EQ(read.criteria.size(), 1u);
  EXPECT_EQ(read.criteria[0].value, 321.0);
  ASSERT_EQ(read.test_data.size(), 1u);
  EXPECT_EQ(read.test_data[0].values, written.test_data[0].values);
  EXPECT_EQ(read.test_data[0].cfc, std::optional<int>(600));
  EXPECT_EQ(read.test_data[0].cfc_source, "deck");
}

// The structure's margins, the verdicts (a not-assessed one included) and the warnings come back
// exactly: `seatsim report` on a recording judges what the run judged.
TEST(RecordingIo, StructureVerdictsAndWarningsRoundTrip) {
  const sim::Recording written = sample_recording();
  const auto dir = fresh_dir("structure");
  sim::write_recording(written, dir);
  const sim::Recording read = sim::read_recording(dir, {.channels = false});
  EXPECT_EQ(sim::to_json(read.structure), sim::to_json(written.structure));
  ASSERT_EQ(read.verdicts.size(), 2u);
  for (size_t i = 0; i < 2; ++i) EXPECT_EQ(sim::to_json(read.verdicts[i]), sim::to_json(written.verdicts[i]));
  EXPECT_EQ(read.verdicts[0].pass, std::optional<bool>(true));
  EXPECT_FALSE(read.verdicts[1].pass.has_value());
  EXPECT_FALSE(read.verdicts[1].value.has_value());
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_EQ(sim::to_json(read.warnings[0]), sim::to_json(written.warnings[0]));
  ASSERT_EQ(read.structure.elements.size(), 1u);
  EXPECT_EQ(read.structure.elements[0].stress.value, -1.379e9);
  EXPECT_FALSE(read.structure.elements[0].yield.has_value());
  EXPECT_EQ(read.structure.attachments[0].force_S, written.structure.attachments[0].force_S);
}

// Film snapshots (output.film_interval) and their interval come back for `seatsim render`; a
// recording without them writes neither key, so its recording.json is as before.
TEST(RecordingIo, FilmSnapshotsRoundTripAndAreAbsentWithoutThem) {
  sim::Recording written = sample_recording();
  const auto plain = fresh_dir("no_film");
  sim::write_recording(written, plain);
  EXPECT_EQ(read_file(plain / "recording.json").find("film_"), std::string::npos);
  EXPECT_TRUE(sim::read_recording(plain, {.channels = false}).film_snapshots.empty());
  written.film_snapshots = written.snapshots;
  written.film_snapshots.push_back(written.snapshots.back());
  written.film_snapshots.back().time = 0.015;
  written.scene.film_interval = 0.005;
  const auto film = fresh_dir("film");
  sim::write_recording(written, film);
  const sim::Recording read = sim::read_recording(film, {.channels = false});
  expect_same_snapshots(read.film_snapshots, written.film_snapshots);
  expect_same_snapshots(read.snapshots, written.snapshots);
  EXPECT_EQ(read.scene.film_interval, 0.005);
}

TEST(RecordingIo, ReadingWithoutChannelsGivesTheSameSnapshotsSceneAndFacts) {
  const sim::Recording written = sample_recording();
  const auto dir = fresh_dir("no_channels");
  sim::write_recording(written, dir);
  const sim::Recording full = sim::read_recording(dir);
  const sim::Recording frames_only = sim::read_recording(dir, {.channels = false});
  expect_same_snapshots(frames_only.snapshots, full.snapshots);
  EXPECT_EQ(sim::to_json(frames_only.scene), sim::to_json(full.scene));
  EXPECT_EQ(sim::to_json(frames_only.facts), sim::to_json(full.facts));
  EXPECT_EQ(frames_only.criteria.size(), full.criteria.size());
  EXPECT_EQ(frames_only.test_data.size(), full.test_data.size());
  EXPECT_TRUE(frames_only.channels.empty());
  EXPECT_TRUE(frames_only.time.empty());
}

TEST(RecordingIo, ReadingWithoutChannelsDoesNotOpenTheChannelFiles) {
  const auto dir = fresh_dir("csv_gone");
  sim::write_recording(sample_recording(), dir);
  std::filesystem::remove_all(dir / "channels");
  EXPECT_THROW(sim::read_recording(dir), sim::InputError);  // the full read needs them
  EXPECT_EQ(sim::read_recording(dir, {.channels = false}).snapshots.size(), 2u);
}

TEST(RecordingIo, ABrokenRecordingNamesItsFileEitherWay) {
  const auto dir = fresh_dir("broken");
  std::ofstream(dir / "recording.json") << "{\"format\": \"seatsim-recording-1\", \"scene\": ";
  for (const bool channels : {true, false}) {
    try {
      sim::read_recording(dir, {.channels = channels});
      ADD_FAILURE() << "no error";
    } catch (const sim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("recording.json"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
