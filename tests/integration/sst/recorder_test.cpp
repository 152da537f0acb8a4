#include "ethoarena/system/recorder.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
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
  return {p, sst_dds::topics::kDogCommand, sst_dds::dog_command_qos(),
          runtime::TopicType<sst_dds::DogCommand>::descriptor()};
}
runtime::Topic<sst_dds::DogProfile> profile_topic(const runtime::Participant& p) {
  return {p, sst_dds::topics::kDogProfile, sst_dds::dog_profile_qos(),
          runtime::TopicType<sst_dds::DogProfile>::descriptor()};
}

// Records 5 commands and a latched profile on domain 56, replays them on domain 57.
fs::path make_recording(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path file = dir / "run.rec";
  const auto p = test_participant(56);
  const auto profile = profile_topic(p);
  const runtime::Writer<sst_dds::DogProfile> profile_writer(profile);
  sst_dds::DogProfile latched{};
  runtime::copy_bounded(latched.id, "dog");
  latched.anxiety = 0.9;
  profile_writer.write(latched);  // before the recorder exists: it must get it as history
  system::Recorder recorder(p, {sst_dds::topics::kDogCommand, sst_dds::topics::kDogProfile});
  std::atomic<bool> stop{false};
  std::thread worker([&] { (void)recorder.record(file, Clock::now() + 30s, stop); });
  const auto topic = command_topic(p);
  const runtime::Writer<sst_dds::DogCommand> writer(topic);
  const auto deadline = Clock::now() + 10s;
  while (writer.matched() < 1 && Clock::now() < deadline)
    (void)writer.wait_for_acks(10ms);
  for (int i = 0; i < 5; ++i) {
    sst_dds::DogCommand c{};
    runtime::copy_bounded(c.id, "dog");
    c.step = static_cast<std::uint64_t>(i);
    c.vx = 0.25 * i;
    writer.write(c, DDS_SECS(1000) + i * DDS_MSECS(100));  // source timestamps to preserve
  }
  (void)writer.wait_for_acks(5s);
  while (recorder.samples() < 6 && Clock::now() < deadline)
    (void)writer.wait_for_acks(10ms);
  stop = true;
  worker.join();
  return file;
}

TEST(Recorder, RecordsAndReplaysSamplesWithSourceTimestampsAndRestoresLatchedTopics) {
  const fs::path file = make_recording(fresh_dir("recorder"));
  const system::Recording rec = system::read_recording(file);
  ASSERT_EQ(rec.topics.size(), 2U);
  EXPECT_EQ(rec.topics[0].type_name, "ethoarena::sst::DogCommand");
  ASSERT_EQ(rec.samples.size(), 6U);

  const auto p = test_participant(57);
  const auto topic = command_topic(p);
  const runtime::Reader<sst_dds::DogCommand> reader(topic);
  system::Replayer replay(p, rec);
  std::thread replayer([&] { (void)replay.run(4.0); });
  std::vector<std::pair<double, dds_time_t>> got;
  const auto deadline = Clock::now() + 20s;
  while (got.size() < 5 && Clock::now() < deadline) {
    for (const auto& s : reader.take(16)) {
      if (s.valid()) got.emplace_back(s->vx, s.info().source_timestamp);
    }
    (void)reader.wait_for_data(deadline - Clock::now());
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
    system::Recorder recorder(p, {"ethoarena/sst/nonesuch"});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kValidation);
    EXPECT_NE(std::string(e.what()).find("unknown topic 'ethoarena/sst/nonesuch'"),
              std::string::npos);
    EXPECT_NE(std::string(e.what()).find("ethoarena/sst/world"), std::string::npos);
  }
}

TEST(Recorder, DamagedRecordingsAreRejectedWithTheOffset) {
  const fs::path dir = fresh_dir("recorder_bad");
  const fs::path good = make_recording(dir);
  const std::string bytes = read_file(good);
  const auto expect_offset_error = [&](const std::string& content, const std::string& what) {
    const fs::path bad = dir / "bad.rec";
    write_file_atomically(bad, content);
    try {
      (void)system::read_recording(bad);
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      EXPECT_EQ(e.category(), ErrorCategory::kParse) << what;
      EXPECT_NE(std::string(e.what()).find("offset"), std::string::npos) << e.what();
    }
  };
  expect_offset_error(bytes.substr(0, bytes.size() - 7), "truncated");
  std::string flipped = bytes;
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 8; ++i)
    flipped[i] = static_cast<char>(0xFF);
  expect_offset_error(flipped, "overwritten bytes");
  expect_offset_error("garbage that is not a recording", "garbage");
  expect_offset_error(bytes + bytes, "data after the footer");
}

}  // namespace
}  // namespace ethoarena::testing
