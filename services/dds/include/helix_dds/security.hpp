// DDS-Security for one participant: Fast DDS's builtin plugins (PKI-DH authentication,
// Access-Permissions, AES-GCM-GMAC) fed with one identity's files from a folder made by
// deploy/security/make-security.sh. The files are checked before Fast DDS sees them, so a
// missing, expired or wrongly signed file is named; security asked for is never dropped.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace helix::dds {

// DIR/ca.pem (the project CA: identity CA, and permissions CA unless DIR/permissions_ca.pem
// exists), DIR/governance.p7s, and per identity DIR/NAME/cert.pem, DIR/NAME/key.pem,
// DIR/NAME/permissions.p7s.
struct SecurityOptions {
  std::string dir;       // empty: a plain participant
  std::string identity;  // e.g. "helix-controller", the certificate's CN
  bool enabled() const { return !dir.empty(); }
};

struct SecurityFiles {
  std::string ca, permissions_ca, governance, certificate, private_key, permissions;
};

// The paths of `options`' files (nothing read).
SecurityFiles security_files(const SecurityOptions& options);

// Every file exists, parses and is in force now: the certificate signed by the CA and not
// expired, the key its own, governance and permissions signed by the CA, the permissions hold
// an unexpired grant for the certificate's subject. Throws DdsError naming the file and the rule.
void check_security_files(const SecurityOptions& options);

// The participant properties (dds.sec.*) that switch the three plugins on with these files.
std::vector<std::pair<std::string, std::string>> security_properties(
    const SecurityOptions& options);

// --security DIR, else $HELIX_SECURITY_DIR, else "" (plain). A folder given that does not
// exist is an error (DdsError), never a silent plain participant.
std::string resolve_security_dir(const std::string& cli);

// The identity a participant named "IDENTITY/ROLE" (or "IDENTITY") runs as.
std::string identity_of(const std::string& participant_name);

}  // namespace helix::dds
