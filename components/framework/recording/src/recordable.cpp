#include "ethoarena/recording/recordable.hpp"

#include <fmt/format.h>

#include "ethoarena/common/error.hpp"
#include "ethoarena/homecare_dds/topics.hpp"
#include "ethoarena/ispace_dds/topics.hpp"
#include "ethoarena/runtime/runtime_types.hpp"
#include "ethoarena/sst_dds/topics.hpp"

namespace ethoarena::recording {

std::vector<RecordableTopic> recordable_topic_table() {
  std::vector<RecordableTopic> out = sst_dds::all_topics();
  const auto& ispace = ispace_dds::all_topics();
  out.insert(out.end(), ispace.begin(), ispace.end());
  const auto& homecare = homecare_dds::all_topics();
  out.insert(out.end(), homecare.begin(), homecare.end());
  out.push_back(runtime::erased(runtime::topics::heartbeat));
  out.push_back(runtime::erased(runtime::topics::clock_tick));
  out.push_back(runtime::erased(runtime::topics::clock_ack));
  return out;
}

std::vector<std::string> recordable_topics() {
  std::vector<std::string> out;
  for (const auto& k : recordable_topic_table())
    out.push_back(k.name);
  return out;
}

const RecordableTopic& find_recordable(const std::vector<RecordableTopic>& table,
                                       const std::string& name) {
  for (const auto& k : table) {
    if (k.name == name) return k;
  }
  std::vector<std::string> names;
  for (const auto& k : table)
    names.push_back(k.name);
  throw Error(ErrorCategory::kValidation,
              fmt::format("unknown topic '{}' (recordable: {})", name, fmt::join(names, ", ")));
}

std::vector<runtime::CdrCheck> check_recording(const Recording& recording,
                                               const std::string& name) {
  const auto table = recordable_topic_table();
  std::vector<const dds_topic_descriptor_t*> types;
  for (const auto& t : recording.topics) {
    const RecordableTopic& k = find_recordable(table, t.name);
    if (k.descriptor->m_typename != t.type_name) {
      throw Error(ErrorCategory::kParse,
                  fmt::format("{}: offset 0: topic '{}' has type {} here, {} in the recording",
                              name, t.name, k.descriptor->m_typename, t.type_name));
    }
    types.push_back(k.descriptor);
  }
  std::vector<runtime::CdrCheck> checks(recording.samples.size());
  for (std::size_t i = 0; i < recording.samples.size(); ++i) {
    const RecordedSample& s = recording.samples[i];
    if (s.topic >= types.size()) {
      throw Error(
          ErrorCategory::kParse,
          fmt::format("{}: offset {}: sample {}: unknown topic id {}", name, s.offset, i, s.topic));
    }
    if (s.key_only) continue;
    // The block checksum only proves the bytes are the ones written; they must also be a sample
    // of the topic's type before anything decodes them.
    checks[i] = runtime::check_serialized(*types[s.topic], s.cdr);
    if (!checks[i].ok()) {
      throw Error(ErrorCategory::kParse,
                  fmt::format("{}: offset {}: sample of '{}': {} (sample {} of the recording)",
                              name, s.offset, recording.topics[s.topic].name, checks[i].error, i));
    }
  }
  return checks;
}

Recording read_recording(const std::filesystem::path& file, ReadMode mode) {
  Recording rec = read_recording_file(file, mode);
  (void)check_recording(rec, file.string());
  return rec;
}

}  // namespace ethoarena::recording
