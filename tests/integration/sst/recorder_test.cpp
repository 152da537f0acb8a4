// The recorder on real DDS (domains 56–58, 81–82): samples, latched topics, dispose/unregister,
// damaged files and payloads that do not decode.
#include "ethoarena/recording/recorder.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/recording/format.hpp"
#include "ethoarena/recording/recordable.hpp"
#include "ethoarena/recording/replayer.hpp"
#include "ethoarena/runtime/reader.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/runtime/writer.hpp"
#include "ethoarena/sst_dds/topics.hpp"
#include "sst_test_support.hpp"

namespace ethoarena::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

runtime::Topic<sst_dds::DogCommand> command_topic(const runtime::Participant& p) {
  return {p, sst_dds::topics::dog_command};
}
runtime::Topic<sst_dds::DogProfile> profile_topic(const runtime::Participant& p) {
  return {p, sst_dds::topics::dog_profile};
}
runtime::Topic<sst_dds::DevicePose> pose_topic(const runtime::Participant& p) {
  return {p, sst_dds::topics::pose};
}

// Records on a thread until stop(); the file is written when it stops.
class RecordingThread {
 public:
  RecordingThread(const runtime::Participant& p, const std::vector<std::string>& topics,
                  fs::path file)
      : recorder_(p, topics),
        file_(std::move(file)),
        worker_([this] { (void)recorder_.record(file_, Clock::now() + 60s); }) {}
  ~RecordingThread() { stop(); }
  RecordingThread(const RecordingThread&) = delete;
  RecordingThread& operator=(const RecordingThread&) = delete;
  recording::Recorder& recorder() { return recorder_; }
  const fs::path& stop() {
    recorder_.request_stop();
    if (worker_.joinable()) worker_.join();
    return file_;
  }

 private:
  recording::Recorder recorder_;
  fs::path file_;
  std::thread worker_;
};

// Records 5 commands and a latched profile on domain 56.
fs::path make_recording(const fs::path& dir) {
  fs::create_directories(dir);
  const auto p = test_participant(56);
  const auto profile = profile_topic(p);
  const runtime::Writer<sst_dds::DogProfile> profile_writer(profile);
  sst_dds::DogProfile latched{};
  runtime::copy_bounded(latched.id, "dog");
  latched.anxiety = 0.9;
  profile_writer.write(latched);  // before the recorder exists: it must get it as history
  RecordingThread recording(p, {sst_dds::topics::dog_command.name, sst_dds::topics::dog_profile.name},
                            dir / "run.rec");
  const auto topic = command_topic(p);
  const runtime::Writer<sst_dds::DogCommand> writer(topic);
  // Writer and recorder share the participant: they match as the writer is created.
  EXPECT_EQ(writer.matched(), 1);
  for (int i = 0; i < 5; ++i) {
    sst_dds::DogCommand c{};
    runtime::copy_bounded(c.id, "dog");
    c.step = static_cast<std::uint64_t>(i);
    c.vx = 0.25 * i;
    writer.write(c, DDS_SECS(1000) + i * DDS_MSECS(100));  // source timestamps to preserve
  }
  EXPECT_TRUE(recording.recorder().wait_for_samples(6, 10s));
  return recording.stop();
}

TEST(Recorder, RecordsAndReplaysSamplesWithSourceTimestampsAndRestoresLatchedTopics) {
  const fs::path file = make_recording(fresh_dir("recorder"));
  const recording::Recording rec = recording::read_recording(file);
  ASSERT_EQ(rec.topics.size(), 2U);
  EXPECT_EQ(rec.topics[0].type_name, "ethoarena::sst::DogCommand");
  ASSERT_EQ(rec.samples.size(), 6U);

  const auto p = test_participant(57);
  const auto topic = command_topic(p);
  const runtime::Reader<sst_dds::DogCommand> reader(topic);
  recording::Replayer replay(p, rec);
  std::thread replayer([&] { (void)replay.run({.rate = 4.0}); });
  std::vector<std::pair<double, dds_time_t>> got;
  const auto deadline = Clock::now() + 20s;
  while (got.size() < 5 && reader.wait_for_data(deadline - Clock::now())) {
    for (const auto& s : reader.take(16)) {
      if (s.valid()) got.emplace_back(s->vx, s.info().source_timestamp);
    }
  }
  replayer.join();
  ASSERT_EQ(got.size(), 5U);
  for (int i = 0; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(got[static_cast<std::size_t>(i)].first, 0.25 * i);
    EXPECT_EQ(got[static_cast<std::size_t>(i)].second, DDS_SECS(1000) + i * DDS_MSECS(100));
  }
  // The latched profile is latched again by the replay: a reader created now still gets it.
  const auto ptopic = profile_topic(p);
  const runtime::Reader<sst_dds::DogProfile> late(ptopic);
  ASSERT_TRUE(late.wait_for_data(5s));
  const auto samples = late.take(4);
  ASSERT_FALSE(samples.empty());
  EXPECT_DOUBLE_EQ(samples.front()->anxiety, 0.9);
}

TEST(Recorder, UnknownTopicIsRejectedNamingTheKnownOnes) {
  const auto p = test_participant(58);
  try {
    recording::Recorder recorder(p, {"ethoarena/sst/nonesuch"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("unknown topic 'ethoarena/sst/nonesuch'"),
              std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ethoarena/sst/world"), std::string::npos);
  }
}

void expect_offset_error(const fs::path& bad, const std::string& content, const std::string& what,
                         const std::string& expected) {
  write_file_atomically(bad, content);
  try {
    (void)recording::read_recording(bad);
    ADD_FAILURE() << "no error for " << what;
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kParse) << what;
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(Recorder, DamagedRecordingsAreRejectedWithTheOffset) {
  const fs::path dir = fresh_dir("recorder_bad");
  const fs::path good = make_recording(dir);
  const std::string bytes = read_file(good);
  const fs::path bad = dir / "bad.rec";
  expect_offset_error(bad, bytes.substr(0, bytes.size() - 7), "truncated", "offset");
  std::string flipped = bytes;
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 8; ++i)
    flipped[i] = static_cast<char>(0xFF);
  expect_offset_error(bad, flipped, "overwritten bytes", "offset");
  expect_offset_error(bad, "garbage that is not a recording", "garbage", "offset 0:");
  expect_offset_error(bad, bytes + bytes, "data after the footer", "data after the footer");
}

// The little-endian u32 at `at` (the recording format's frame fields, read directly).
std::uint32_t u32_at(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return v;
}

// A payload with an intact checksum that is no sample of its type (a writer's bug, an edited
// file): found when the file is read, at its block's offset, before anything is decoded.
TEST(Recorder, PayloadThatDoesNotDecodeIsRejectedAtItsOffsetBeforeReplay) {
  const fs::path dir = fresh_dir("recorder_payload");
  recording::Recording good = recording::read_recording_file(make_recording(dir));
  const auto victim = std::find_if(good.samples.begin(), good.samples.end(),
                                   [](const auto& s) { return s.topic == 0; });
  ASSERT_NE(victim, good.samples.end());
  // Keep the header, cut the body short: CDR that ends inside the struct.
  victim->cdr = victim->cdr.substr(0, 10);
  const fs::path bad = dir / "bad_payload.rec";
  {
    recording::WriterOptions one_chunk;
    one_chunk.flush_samples = 1000;
    recording::RecordingWriter writer(bad, {good.topics, good.start_ns, good.domain_id}, one_chunk);
    for (const auto& s : good.samples)
      writer.add(s);
    writer.finish(good.start_ns);
  }
  // Every sample is in the second block, right after the 20-byte frame and body of the header.
  const std::string bytes = read_file(bad);
  const std::size_t offset = 20 + u32_at(bytes, 8);
  try {
    (void)recording::read_recording(bad);
    ADD_FAILURE() << "no error for a short payload";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kParse);
    EXPECT_NE(std::string(e.what()).find(fmt::format(
                  "{}: offset {}: sample of 'ethoarena/sst/dog/command': payload is not a valid "
                  "ethoarena::sst::DogCommand",
                  bad.string(), offset)),
              std::string::npos)
        << e.what();
  }

  // A Recording built in memory is checked by the Replayer before it writes anything.
  recording::Recording rec = recording::read_recording(make_recording(dir / "again"));
  rec.samples.back().cdr.resize(6);
  const auto p = test_participant(57);
  const auto topic = command_topic(p);
  const runtime::Reader<sst_dds::DogCommand> reader(topic);
  EXPECT_THROW({ const recording::Replayer replayer(p, rec); }, Error);
  EXPECT_TRUE(reader.take(16).empty());
}

TEST(Recorder, DisposeAndUnregisterAreRecordedAndReplayed) {
  const fs::path dir = fresh_dir("recorder_dispose");
  fs::create_directories(dir);
  fs::path file;
  {
    const auto p = test_participant(81);
    const auto topic = pose_topic(p);
    RecordingThread recording(p, {sst_dds::topics::pose.name}, dir / "poses.rec");
    // Unregister without dispose: the writer leaves the instance alive for other writers.
    const runtime::Qos base(sst_dds::topics::pose.qos);
    dds_qos_t* q = dds_create_qos();
    dds_copy_qos(q, base.get());
    dds_qset_writer_data_lifecycle(q, false);
    const dds_entity_t writer = dds_create_writer(p.handle(), topic.handle(), q, nullptr);
    dds_delete_qos(q);
    ASSERT_GT(writer, 0);
    std::map<std::string, sst_dds::DevicePose> poses;
    for (const char* id : {"owner", "stranger", "toy"}) {
      sst_dds::DevicePose pose{};
      runtime::copy_bounded(pose.id, id);
      pose.x = 1.0;
      poses[id] = pose;
      ASSERT_EQ(dds_write(writer, &pose), DDS_RETCODE_OK);
    }
    ASSERT_EQ(dds_dispose(writer, &poses["owner"]), DDS_RETCODE_OK);
    ASSERT_EQ(dds_unregister_instance(writer, &poses["stranger"]), DDS_RETCODE_OK);
    ASSERT_TRUE(recording.recorder().wait_for_samples(5, 10s));
    file = recording.stop();
    (void)dds_delete(writer);
  }
  const recording::Recording rec = recording::read_recording(file);
  std::map<std::uint32_t, int> changes;
  for (const auto& s : rec.samples) {
    if (!s.valid_data) ++changes[s.instance_state];
  }
  EXPECT_EQ(changes[static_cast<std::uint32_t>(recording::InstanceState::kDisposed)], 1);
  EXPECT_EQ(changes[static_cast<std::uint32_t>(recording::InstanceState::kNoWriters)], 1);

  const auto p = test_participant(82);
  const auto topic = pose_topic(p);
  const runtime::Reader<sst_dds::DevicePose> reader(topic);
  recording::Replayer replay(p, rec);
  const auto stats = replay.run({.rate = 0});
  EXPECT_EQ(stats.written, 3U);
  EXPECT_EQ(stats.disposed, 1U);
  EXPECT_EQ(stats.unregistered, 1U);
  std::map<std::string, std::uint32_t> state;
  const auto deadline = Clock::now() + 10s;
  const auto seen_all = [&] {
    return state["owner"] == DDS_IST_NOT_ALIVE_DISPOSED &&
           state["stranger"] == DDS_IST_NOT_ALIVE_NO_WRITERS && state["toy"] == DDS_IST_ALIVE;
  };
  while (!seen_all() && reader.wait_for_data(deadline - Clock::now())) {
    for (const auto& s : reader.take(16))
      state[std::string(sst_dds::view(s->id))] = s.info().instance_state;
  }
  EXPECT_EQ(state["owner"], DDS_IST_NOT_ALIVE_DISPOSED);
  EXPECT_EQ(state["stranger"], DDS_IST_NOT_ALIVE_NO_WRITERS);
  EXPECT_EQ(state["toy"], DDS_IST_ALIVE);
}

}  // namespace
}  // namespace ethoarena::testing
