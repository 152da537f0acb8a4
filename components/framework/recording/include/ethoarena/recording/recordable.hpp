#pragma once
/// @file
/// The topics `ethoarena record` knows (the SST's and the runtime's heartbeat and clock) with their
/// DDS types and QoS, and reading a recording checked against them: every topic must be one this
/// build knows, with the same type, and every payload must be a sample of its type (checked with
/// Cyclone's own normaliser, runtime::check_serialized) before anything decodes it.

#include <dds/dds.h>

#include <filesystem>
#include <string>
#include <vector>

#include "ethoarena/recording/format.hpp"
#include "ethoarena/runtime/qos.hpp"
#include "ethoarena/runtime/topic.hpp"
#include "ethoarena/runtime/serialized_sample.hpp"

namespace ethoarena::recording {

using RecordableTopic = runtime::AnyTopicSpec;

/// Every recordable topic.
[[nodiscard]] std::vector<RecordableTopic> recordable_topic_table();
/// Names of the topics the recorder knows.
[[nodiscard]] std::vector<std::string> recordable_topics();
/// The entry of `name`; Error (validation) "unknown topic 'X' (recordable: …)" otherwise.
[[nodiscard]] const RecordableTopic& find_recordable(const std::vector<RecordableTopic>& table,
                                                     const std::string& name);

/// Checks a recording (read from `name`) against this build's topics. Returns, per sample, the
/// check of its payload (key-only samples get an empty one). Throws Error (validation) for an
/// unknown topic, (parse) "NAME: offset N: …" for a type that differs or a payload that is no
/// sample of its topic's type.
[[nodiscard]] std::vector<runtime::CdrCheck> check_recording(const Recording& recording,
                                                             const std::string& name);

/// Reads a recording file (format.hpp, in `mode`) and checks it (check_recording). Throws Error
/// (parse) "FILE: offset N: …" for a damaged file — in kRecover mode only for one with no
/// readable header —, (io) for an unreadable one, (validation) for a topic this build does not
/// know.
[[nodiscard]] Recording read_recording(const std::filesystem::path& file,
                                       ReadMode mode = ReadMode::kStrict);

}  // namespace ethoarena::recording
