#pragma once
/// @file
/// The certificates and signed documents of DDS Security for labs (docs/labs.md, "Certificates"),
/// made with OpenSSL's libcrypto: an identity CA and a permissions CA (`ethoarena security init`),
/// per lab an identity certificate and signed permissions (`ethoarena security add-lab`), the
/// signed governance document, and the `<Security>` fragment of a lab's Cyclone DDS
/// configuration that loads Cyclone's built-in plugins with them.
///
/// A security directory holds:
/// @code
///   ca/identity_ca.pem  ca/identity_ca_key.pem        the identity CA (key: keep it with the
///   admin) ca/permissions_ca.pem  ca/permissions_ca_key.pem  the permissions CA (key: likewise)
///   governance.xml  governance.p7s                    the domain rules, signed (S/MIME)
///   labs/NAME/identity.pem  labs/NAME/identity_key.pem   the lab's identity (ECDSA P-256)
///   labs/NAME/permissions.xml  labs/NAME/permissions.p7s the lab's grant, signed
/// @endcode
/// Keys are ECDSA prime256v1 (what Cyclone's authentication plugin accepts besides RSA-2048),
/// written with mode 0600. Every directory is written through StagedOutputDir (docs/safety.md).

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::security {

struct Validity {
  /// Relative to now: the certificate (and grant) is valid from now + not_before to now +
  /// not_after.
  std::chrono::seconds not_before{-std::chrono::hours(1)};
  std::chrono::seconds not_after{std::chrono::hours(24 * 365)};
};

struct InitOptions {
  std::string organisation = "ethoarena";  ///< O= of every subject
  Validity validity{.not_after = std::chrono::hours(24 * 365 * 10)};
  OutputPolicy output;  ///< how an existing directory may be replaced
};

/// `ethoarena security init --out DIR`: both CAs and the signed governance (discovery, liveliness
/// and data encrypted, join access control, no unauthenticated participants, every domain).
void init_authority(const std::filesystem::path& dir, const InitOptions& options = {});

struct LabRequest {
  std::string name;                    ///< the lab ([A-Za-z0-9_-], 1..64): CN of its certificate
  std::vector<std::string> may_write;  ///< topic patterns (fnmatch) it may publish
  std::vector<std::string> may_read;   ///< topic patterns it may subscribe to
  Validity validity;
  OutputPolicy output;
};

/// `ethoarena security add-lab NAME`: the lab's key, identity certificate (signed by the identity
/// CA of `dir`) and permissions (signed by the permissions CA) in dir/labs/NAME. Throws Error
/// (kIo when `dir` is not an initialised security directory, kUsage for a bad name).
void add_lab(const std::filesystem::path& dir, const LabRequest& request);

/// The files of one lab.
struct LabFiles {
  std::filesystem::path identity_ca, identity, identity_key, permissions_ca, governance,
      permissions;
};
[[nodiscard]] LabFiles lab_files(const std::filesystem::path& dir, const std::string& lab);

/// Checks that a lab can join: every file is there, its certificate was issued by the identity
/// CA and is valid now, its permissions and the governance carry the permissions CA's signature.
/// Returns the problems (empty: fine), each naming the file.
[[nodiscard]] std::vector<std::string> check_lab(const std::filesystem::path& dir,
                                                 const std::string& lab);

/// The directory holding Cyclone DDS's security plugins (libdds_security_auth.so, …):
/// $ETHOARENA_DDS_SECURITY_LIB_DIR, else Debian's libddsc0debian directory, else /usr/local/lib
/// or /usr/lib. Throws Error (kIo) when none holds them.
[[nodiscard]] std::filesystem::path plugin_dir();

/// The `<Security>` element of a lab's Cyclone DDS configuration (inside `<Domain>`).
[[nodiscard]] std::string cyclone_security_xml(const std::filesystem::path& dir,
                                               const std::string& lab);

/// The subject of a certificate file in RFC 2253 form ("CN=arena,O=ethoarena"), what a grant's
/// subject_name must match.
[[nodiscard]] std::string certificate_subject(const std::filesystem::path& certificate);

}  // namespace ethoarena::security
