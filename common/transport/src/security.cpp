#include "yard/transport/security.hpp"

#include <openssl/pem.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "yard/transport/registry.hpp"

namespace yard::transport {
namespace {

std::string readable_file(const std::filesystem::path& path, const std::string& what) {
  std::error_code error;
  const auto absolute = std::filesystem::absolute(path, error);
  if (error || !std::filesystem::is_regular_file(absolute, error) || !std::ifstream(absolute).good()) {
    throw TransportError("[security] cannot read " + what + " " + path.string() +
                         " (make the yard's PKI with deploy/security/make-pki.sh DIR)");
  }
  return absolute.lexically_normal().string();
}

using Certificate = std::unique_ptr<X509, decltype(&X509_free)>;

Certificate read_certificate(const std::string& path) {
  std::unique_ptr<std::FILE, decltype(&std::fclose)> file(std::fopen(path.c_str(), "r"), &std::fclose);
  X509* certificate = file ? PEM_read_X509(file.get(), nullptr, nullptr, nullptr) : nullptr;
  if (certificate == nullptr) throw TransportError("[security] " + path + " holds no PEM certificate");
  return {certificate, &X509_free};
}

std::string printed(const ASN1_TIME* time) {
  std::unique_ptr<BIO, decltype(&BIO_free)> out(BIO_new(BIO_s_mem()), &BIO_free);
  ASN1_TIME_print(out.get(), time);
  char* text = nullptr;
  const long size = BIO_get_mem_data(out.get(), &text);
  return std::string(text, static_cast<std::size_t>(size));
}

/// Both vendors refuse a certificate out of its validity or from another CA, with a log line
/// of their own and a bare error code; this says which, before any participant exists.
void check_certificate(const SecurityFiles& files) {
  const auto certificate = read_certificate(files.certificate);
  const auto authority = read_certificate(files.identity_ca);
  const std::string which = "[security] the certificate of " + files.identity + " (" + files.certificate + ")";
  if (X509_cmp_current_time(X509_get0_notBefore(certificate.get())) >= 0) {
    throw TransportError(which + " is not valid before " + printed(X509_get0_notBefore(certificate.get())));
  }
  if (X509_cmp_current_time(X509_get0_notAfter(certificate.get())) <= 0) {
    throw TransportError(which + " expired on " + printed(X509_get0_notAfter(certificate.get())));
  }
  std::unique_ptr<X509_STORE, decltype(&X509_STORE_free)> store(X509_STORE_new(), &X509_STORE_free);
  std::unique_ptr<X509_STORE_CTX, decltype(&X509_STORE_CTX_free)> context(X509_STORE_CTX_new(), &X509_STORE_CTX_free);
  if (!store || !context || X509_STORE_add_cert(store.get(), authority.get()) != 1 ||
      X509_STORE_CTX_init(context.get(), store.get(), certificate.get(), nullptr) != 1) {
    throw TransportError("[security] cannot check " + files.certificate + " (out of memory)");
  }
  if (X509_verify_cert(context.get()) != 1) {
    throw TransportError(which + " is not signed by the identity CA " + files.identity_ca + ": " +
                         X509_verify_cert_error_string(X509_STORE_CTX_get_error(context.get())));
  }
}

}  // namespace

SecurityFiles security_files(const std::string& dir, const std::string& identity) {
  if (identity.empty() || identity == "." || identity == ".." || identity.find_first_of("/\\") != std::string::npos) {
    throw TransportError("[security] [" + identity + "] is not an identity name (a folder of " + dir + ")");
  }
  const std::filesystem::path root = dir;
  if (std::error_code error; !std::filesystem::is_directory(root, error)) {
    throw TransportError("[security] " + dir + " is not a folder (make it with deploy/security/make-pki.sh " + dir +
                         ")");
  }
  if (std::error_code error; !std::filesystem::is_directory(root / identity, error)) {
    throw TransportError("[security] " + dir + " has no identity [" + identity +
                         "] (add one with deploy/security/make-pki.sh " + dir + " --add " + identity + " --role ROLE)");
  }
  SecurityFiles files;
  files.identity_ca = readable_file(root / "identity_ca.pem", "the identity CA");
  files.permissions_ca = readable_file(root / "permissions_ca.pem", "the permissions CA");
  files.governance = readable_file(root / "governance.p7s", "the governance");
  files.certificate = readable_file(root / identity / "identity.pem", "the certificate");
  files.private_key = readable_file(root / identity / "identity.key", "the private key");
  files.permissions = readable_file(root / identity / "permissions.p7s", "the permissions");
  files.identity = identity;
  check_certificate(files);
  return files;
}

}  // namespace yard::transport
