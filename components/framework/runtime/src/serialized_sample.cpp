#include "ethoarena/runtime/serialized_sample.hpp"

#include <dds/ddsi/ddsi_cdrstream.h>
#include <fmt/format.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {

CdrCheck check_serialized(const dds_topic_descriptor_t& type, std::string_view cdr) {
  if (cdr.size() < 4) return {0, "no encapsulation header"};
  if (cdr.size() > 0xFFFFFFF0U) return {0, "payload too large"};
  // Encapsulation header: 2 bytes representation id (big-endian), 2 bytes options.
  const unsigned id = static_cast<unsigned>(static_cast<unsigned char>(cdr[0])) << 8 |
                      static_cast<unsigned char>(cdr[1]);
  std::uint32_t xcdr = 0;
  if (id == 0x0001 || id == 0x0003) xcdr = 1;
  if (id == 0x0007 || id == 0x0009 || id == 0x000b) xcdr = 2;
  if (xcdr == 0) {
    return {0, fmt::format("representation {:#06x} not supported (little-endian XCDR1/XCDR2 only)",
                           id)};
  }
  std::string body(cdr.substr(4));  // normalize may rewrite what it checks
  std::uint32_t end = 0;
  if (dds_stream_normalize_data(body.data(), &end, static_cast<std::uint32_t>(body.size()), false,
                                xcdr, type.m_ops) == nullptr) {
    return {0, fmt::format("payload is not a valid {} ({} bytes)", type.m_typename, cdr.size())};
  }
  return {xcdr, {}};
}

DecodedSample::DecodedSample(const dds_topic_descriptor_t& type, std::string_view cdr,
                             const CdrCheck& check)
    : type_(&type), buffer_(type.m_size, 0) {
  if (!check.ok() || check.xcdr == 0 || cdr.size() < 4) {
    throw Error(ErrorCategory::kValidation,
                fmt::format("decoding an unchecked {} payload", type.m_typename));
  }
  dds_istream_t in;
  dds_istream_init(&in, static_cast<std::uint32_t>(cdr.size() - 4), cdr.data() + 4, check.xcdr);
  // The normaliser accepted these bytes, so the reader cannot run past them; it has no status.
  (void)dds_stream_read(&in, reinterpret_cast<char*>(buffer_.data()), type.m_ops);
  dds_istream_fini(&in);
}

DecodedSample::~DecodedSample() {
  dds_sample_free(buffer_.data(), type_, DDS_FREE_CONTENTS);
}

}  // namespace ethoarena::runtime
