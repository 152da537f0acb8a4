#pragma once
/// @file
/// A DDS domain participant. It owns every entity created under it (Cyclone deletes children with
/// their participant); Topic/Reader/Writer handles also delete themselves, whichever goes first.

#include <dds/dds.h>

#include <optional>
#include <string>

namespace ethoarena::runtime {

struct DomainOptions {
  /// Domain id; unset = $ETHOARENA_DOMAIN, else Cyclone's default (0 or the config's Domain id).
  std::optional<int> domain_id;
  /// A complete `<CycloneDDS>…</CycloneDDS>` XML string (or a file:// URI) used instead of
  /// $CYCLONEDDS_URI, via dds_create_domain. Tests use it to be independent of the environment.
  std::optional<std::string> config;
};

/// $ETHOARENA_DOMAIN when set (throws Error(kUsage) if it is not an integer in 0..232).
[[nodiscard]] std::optional<int> domain_from_environment();
/// `explicit_id`, else $ETHOARENA_DOMAIN, else DDS_DOMAIN_DEFAULT.
[[nodiscard]] dds_domainid_t resolve_domain(std::optional<int> explicit_id);

class Participant {
 public:
  explicit Participant(const DomainOptions& options = {});
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  Participant(Participant&& other) noexcept;
  Participant& operator=(Participant&&) = delete;

  [[nodiscard]] dds_entity_t handle() const noexcept { return participant_; }
  [[nodiscard]] dds_domainid_t domain_id() const noexcept { return domain_id_; }

 private:
  dds_entity_t domain_ = 0;  ///< only when created from `config`
  dds_entity_t participant_ = 0;
  dds_domainid_t domain_id_ = 0;
};

}  // namespace ethoarena::runtime
