#include "ethoarena/runtime/participant.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdlib>
#include <string>
#include <utility>

#include "ethoarena/common/error.hpp"
#include "ethoarena/runtime/dds_error.hpp"

namespace ethoarena::runtime {

std::optional<int> domain_from_environment() {
  const char* text = std::getenv("ETHOARENA_DOMAIN");
  if (text == nullptr || *text == '\0') return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long id = std::strtol(text, &end, 10);
  if (errno != 0 || *end != '\0' || id < 0 || id > 232) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("ETHOARENA_DOMAIN='{}' is not a domain id (0..232)", text));
  }
  return static_cast<int>(id);
}

dds_domainid_t resolve_domain(std::optional<int> explicit_id) {
  if (explicit_id) {
    if (*explicit_id < 0 || *explicit_id > 232) {
      throw Error(ErrorCategory::kUsage,
                  fmt::format("domain id {} is out of range (0..232)", *explicit_id));
    }
    return static_cast<dds_domainid_t>(*explicit_id);
  }
  if (const auto env = domain_from_environment()) return static_cast<dds_domainid_t>(*env);
  return DDS_DOMAIN_DEFAULT;
}

Participant::Participant(const DomainOptions& options)
    : domain_id_(resolve_domain(options.domain_id)) {
  if (options.config) {
    if (domain_id_ == DDS_DOMAIN_DEFAULT) domain_id_ = 0;
    domain_ = dds_create_domain(domain_id_, options.config->c_str());
    // An existing domain with that id in this process (another Participant) is fine: share it.
    if (domain_ < 0 && domain_ != DDS_RETCODE_PRECONDITION_NOT_MET) {
      dds_check(domain_, fmt::format("dds_create_domain({})", domain_id_));
    }
    if (domain_ < 0) domain_ = 0;
  }
  participant_ = dds_create_participant(domain_id_, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    participant_ = 0;
    if (domain_ > 0) dds_delete(domain_);
    const char* uri = std::getenv("CYCLONEDDS_URI");
    std::string hint;
    if (!options.config && uri != nullptr) hint = fmt::format(" (check CYCLONEDDS_URI='{}')", uri);
    throw Error(ErrorCategory::kMiddleware,
                fmt::format("dds_create_participant(domain {}) failed: {}{}",
                            domain_id_ == DDS_DOMAIN_DEFAULT ? std::string("default")
                                                             : std::to_string(domain_id_),
                            dds_strretcode(rc), hint));
  }
  if (domain_id_ == DDS_DOMAIN_DEFAULT) {
    dds_domainid_t actual = 0;
    if (dds_get_domainid(participant_, &actual) == DDS_RETCODE_OK) domain_id_ = actual;
  }
}

Participant::Participant(Participant&& other) noexcept
    : domain_(std::exchange(other.domain_, 0)),
      participant_(std::exchange(other.participant_, 0)),
      domain_id_(other.domain_id_) {}

Participant::~Participant() {
  if (participant_ > 0) (void)dds_delete(participant_);
  if (domain_ > 0) (void)dds_delete(domain_);
}

}  // namespace ethoarena::runtime
