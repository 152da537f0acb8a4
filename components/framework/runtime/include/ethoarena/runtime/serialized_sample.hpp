#pragma once
/// @file
/// Samples as serialized bytes (the encapsulation header and XCDR that Cyclone sends on the wire):
/// what a type-erased reader takes, checking such bytes against a type before anything decodes
/// them, and decoding checked bytes into an owned C sample a writer can write.

#include <dds/dds.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ethoarena::runtime {

/// One taken sample, serialized.
struct SerializedSample {
  /// Encapsulation header + CDR of the whole sample. For an instance-state change
  /// (`info.valid_data` false) a whole sample of which only the key fields are set, or only the
  /// key when `key_only`.
  std::string cdr;
  dds_sample_info_t info{};
  /// `cdr` holds just the serialized key: the reader had not seen a valid sample of the topic
  /// yet, so it could not turn the key into a whole sample.
  bool key_only = false;
};

/// The outcome of check_serialized.
struct CdrCheck {
  std::uint32_t xcdr = 0;  ///< XCDR version (1 or 2) when valid
  std::string error;       ///< why the bytes are no sample of the type; empty when valid
  [[nodiscard]] bool ok() const noexcept { return error.empty(); }
};

/// Checks that `cdr` is a sample of `type` with Cyclone's own normaliser (what it runs on network
/// data): bytes that pass can be decoded safely. Little-endian XCDR1/XCDR2 only.
[[nodiscard]] CdrCheck check_serialized(const dds_topic_descriptor_t& type, std::string_view cdr);

/// Bytes that passed check_serialized, decoded into an owned C sample of the type (its strings
/// and sequences are freed with it).
class DecodedSample {
 public:
  /// `check` must be check_serialized(type, cdr) and ok(); throws Error (validation) otherwise.
  DecodedSample(const dds_topic_descriptor_t& type, std::string_view cdr, const CdrCheck& check);
  ~DecodedSample();
  DecodedSample(const DecodedSample&) = delete;
  DecodedSample& operator=(const DecodedSample&) = delete;
  DecodedSample(DecodedSample&&) = delete;
  DecodedSample& operator=(DecodedSample&&) = delete;

  [[nodiscard]] const void* get() const noexcept { return buffer_.data(); }
  /// The sample as its idlc-generated struct (T must be the type's struct).
  template <class T>
  [[nodiscard]] const T& as() const noexcept {
    return *reinterpret_cast<const T*>(buffer_.data());
  }

 private:
  const dds_topic_descriptor_t* type_;
  std::vector<unsigned char> buffer_;
};

}  // namespace ethoarena::runtime
