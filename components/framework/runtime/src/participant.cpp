#include "ethoarena/runtime/participant.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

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

std::string default_dds_config() {
  namespace fs = std::filesystem;
  const fs::path relative = fs::path("deploy") / "cyclonedds" / "loopback.xml";
  std::vector<std::string> looked;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      if (fs::is_regular_file(dir / relative, ec)) return "file://" + (dir / relative).string();
      if (dir == dir.parent_path()) break;
    }
    looked.push_back((exe.parent_path() / "…" / relative).string());
  }
  const fs::path built_from = fs::path(ETHOARENA_DEFAULT_DDS_CONFIG);
  if (fs::is_regular_file(built_from, ec)) return "file://" + built_from.string();
  looked.push_back(built_from.string());
  throw Error(ErrorCategory::kIo,
              fmt::format("no default DDS configuration (looked for {}): set CYCLONEDDS_URI",
                          fmt::join(looked, ", ")));
}

std::optional<std::string> effective_dds_config(const DomainOptions& options) {
  if (options.config) return options.config;
  if (const char* uri = std::getenv("CYCLONEDDS_URI"); uri != nullptr && *uri != '\0')
    return std::nullopt;
  return default_dds_config();
}

Participant::Participant(const DomainOptions& options)
    : domain_id_(resolve_domain(options.domain_id)) {
  const std::optional<std::string> config = effective_dds_config(options);
  dds_entity_t created = 0;
  if (config) {
    if (domain_id_ == DDS_DOMAIN_DEFAULT) domain_id_ = 0;
    explicit_domain_ = true;
    created = dds_create_domain(domain_id_, config->c_str());
    // An existing domain with that id in this process (another Participant) is fine: share it.
    if (created < 0 && created != DDS_RETCODE_PRECONDITION_NOT_MET) {
      dds_check(created, fmt::format("dds_create_domain({}, {})", domain_id_, *config));
    }
  }
  participant_ = dds_create_participant(domain_id_, nullptr, nullptr);
  if (participant_ < 0) {
    const dds_return_t rc = participant_;
    participant_ = 0;
    if (created > 0) dds_delete(created);
    const char* uri = std::getenv("CYCLONEDDS_URI");
    std::string hint;
    if (!options.config && config) {
      hint = fmt::format(" (default config {}; CYCLONEDDS_URI is not set)", *config);
    } else if (!options.config && uri != nullptr) {
      hint = fmt::format(" (check CYCLONEDDS_URI='{}')", uri);
    }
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
    : explicit_domain_(std::exchange(other.explicit_domain_, false)),
      participant_(std::exchange(other.participant_, 0)),
      domain_id_(other.domain_id_) {}

Participant::~Participant() {
  if (participant_ <= 0) return;
  // A domain made by dds_create_domain lives until it is deleted (Cyclone deletes only the
  // domains it made itself with their last participant): the last participant in it deletes it.
  const dds_entity_t domain = explicit_domain_ ? dds_get_parent(participant_) : 0;
  (void)dds_delete(participant_);
  if (domain > 0 && dds_get_children(domain, nullptr, 0) == 0) (void)dds_delete(domain);
}

}  // namespace ethoarena::runtime
