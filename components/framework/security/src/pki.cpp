#include "ethoarena/security/pki.hpp"

#include <fmt/format.h>
#include <openssl/bio.h>
#include <openssl/ec.h>
#include <openssl/err.h>
#include <openssl/evp.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/rand.h>
#include <openssl/x509.h>
#include <openssl/x509v3.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <memory>

#include "ethoarena/common/error.hpp"
#include "ethoarena/security/documents.hpp"

namespace ethoarena::security {
namespace {
namespace fs = std::filesystem;

template <typename T, void (*F)(T*)>
struct Deleter {
  void operator()(T* p) const { F(p); }
};
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;

constexpr std::uintmax_t kMaxPem = 64 * 1024;  // a certificate or key is ~1 KB

[[noreturn]] void openssl_fail(const std::string& what) {
  char buf[256] = "unknown error";
  if (const unsigned long e = ERR_get_error(); e != 0) ERR_error_string_n(e, buf, sizeof buf);
  ERR_clear_error();
  throw Error(ErrorCategory::kRuntime, fmt::format("{}: OpenSSL: {}", what, buf));
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

Key new_key() {
  Key key(EVP_EC_gen("prime256v1"));
  if (!key) openssl_fail("generating an ECDSA P-256 key");
  return key;
}

std::string key_pem(EVP_PKEY* key) {
  Bio bio(BIO_new(BIO_s_mem()));
  if (!bio || PEM_write_bio_PrivateKey(bio.get(), key, nullptr, nullptr, 0, nullptr, nullptr) != 1)
    openssl_fail("writing a private key");
  return bio_text(bio.get());
}

std::string cert_pem(X509* cert) {
  Bio bio(BIO_new(BIO_s_mem()));
  if (!bio || PEM_write_bio_X509(bio.get(), cert) != 1) openssl_fail("writing a certificate");
  return bio_text(bio.get());
}

Cert read_cert(const fs::path& file) {
  const std::string text = read_file(file, kMaxPem);
  Bio bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  Cert cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) {
    ERR_clear_error();
    throw Error(ErrorCategory::kValidation, SourceLocation{file.string()}, "not a PEM certificate");
  }
  return cert;
}

Key read_key(const fs::path& file) {
  const std::string text = read_file(file, kMaxPem);
  Bio bio(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  Key key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
  if (!key) {
    ERR_clear_error();
    throw Error(ErrorCategory::kValidation, SourceLocation{file.string()}, "not a PEM private key");
  }
  return key;
}

void add_extension(X509* cert, X509* issuer, int nid, const char* value) {
  X509V3_CTX ctx;
  X509V3_set_ctx_nodb(&ctx);
  X509V3_set_ctx(&ctx, issuer, cert, nullptr, nullptr, 0);
  X509_EXTENSION* ext = X509V3_EXT_conf_nid(nullptr, &ctx, nid, value);
  if (ext == nullptr || X509_add_ext(cert, ext, -1) != 1) openssl_fail("certificate extension");
  X509_EXTENSION_free(ext);
}

// A certificate for `key` named O=organisation,CN=common_name, signed by issuer (self when null).
Cert make_cert(EVP_PKEY* key, const std::string& organisation, const std::string& common_name,
               const Validity& validity, bool ca, X509* issuer, EVP_PKEY* issuer_key) {
  Cert cert(X509_new());
  if (!cert) openssl_fail("X509_new");
  X509_set_version(cert.get(), 2);
  unsigned char serial[16];
  if (RAND_bytes(serial, sizeof serial) != 1) openssl_fail("serial number");
  serial[0] &= 0x7F;  // positive
  BIGNUM* bn = BN_bin2bn(serial, sizeof serial, nullptr);
  BN_to_ASN1_INTEGER(bn, X509_get_serialNumber(cert.get()));
  BN_free(bn);
  X509_gmtime_adj(X509_getm_notBefore(cert.get()), static_cast<long>(validity.not_before.count()));
  X509_gmtime_adj(X509_getm_notAfter(cert.get()), static_cast<long>(validity.not_after.count()));
  X509_set_pubkey(cert.get(), key);
  X509_NAME* name = X509_get_subject_name(cert.get());
  X509_NAME_add_entry_by_txt(name, "O", MBSTRING_UTF8,
                             reinterpret_cast<const unsigned char*>(organisation.c_str()), -1, -1,
                             0);
  X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8,
                             reinterpret_cast<const unsigned char*>(common_name.c_str()), -1, -1,
                             0);
  X509* signer = issuer != nullptr ? issuer : cert.get();
  X509_set_issuer_name(cert.get(), X509_get_subject_name(signer));
  add_extension(cert.get(), signer, NID_basic_constraints, ca ? "critical,CA:TRUE" : "CA:FALSE");
  add_extension(cert.get(), signer, NID_key_usage,
                ca ? "critical,keyCertSign,cRLSign,digitalSignature"
                   : "critical,digitalSignature,keyAgreement");
  add_extension(cert.get(), signer, NID_subject_key_identifier, "hash");
  if (X509_sign(cert.get(), issuer_key != nullptr ? issuer_key : key, EVP_sha256()) == 0)
    openssl_fail("signing a certificate");
  return cert;
}

// `openssl smime -sign -text`: S/MIME multipart/signed with the signer's certificate.
std::string smime_sign(const std::string& document, X509* signer, EVP_PKEY* key) {
  Bio in(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())));
  const int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  Pkcs7 p7(PKCS7_sign(signer, key, nullptr, in.get(), flags));
  if (!p7) openssl_fail("signing a document");
  Bio out(BIO_new(BIO_s_mem()));
  if (SMIME_write_PKCS7(out.get(), p7.get(), in.get(), flags) != 1) openssl_fail("writing S/MIME");
  return bio_text(out.get());
}

// Verifies an S/MIME document against the CA certificate; returns the problem or "".
std::string smime_verify(const fs::path& file, X509* ca) {
  std::string text;
  try {
    text = read_file(file, 1024 * 1024);
  } catch (const Error& e) {
    return e.what();
  }
  Bio in(BIO_new_mem_buf(text.data(), static_cast<int>(text.size())));
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  const Bio content_owner(content);
  if (!p7) {
    ERR_clear_error();
    return fmt::format("{}: not an S/MIME signed document", file.string());
  }
  Store store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1) {
    ERR_clear_error();
    return fmt::format("{}: its signature does not verify with the permissions CA", file.string());
  }
  return {};
}

void write_secret(const fs::path& file, const std::string& content) {
  write_file_atomically(file, content);
  std::error_code ec;
  fs::permissions(file, fs::perms::owner_read | fs::perms::owner_write, ec);
  if (ec)
    throw Error(ErrorCategory::kIo, SourceLocation{file.string()},
                "cannot restrict its permissions: " + ec.message());
}

bool plain_name(const std::string& s) {
  return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
}

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

std::string certificate_subject(const fs::path& certificate) {
  const Cert cert = read_cert(certificate);
  Bio bio(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(bio.get(), X509_get_subject_name(cert.get()), 0, XN_FLAG_RFC2253);
  return bio_text(bio.get());
}

void init_authority(const fs::path& dir, const InitOptions& o) {
  StagedOutputDir out(dir, o.output);
  std::error_code ec;
  fs::create_directories(out.path("ca"), ec);
  if (ec) throw Error(ErrorCategory::kIo, SourceLocation{out.path("ca").string()}, ec.message());
  const Key id_key = new_key();
  const Cert id_ca = make_cert(id_key.get(), o.organisation, "ethoarena identity CA", o.validity,
                               true, nullptr, nullptr);
  const Key perm_key = new_key();
  const Cert perm_ca = make_cert(perm_key.get(), o.organisation, "ethoarena permissions CA",
                                 o.validity, true, nullptr, nullptr);
  write_file_atomically(out.path("ca/identity_ca.pem"), cert_pem(id_ca.get()));
  write_secret(out.path("ca/identity_ca_key.pem"), key_pem(id_key.get()));
  write_file_atomically(out.path("ca/permissions_ca.pem"), cert_pem(perm_ca.get()));
  write_secret(out.path("ca/permissions_ca_key.pem"), key_pem(perm_key.get()));
  const std::string governance = governance_xml();
  write_file_atomically(out.path("governance.xml"), governance);
  write_file_atomically(out.path("governance.p7s"),
                        smime_sign(governance, perm_ca.get(), perm_key.get()));
  out.commit();
}

LabFiles lab_files(const fs::path& dir, const std::string& lab) {
  const fs::path d = fs::absolute(dir).lexically_normal();
  const fs::path l = d / "labs" / lab;
  return {d / "ca" / "identity_ca.pem",    l / "identity.pem",   l / "identity_key.pem",
          d / "ca" / "permissions_ca.pem", d / "governance.p7s", l / "permissions.p7s"};
}

void add_lab(const fs::path& dir, const LabRequest& r) {
  if (!plain_name(r.name))
    throw Error(ErrorCategory::kUsage,
                fmt::format("lab name '{}' must be 1..64 letters, digits, '_' or '-'", r.name));
  for (const auto* list : {&r.may_write, &r.may_read})
    for (const auto& t : *list)
      if (!valid_topic_pattern(t))
        throw Error(ErrorCategory::kUsage,
                    fmt::format("'{}' is not a topic pattern (1..256 characters, no <>&\"')", t));
  const fs::path ca = dir / "ca";
  for (const char* f :
       {"identity_ca.pem", "identity_ca_key.pem", "permissions_ca.pem", "permissions_ca_key.pem"}) {
    if (!is_file(ca / f))
      throw Error(ErrorCategory::kIo, SourceLocation{(ca / f).string()},
                  "missing: not a security directory (run `ethoarena security init --out DIR`)");
  }
  const Cert id_ca = read_cert(ca / "identity_ca.pem");
  const Key id_ca_key = read_key(ca / "identity_ca_key.pem");
  const Cert perm_ca = read_cert(ca / "permissions_ca.pem");
  const Key perm_ca_key = read_key(ca / "permissions_ca_key.pem");
  // Organisation of the labs: that of the CA.
  std::string organisation = "ethoarena";
  {
    char buf[256] = {};
    if (X509_NAME_get_text_by_NID(X509_get_subject_name(id_ca.get()), NID_organizationName, buf,
                                  sizeof buf) > 0)
      organisation = buf;
  }
  const fs::path labs = dir / "labs";
  std::error_code ec;
  fs::create_directories(labs, ec);
  if (ec) throw Error(ErrorCategory::kIo, SourceLocation{labs.string()}, ec.message());
  StagedOutputDir out(labs / r.name, r.output);
  const Key key = new_key();
  const Cert cert =
      make_cert(key.get(), organisation, r.name, r.validity, false, id_ca.get(), id_ca_key.get());
  write_file_atomically(out.path("identity.pem"), cert_pem(cert.get()));
  write_secret(out.path("identity_key.pem"), key_pem(key.get()));
  Grant g;
  g.name = r.name;
  g.subject = certificate_subject(out.path("identity.pem"));
  const auto now = std::chrono::system_clock::now();
  g.not_before = xml_time(now + r.validity.not_before);
  g.not_after = xml_time(now + r.validity.not_after);
  g.publish = r.may_write;
  g.subscribe = r.may_read;
  const std::string permissions = permissions_xml(g);
  write_file_atomically(out.path("permissions.xml"), permissions);
  write_file_atomically(out.path("permissions.p7s"),
                        smime_sign(permissions, perm_ca.get(), perm_ca_key.get()));
  out.commit();
}

std::vector<std::string> check_lab(const fs::path& dir, const std::string& lab) {
  std::vector<std::string> problems;
  const LabFiles f = lab_files(dir, lab);
  for (const auto* p : {&f.identity_ca, &f.identity, &f.identity_key, &f.permissions_ca,
                        &f.governance, &f.permissions}) {
    if (!is_file(*p)) problems.push_back(fmt::format("{}: missing", p->string()));
  }
  if (!problems.empty()) return problems;
  try {
    const Cert ca = read_cert(f.identity_ca);
    const Cert cert = read_cert(f.identity);
    Store store(X509_STORE_new());
    X509_STORE_add_cert(store.get(), ca.get());
    StoreCtx ctx(X509_STORE_CTX_new());
    X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr);
    if (X509_verify_cert(ctx.get()) != 1) {
      problems.push_back(
          fmt::format("{}: {}", f.identity.string(),
                      X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get()))));
    }
    const Key key = read_key(f.identity_key);
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      problems.push_back(
          fmt::format("{}: does not belong to {}", f.identity_key.string(), f.identity.string()));
    }
    const Cert perm_ca = read_cert(f.permissions_ca);
    for (const auto* doc : {&f.governance, &f.permissions}) {
      if (auto p = smime_verify(*doc, perm_ca.get()); !p.empty()) problems.push_back(p);
    }
  } catch (const Error& e) {
    problems.push_back(e.what());
  }
  return problems;
}

fs::path plugin_dir() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("ETHOARENA_DDS_SECURITY_LIB_DIR"); env && *env)
    candidates.emplace_back(env);
  for (const char* d : {"/usr/lib/x86_64-linux-gnu/libddsc0debian",
                        "/usr/lib/aarch64-linux-gnu/libddsc0debian", "/usr/local/lib", "/usr/lib"})
    candidates.emplace_back(d);
  for (const auto& d : candidates)
    if (is_file(d / "libdds_security_auth.so")) return d;
  throw Error(ErrorCategory::kIo,
              "Cyclone DDS security plugins (libdds_security_auth.so) not found (Debian: package "
              "libddsc0debian; else set ETHOARENA_DDS_SECURITY_LIB_DIR)");
}

std::string cyclone_security_xml(const fs::path& dir, const std::string& lab) {
  const LabFiles f = lab_files(dir, lab);
  const fs::path plugins = plugin_dir();
  const auto lib = [&](const char* name, const char* init, const char* fini) {
    return fmt::format(R"(<Library path="{}" initFunction="{}" finalizeFunction="{}"/>)",
                       (plugins / name).string(), init, fini);
  };
  return fmt::format(
      "<Security><Authentication>{}<IdentityCA>file:{}</IdentityCA><IdentityCertificate>file:{}"
      "</IdentityCertificate><PrivateKey>file:{}</PrivateKey></Authentication><AccessControl>{}"
      "<PermissionsCA>file:{}</PermissionsCA><Governance>file:{}</Governance><Permissions>file:{}"
      "</Permissions></AccessControl><Cryptographic>{}</Cryptographic></Security>",
      lib("libdds_security_auth.so", "init_authentication", "finalize_authentication"),
      f.identity_ca.string(), f.identity.string(), f.identity_key.string(),
      lib("libdds_security_ac.so", "init_access_control", "finalize_access_control"),
      f.permissions_ca.string(), f.governance.string(), f.permissions.string(),
      lib("libdds_security_crypto.so", "init_crypto", "finalize_crypto"));
}

}  // namespace ethoarena::security
