#pragma once
/// @file
/// ethoarena's QoS presets (docs/runtime.md, "QoS presets"; the topic table in docs/interop.md),
/// restated as a Fast DDS user would: the policies that decide matching (reliability, durability,
/// liveliness, lifespan) are the ones our topics use; readers keep all samples they get.

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <optional>

namespace interop {

struct Preset {
  bool reliable = true;
  int depth = 1;  // writer keep-last depth; 0 keep-all
  bool transient_local = false;
  std::optional<int> liveliness_ms;
  std::optional<int> lifespan_ms;
};

namespace presets {
inline constexpr Preset kState{true, 1, true, 2000, std::nullopt};
inline constexpr Preset kWorld{true, 8, true, 2000, std::nullopt};
inline constexpr Preset kParameter{true, 1, true, std::nullopt, std::nullopt};
inline constexpr Preset kHeartbeat{true, 1, true, 1000, std::nullopt};
inline constexpr Preset kFrame{true, 1, false, std::nullopt, std::nullopt};
inline constexpr Preset kDogCommand{true, 8, false, std::nullopt, 300};
inline constexpr Preset kOperatorCommand{true, 16, false, std::nullopt, 300};
inline constexpr Preset kDeviceIntent{true, 0, false, std::nullopt, std::nullopt};
// ROS 2's profiles, as the bridge offers them
inline constexpr Preset kRosDefault{true, 10, false, std::nullopt, std::nullopt};
inline constexpr Preset kRosLatched{true, 1, true, std::nullopt, std::nullopt};
inline constexpr Preset kRosTf{true, 100, false, std::nullopt, std::nullopt};
}  // namespace presets

inline eprosima::fastrtps::Duration_t millis(int ms) {
  return {ms / 1000, static_cast<std::uint32_t>((ms % 1000) * 1000000)};
}

inline eprosima::fastdds::dds::DataReaderQos reader_qos(const Preset& p) {
  namespace dds = eprosima::fastdds::dds;
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind =
      p.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.durability().kind =
      p.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  if (p.liveliness_ms) {
    q.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = millis(*p.liveliness_ms);
  }
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  return q;
}

inline eprosima::fastdds::dds::DataWriterQos writer_qos(const Preset& p) {
  namespace dds = eprosima::fastdds::dds;
  dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
  q.reliability().kind =
      p.reliable ? dds::RELIABLE_RELIABILITY_QOS : dds::BEST_EFFORT_RELIABILITY_QOS;
  q.reliability().max_blocking_time = millis(100);
  q.durability().kind =
      p.transient_local ? dds::TRANSIENT_LOCAL_DURABILITY_QOS : dds::VOLATILE_DURABILITY_QOS;
  if (p.depth == 0) {
    q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  } else {
    q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = p.depth;
  }
  if (p.liveliness_ms) {
    q.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = millis(*p.liveliness_ms);
    q.liveliness().announcement_period = millis(*p.liveliness_ms / 3);
  }
  if (p.lifespan_ms) q.lifespan().duration = millis(*p.lifespan_ms);
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  return q;
}

}  // namespace interop
