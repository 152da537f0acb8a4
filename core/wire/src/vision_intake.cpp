#include "ethoarena/wire/vision_intake.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "yaml_document.hpp"

namespace ethoarena::wire {

TagMap TagMap::load(const std::filesystem::path& file) {
  return parse(read_file(file), file.string());
}

TagMap TagMap::from_argument(const std::string& file_or_yaml) {
  const auto first = file_or_yaml.find_first_not_of(" \t");
  if (first != std::string::npos && file_or_yaml[first] == '{') return parse(file_or_yaml, "--map");
  return load(file_or_yaml);
}

TagMap TagMap::parse(const std::string& yaml, const std::string& name) {
  const YAML::Node root = detail::load_yaml_document(yaml, name);
  // A document that is not a map (a bare word, a list) has no 'tags': yaml-cpp would throw a
  // BadSubscript for root["tags"] on it.
  const YAML::Node tags = root.IsMap() ? root["tags"] : YAML::Node{};
  if (!tags || !tags.IsMap()) {
    throw Error(ErrorCategory::kValidation, SourceLocation{name, 0, 0},
                "expected a 'tags' map of tag id: device");
  }
  std::map<std::uint32_t, std::string> out;
  for (const auto& entry : tags) {
    const int line = entry.first.Mark().line + 1;
    try {
      const auto tag = entry.first.as<std::uint32_t>();
      auto device = entry.second.as<std::string>();
      if (device.empty() || device.size() > 32) {
        throw Error(ErrorCategory::kValidation, SourceLocation{name, line, 0},
                    "device id must have 1 to 32 characters");
      }
      if (!out.emplace(tag, std::move(device)).second) {
        throw Error(ErrorCategory::kValidation, SourceLocation{name, line, 0}, "duplicate tag id");
      }
    } catch (const YAML::Exception&) {
      throw Error(ErrorCategory::kValidation, SourceLocation{name, line, 0},
                  "expected '<tag id>: <device id>' with a non-negative integer tag id");
    }
  }
  float min_confidence = 0.5F;
  if (const YAML::Node c = root["min_confidence"]) {
    try {
      min_confidence = c.as<float>();
    } catch (const YAML::Exception&) {
      min_confidence = -1.0F;
    }
    if (!(min_confidence >= 0.0F && min_confidence <= 1.0F)) {
      throw Error(ErrorCategory::kValidation, SourceLocation{name, c.Mark().line + 1, 0},
                  "min_confidence must be a number in [0, 1]");
    }
  }
  return TagMap(std::move(out), min_confidence);
}

const std::string* TagMap::device(std::uint32_t tag) const noexcept {
  const auto it = tags_.find(tag);
  return it == tags_.end() ? nullptr : &it->second;
}

void VisionIntake::count(DecodeStatus status) noexcept {
  ++stats_.malformed;
  switch (status) {
    case DecodeStatus::kTruncated:
      ++stats_.truncated;
      break;
    case DecodeStatus::kOversized:
      ++stats_.oversized;
      break;
    case DecodeStatus::kWrongMagic:
    case DecodeStatus::kWrongKind:
      ++stats_.wrong_magic;
      break;
    case DecodeStatus::kWrongVersion:
      ++stats_.wrong_version;
      break;
    default:
      break;
  }
}

bool VisionIntake::admit(std::uint64_t seq, std::uint64_t source) noexcept {
  const auto follows = [&](std::uint64_t reference) {
    return seq > reference && seq - reference <= config_.max_seq_jump;
  };
  if (!last_seq_ || follows(*last_seq_)) {
    last_seq_ = seq;
    candidate_.reset();
    return true;
  }
  if (candidate_ && candidate_->source == source && follows(candidate_->seq)) {
    ++candidate_->count;
    candidate_->seq = seq;
  } else {
    candidate_ = Candidate{.source = source, .seq = seq, .count = 1};
  }
  if (candidate_->count >= std::max<std::uint64_t>(config_.resync_packets, 1)) {
    ++stats_.resyncs;
    last_seq_ = seq;
    candidate_.reset();
    return true;
  }
  if (seq <= *last_seq_) {
    ++stats_.out_of_order;
  } else {
    ++stats_.seq_jumps;
  }
  return false;
}

VisionIntake::Result VisionIntake::process(std::span<const std::vector<std::byte>> datagrams,
                                           std::span<const std::uint64_t> sources,
                                           std::uint64_t now_us) {
  Result result;
  std::optional<VisionFrame> newest;
  for (std::size_t i = 0; i < datagrams.size(); ++i) {
    ++stats_.received;
    Decoded<VisionFrame> decoded = decode_vision(datagrams[i]);
    if (!decoded.ok()) {
      count(decoded.status);
      continue;
    }
    if (!admit(decoded.value->seq, i < sources.size() ? sources[i] : 0)) continue;
    // The newest accepted packet is the last one accepted: acceptance follows the sequence.
    if (newest) ++stats_.dropped;  // superseded in the same cycle
    newest = std::move(*decoded.value);
  }
  if (!newest) return result;
  if (config_.max_age_us != 0 && now_us > newest->capture_time_us &&
      now_us - newest->capture_time_us > config_.max_age_us) {
    ++stats_.stale;
    return result;
  }
  ++stats_.published;
  for (const TaggedObject& object : newest->objects) {
    const std::string* device = map_.device(object.id);
    if (device == nullptr) {
      ++stats_.unknown_tags;
      continue;
    }
    if (object.confidence < map_.min_confidence()) {
      ++stats_.low_confidence;
      continue;
    }
    const Pose2 room = calibration_.is_identity() ? object.pose : calibration_.apply(object.pose);
    if (!std::isfinite(room.x) || !std::isfinite(room.y) || !std::isfinite(room.heading)) {
      ++stats_.unplaceable;
      continue;
    }
    result.poses.push_back({.device = *device,
                            .pose = room,
                            .confidence = object.confidence,
                            .capture_time_us = newest->capture_time_us});
  }
  result.frame = std::move(newest);
  return result;
}

}  // namespace ethoarena::wire
