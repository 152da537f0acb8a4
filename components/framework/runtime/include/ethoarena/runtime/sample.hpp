#pragma once
/// @file
/// One taken sample: an owned copy of the C struct (its strings/sequences are freed with it) and
/// its sample info. Samples without valid data only report an instance-state change
/// (dispose/unregister); their key fields are still filled in, so `event()` tells which instance
/// went away.

#include <dds/dds.h>

#include <cstring>
#include <type_traits>
#include <utility>

namespace ethoarena::runtime {

enum class SampleEvent {
  kData,       ///< a valid sample
  kDisposed,   ///< a writer disposed the instance
  kNoWriters,  ///< the last writer of the instance is gone (unregistered, deleted or lost)
};

template <class T>
class Sample {
  static_assert(std::is_trivially_copyable_v<T>, "T must be an idlc-generated C struct");

 public:
  explicit Sample(const dds_topic_descriptor_t& descriptor) noexcept : descriptor_(&descriptor) {
    std::memset(static_cast<void*>(&data_), 0, sizeof data_);
    std::memset(&info_, 0, sizeof info_);
  }
  /// Adopts `contents`, which DDS filled (strings and sequences it allocated now belong to this
  /// sample; the caller zeroes its copy), with its sample info.
  Sample(const dds_topic_descriptor_t& descriptor, const T& contents,
         const dds_sample_info_t& info) noexcept
      : descriptor_(&descriptor), data_(contents), info_(info) {}
  ~Sample() { free_contents(); }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  Sample(Sample&& other) noexcept
      : descriptor_(other.descriptor_), data_(other.data_), info_(other.info_) {
    std::memset(static_cast<void*>(&other.data_), 0, sizeof other.data_);
  }
  Sample& operator=(Sample&& other) noexcept {
    if (this != &other) {
      free_contents();
      descriptor_ = other.descriptor_;
      data_ = other.data_;
      info_ = other.info_;
      std::memset(static_cast<void*>(&other.data_), 0, sizeof other.data_);
    }
    return *this;
  }

  [[nodiscard]] const T& data() const noexcept { return data_; }
  [[nodiscard]] const T* operator->() const noexcept { return &data_; }
  [[nodiscard]] const dds_sample_info_t& info() const noexcept { return info_; }
  [[nodiscard]] bool valid() const noexcept { return info_.valid_data; }
  [[nodiscard]] SampleEvent event() const noexcept {
    if (info_.valid_data) return SampleEvent::kData;
    if (info_.instance_state == DDS_IST_NOT_ALIVE_DISPOSED) return SampleEvent::kDisposed;
    return SampleEvent::kNoWriters;
  }
  /// True when the instance is still alive (has a writer and is not disposed).
  [[nodiscard]] bool instance_alive() const noexcept {
    return info_.instance_state == DDS_IST_ALIVE;
  }

  /// For Reader: the raw buffers Cyclone deserialises into.
  [[nodiscard]] T* raw_data() noexcept { return &data_; }
  [[nodiscard]] dds_sample_info_t* raw_info() noexcept { return &info_; }

 private:
  void free_contents() noexcept { dds_sample_free(&data_, descriptor_, DDS_FREE_CONTENTS); }

  const dds_topic_descriptor_t* descriptor_;
  T data_;
  dds_sample_info_t info_;
};

}  // namespace ethoarena::runtime
