#pragma once
/// The files of a participant's DDS Security identity (OMG DDS Security 1.1 builtin plugins),
/// as deploy/security/make-pki.sh lays them out: the yard's CA certificates and signed
/// governance at the top of a folder, each identity's certificate, key and signed permissions
/// in a subfolder named after it.

#include <string>

#include "yard/transport/topics.hpp"

namespace yard::transport {

/// The highest domain id a secured participant may use: Cyclone DDS's access control plugin
/// refuses governance and permissions that name a higher one.
inline constexpr int kMaxSecuredDomain = 230;

/// Absolute paths; all empty for a plain (unsecured) participant.
struct SecurityFiles {
  std::string identity_ca;     ///< PEM certificate of the identity CA
  std::string permissions_ca;  ///< PEM certificate of the permissions CA
  std::string governance;      ///< S/MIME-signed governance document
  std::string certificate;     ///< PEM certificate of this identity
  std::string private_key;     ///< PEM private key of this identity
  std::string permissions;     ///< S/MIME-signed permissions of this identity
  std::string identity;        ///< the identity's name, for messages

  [[nodiscard]] bool enabled() const { return !certificate.empty(); }
};

/// What a secured participant that hears nobody should check, for its error messages.
inline constexpr const char* kSecuredPeersHint =
    "a secured participant hears only participants with an identity of the same identity CA, permissions of the "
    "same permissions CA, and the same DDS vendor (Cyclone DDS 0.10 and Fast DDS 2.9 never complete a secure "
    "handshake with each other)";

/// The files of `identity` in the PKI folder `dir`. Throws TransportError naming the first
/// file that is missing or unreadable, an identity name that is not a plain file name, or a
/// certificate that is out of its validity or not signed by the folder's identity CA.
SecurityFiles security_files(const std::string& dir, const std::string& identity);

}  // namespace yard::transport
