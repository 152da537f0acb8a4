#pragma once
/// @file
/// What the vision adapter does with the datagrams it found queued in one cycle: decode them all
/// (so that every bad packet is counted), keep only the newest valid one (the positioning system
/// sends faster than the model reads; older positions are worthless), refuse packets whose sequence
/// number does not follow the last accepted one or that are too old to use, and map tag ids to
/// devices.
///
/// Sequence numbers: a packet is accepted when its `seq` lies in (last, last + max_seq_jump]. Any
/// other packet (not after the last one: `out_of_order`; further ahead: `seq_jumps`) is refused, so
/// one spoofed or corrupted packet can neither move a pose nor make the genuine stream look old.
/// Refused packets are remembered as a candidate stream: when `resync_packets` consecutive refused
/// packets come from one source and each follows the one before it (by 1 to max_seq_jump), the
/// last of them is accepted and becomes the new reference (`resyncs`): a positioning system that
/// restarted with a new sequence base is followed again after that many packets. Any accepted
/// packet ends a candidate. The very first packet is accepted as it is.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "ethoarena/wire/calibration.hpp"
#include "ethoarena/wire/messages.hpp"
#include "ethoarena/wire/packet.hpp"

namespace ethoarena::wire {

/// Tag id → device id (the key of the pose topics, e.g. "owner", "stranger", "toy", "dog").
class TagMap {
 public:
  TagMap() = default;
  explicit TagMap(std::map<std::uint32_t, std::string> tags, float min_confidence = 0.5F)
      : tags_(std::move(tags)), min_confidence_(min_confidence) {}

  /// Reads a YAML file: `tags: {1: owner, 2: stranger, 3: toy, 10: dog}` and optional
  /// `min_confidence: 0.5`. Throws ethoarena::Error (parse/validation) naming the file.
  [[nodiscard]] static TagMap load(const std::filesystem::path& file);
  [[nodiscard]] static TagMap parse(const std::string& yaml, const std::string& name = "<string>");
  /// A --map value: a file name, or the YAML itself when it starts with '{' (launch files inline
  /// it:
  /// `--map "{tags: {1: owner, 10: dog}}"`).
  [[nodiscard]] static TagMap from_argument(const std::string& file_or_yaml);

  [[nodiscard]] const std::string* device(std::uint32_t tag) const noexcept;
  [[nodiscard]] float min_confidence() const noexcept { return min_confidence_; }
  [[nodiscard]] const std::map<std::uint32_t, std::string>& tags() const noexcept { return tags_; }

 private:
  std::map<std::uint32_t, std::string> tags_;
  float min_confidence_ = 0.5F;
};

struct IntakeStats {
  std::uint64_t received = 0;      ///< datagrams read from the socket
  std::uint64_t published = 0;     ///< frames handed on
  std::uint64_t dropped = 0;       ///< valid, but a newer one arrived in the same cycle
  std::uint64_t stale = 0;         ///< newest of its cycle, but older than max_age
  std::uint64_t out_of_order = 0;  ///< refused: sequence number not after the last accepted one
  std::uint64_t seq_jumps = 0;     ///< refused: more than max_seq_jump after the last accepted one
  std::uint64_t resyncs = 0;       ///< times a consecutive candidate stream became the reference
  std::uint64_t refused_source =
      0;  ///< from a source the transport does not allow (see count_refused_source)
  std::uint64_t malformed = 0;  ///< every decode failure (the kinds below add up to this)
  std::uint64_t truncated = 0;
  std::uint64_t oversized = 0;
  std::uint64_t wrong_magic = 0;
  std::uint64_t wrong_version = 0;
  std::uint64_t unknown_tags = 0;    ///< objects whose tag is not in the map
  std::uint64_t low_confidence = 0;  ///< objects below the map's min_confidence
  /// Objects whose calibrated room position is not a finite number (a coordinate so large that
  /// the calibration overflows it): dropped. Not on VisionStats; the adapter logs it.
  std::uint64_t unplaceable = 0;
  friend bool operator==(const IntakeStats&, const IntakeStats&) = default;
};

struct DevicePose {
  std::string device;
  Pose2 pose;
  float confidence = 0.0F;
  std::uint64_t capture_time_us = 0;
};

struct IntakeConfig {
  /// Packets whose capture time is further than this behind the receiver's clock are stale; 0 =
  /// never (when the positioning system's clock is not synchronised with ours).
  std::uint64_t max_age_us = 0;
  /// A packet at most this far after the last accepted one is accepted (lost packets leave gaps; a
  /// sender numbers every frame it takes, at 30 Hz 100 is 3.3 s of frames).
  std::uint64_t max_seq_jump = 100;
  /// Consecutive, mutually consistent packets of one source that re-synchronise the sequence
  /// (>= 1; 1 accepts every jump at once, which only a test or benchmark wants).
  std::uint64_t resync_packets = 3;
};

class VisionIntake {
 public:
  /// `calibration` carries every published pose from the positioning system's frame into the
  /// room's (identity by default: poses pass bit for bit).
  explicit VisionIntake(TagMap map, IntakeConfig config = {}, Calibration calibration = {})
      : map_(std::move(map)), config_(config), calibration_(calibration) {}

  struct Result {
    std::optional<VisionFrame> frame;  ///< the newest valid frame of this cycle, if any
    std::vector<DevicePose> poses;     ///< its objects mapped to devices
  };
  /// One cycle: every datagram queued since the previous cycle, oldest first. `sources[i]` names
  /// the sender of `datagrams[i]` (any stable key, e.g. IPv4 address and port); when `sources` is
  /// shorter, the missing ones count as source 0.
  [[nodiscard]] Result process(std::span<const std::vector<std::byte>> datagrams,
                               std::span<const std::uint64_t> sources, std::uint64_t now_us);
  /// All datagrams from one source.
  [[nodiscard]] Result process(std::span<const std::vector<std::byte>> datagrams,
                               std::uint64_t now_us) {
    return process(datagrams, {}, now_us);
  }

  /// Counts one datagram that the transport already rejected (too big for its buffer).
  void count_oversized() noexcept {
    ++stats_.received;
    ++stats_.malformed;
    ++stats_.oversized;
  }

  /// Counts one datagram that the transport refused for its sender's address (not on the allow
  /// list).
  void count_refused_source() noexcept {
    ++stats_.received;
    ++stats_.refused_source;
  }

  [[nodiscard]] const IntakeStats& stats() const noexcept { return stats_; }
  [[nodiscard]] const TagMap& map() const noexcept { return map_; }
  [[nodiscard]] const Calibration& calibration() const noexcept { return calibration_; }

 private:
  void count(DecodeStatus status) noexcept;
  /// The sequence rule above for one decoded packet: true when it is accepted.
  [[nodiscard]] bool admit(std::uint64_t seq, std::uint64_t source) noexcept;

  /// Refused packets that may be a restarted sender.
  struct Candidate {
    std::uint64_t source = 0;
    std::uint64_t seq = 0;
    std::uint64_t count = 0;
  };

  TagMap map_;
  IntakeConfig config_;
  Calibration calibration_;
  IntakeStats stats_;
  std::optional<std::uint64_t> last_seq_;
  std::optional<Candidate> candidate_;
};

}  // namespace ethoarena::wire
