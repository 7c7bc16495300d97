#include "helix_dds/security.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>

#include "helix_dds/errors.hpp"

namespace helix::dds {

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using Cert = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtx = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

[[noreturn]] void fail(const std::string& what) { throw DdsError("DDS-Security: " + what); }

std::string in_quotes(const std::string& path) { return "'" + path + "'"; }

Bio open_file(const std::string& path, const char* role) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    fail(std::string(role) + " " + in_quotes(path) + " does not exist");
  }
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) fail(std::string(role) + " " + in_quotes(path) + " cannot be read");
  return bio;
}

// What was written to a memory BIO.
std::string text_in(BIO* memory) {
  char* data = nullptr;
  const long n = BIO_get_mem_data(memory, &data);
  return std::string(data, static_cast<std::size_t>(n));
}

std::string text_of(const ASN1_TIME* time) {
  Bio out(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(out.get(), time);
  return text_in(out.get());
}

std::string subject_of(X509* cert) {
  Bio out(BIO_new(BIO_s_mem()));
  X509_NAME_print_ex(out.get(), X509_get_subject_name(cert), 0, XN_FLAG_RFC2253);
  return text_in(out.get());
}

// A certificate from a PEM file, in force now.
Cert read_certificate(const std::string& path, const char* role) {
  Bio in = open_file(path, role);
  Cert cert(PEM_read_bio_X509(in.get(), nullptr, nullptr, nullptr));
  if (!cert) fail(std::string(role) + " " + in_quotes(path) + " is not a PEM X.509 certificate");
  if (X509_cmp_current_time(X509_get0_notAfter(cert.get())) < 0) {
    fail(std::string(role) + " " + in_quotes(path) + " expired on " +
         text_of(X509_get0_notAfter(cert.get())));
  }
  if (X509_cmp_current_time(X509_get0_notBefore(cert.get())) > 0) {
    fail(std::string(role) + " " + in_quotes(path) + " is not valid before " +
         text_of(X509_get0_notBefore(cert.get())));
  }
  return cert;
}

void verify_signed_by(X509_STORE* store, X509* cert, const SecurityFiles& files) {
  StoreCtx ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), store, cert, nullptr) != 1) {
    fail("could not set up the check of " + in_quotes(files.certificate));
  }
  if (X509_verify_cert(ctx.get()) != 1) {
    fail("certificate " + in_quotes(files.certificate) + " is not signed by the project CA " +
         in_quotes(files.ca) + " (" +
         X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())) + ")");
  }
}

// The signed text of an S/MIME document (openssl smime -sign -text), verified against the CA.
std::string verified_document(X509_STORE* store, const std::string& path, const char* role,
                              const std::string& ca) {
  Bio in = open_file(path, role);
  BIO* content = nullptr;
  Pkcs7 p7(SMIME_read_PKCS7(in.get(), &content));
  Bio content_owner(content);
  if (!p7) fail(std::string(role) + " " + in_quotes(path) + " is not an S/MIME signed document");
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store, content, out.get(), PKCS7_TEXT) != 1) {
    ERR_clear_error();
    fail(std::string(role) + " " + in_quotes(path) + " is not signed by the permissions CA " +
         in_quotes(ca));
  }
  return text_in(out.get());
}

// "CN=a, O=b" and "CN=a,O=b" name the same subject (Fast DDS compares trimmed components).
std::string normalised(const std::string& subject) {
  std::string out;
  std::stringstream in(subject);
  for (std::string part; std::getline(in, part, ',');) {
    const auto first = part.find_first_not_of(" \t\n");
    const auto last = part.find_last_not_of(" \t\n");
    if (!out.empty()) out += ',';
    if (first != std::string::npos) out += part.substr(first, last - first + 1);
  }
  return out;
}

std::string element(const std::string& xml, const std::string& tag, std::size_t from,
                    std::size_t to) {
  const std::string open = "<" + tag + ">";
  const auto begin = xml.find(open, from);
  if (begin == std::string::npos || begin >= to) return {};
  const auto end = xml.find("</" + tag + ">", begin);
  if (end == std::string::npos || end > to) return {};
  return xml.substr(begin + open.size(), end - begin - open.size());
}

// Seconds since the epoch of "YYYY-MM-DDTHH:MM:SS" (UTC), or -1 if it is not one.
long long utc_seconds(const std::string& text) {
  std::tm tm{};
  std::istringstream in(text);
  in >> std::get_time(&tm, "%Y-%m-%dT%H:%M:%S");
  if (in.fail()) return -1;
  return static_cast<long long>(timegm(&tm));
}

// The permissions hold a grant for `subject` that is in force now.
void check_grant(const std::string& xml, const std::string& subject, const std::string& path) {
  const std::string wanted = normalised(subject);
  for (std::size_t at = xml.find("<grant"); at != std::string::npos;
       at = xml.find("<grant", at + 1)) {
    const auto end = xml.find("</grant>", at);
    if (end == std::string::npos) break;
    if (normalised(element(xml, "subject_name", at, end)) != wanted) continue;
    const long long now = static_cast<long long>(std::time(nullptr));
    const std::string not_before = element(xml, "not_before", at, end);
    const std::string not_after = element(xml, "not_after", at, end);
    if (utc_seconds(not_before) < 0 || utc_seconds(not_after) < 0) {
      fail("permissions " + in_quotes(path) + ": the grant for '" + subject +
           "' has no validity in YYYY-MM-DDTHH:MM:SS");
    }
    if (now > utc_seconds(not_after)) {
      fail("permissions " + in_quotes(path) + " expired on " + not_after + " (grant for '" +
           subject + "')");
    }
    if (now < utc_seconds(not_before)) {
      fail("permissions " + in_quotes(path) + " are not valid before " + not_before);
    }
    return;
  }
  fail("permissions " + in_quotes(path) + " hold no grant for '" + subject +
       "' (the certificate's subject)");
}

std::string file_uri(const std::string& path) {
  return "file://" + std::filesystem::absolute(path).lexically_normal().string();
}

}  // namespace

SecurityFiles security_files(const SecurityOptions& options) {
  const std::filesystem::path dir(options.dir);
  const std::filesystem::path id = dir / options.identity;
  std::error_code ec;
  const std::filesystem::path permissions_ca =
      std::filesystem::exists(dir / "permissions_ca.pem", ec) ? dir / "permissions_ca.pem"
                                                              : dir / "ca.pem";
  return {(dir / "ca.pem").string(),  permissions_ca.string(),   (dir / "governance.p7s").string(),
          (id / "cert.pem").string(), (id / "key.pem").string(), (id / "permissions.p7s").string()};
}

void check_security_files(const SecurityOptions& options) {
  if (options.identity.empty() || options.identity.find('/') != std::string::npos ||
      options.identity.find("..") != std::string::npos) {
    fail("identity '" + options.identity + "' is not a name (one folder of " +
         in_quotes(options.dir) + ")");
  }
  const SecurityFiles files = security_files(options);
  std::error_code ec;
  if (!std::filesystem::is_directory(std::filesystem::path(options.dir) / options.identity, ec)) {
    fail("identity '" + options.identity + "' has no folder in " + in_quotes(options.dir) +
         " (make it with deploy/security/make-security.sh)");
  }
  Cert ca = read_certificate(files.ca, "CA certificate");
  Cert cert = read_certificate(files.certificate, "certificate");
  Store store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca.get()) != 1) {
    fail("could not load the CA " + in_quotes(files.ca));
  }
  verify_signed_by(store.get(), cert.get(), files);
  {
    Bio in = open_file(files.private_key, "private key");
    Key key(PEM_read_bio_PrivateKey(in.get(), nullptr, nullptr, nullptr));
    if (!key)
      fail("private key " + in_quotes(files.private_key) + " is not an unencrypted PEM key");
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      fail("private key " + in_quotes(files.private_key) + " does not belong to certificate " +
           in_quotes(files.certificate));
    }
  }
  Cert permissions_ca = read_certificate(files.permissions_ca, "permissions CA certificate");
  Store permissions_store(X509_STORE_new());
  if (!permissions_store ||
      X509_STORE_add_cert(permissions_store.get(), permissions_ca.get()) != 1) {
    fail("could not load the permissions CA " + in_quotes(files.permissions_ca));
  }
  verified_document(permissions_store.get(), files.governance, "governance", files.permissions_ca);
  const std::string permissions = verified_document(permissions_store.get(), files.permissions,
                                                    "permissions", files.permissions_ca);
  check_grant(permissions, subject_of(cert.get()), files.permissions);
}

std::vector<std::pair<std::string, std::string>> security_properties(
    const SecurityOptions& options) {
  const SecurityFiles f = security_files(options);
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  return {{"dds.sec.auth.plugin", "builtin.PKI-DH"},
          {auth + "identity_ca", file_uri(f.ca)},
          {auth + "identity_certificate", file_uri(f.certificate)},
          {auth + "private_key", file_uri(f.private_key)},
          {"dds.sec.access.plugin", "builtin.Access-Permissions"},
          {access + "permissions_ca", file_uri(f.permissions_ca)},
          {access + "governance", file_uri(f.governance)},
          {access + "permissions", file_uri(f.permissions)},
          {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"}};
}

std::string resolve_security_dir(const std::string& cli) {
  std::string dir = cli;
  std::string origin = "--security";
  if (dir.empty()) {
    const char* env = std::getenv("HELIX_SECURITY_DIR");
    if (env == nullptr || *env == '\0') return {};
    dir = env;
    origin = "HELIX_SECURITY_DIR";
  }
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    fail("security folder " + in_quotes(dir) + " (from " + origin + ") does not exist");
  }
  return std::filesystem::absolute(dir).lexically_normal().string();
}

std::string identity_of(const std::string& participant_name) {
  return participant_name.substr(0, participant_name.find('/'));
}

}  // namespace helix::dds
