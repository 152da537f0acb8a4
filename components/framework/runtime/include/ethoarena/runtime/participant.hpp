#pragma once
/// @file
/// A DDS domain participant. It owns every entity created under it (Cyclone deletes children with
/// their participant); Topic/Reader/Writer handles also delete themselves, whichever goes first.
/// Its domain is created from effective_dds_config() when that is set; participants of one
/// process on one domain share it, and the last one to go deletes it.

#include <dds/dds.h>

#include <optional>
#include <string>

namespace ethoarena::runtime {

struct DomainOptions {
  /// Domain id; unset = $ETHOARENA_DOMAIN, else Cyclone's default (0 or the config's Domain id).
  std::optional<int> domain_id;
  /// A complete `<CycloneDDS>…</CycloneDDS>` XML string (or a file:// URI) used instead of
  /// $CYCLONEDDS_URI, via dds_create_domain. Tests use it to be independent of the environment.
  /// Unset: $CYCLONEDDS_URI when it is set and not empty, else default_dds_config().
  std::optional<std::string> config;
};

/// The Cyclone DDS configuration every ethoarena process uses when $CYCLONEDDS_URI is not set
/// (docs/distributed.md, "DDS configuration"): `file://…/deploy/cyclonedds/loopback.xml`, found
/// next to the running executable (walking up from its directory: the source tree of a build, or
/// an install such as /opt/ethoarena), else in the source tree this library was built from.
/// Throws Error(kIo) naming where it looked when there is none.
[[nodiscard]] std::string default_dds_config();

/// The configuration a participant created with `options` uses: options.config, else nullopt
/// when $CYCLONEDDS_URI is set and not empty (Cyclone reads it), else default_dds_config().
[[nodiscard]] std::optional<std::string> effective_dds_config(const DomainOptions& options);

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
  bool explicit_domain_ = false;  ///< the domain was made from a config string (dds_create_domain)
  dds_entity_t participant_ = 0;
  dds_domainid_t domain_id_ = 0;
};

}  // namespace ethoarena::runtime
