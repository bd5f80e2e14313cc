#pragma once
// DDS Security for every participant of a site, with Cyclone DDS's own plugins (PKI-DH
// authentication, signed governance/permissions access control, AES-GCM cryptography). A
// participant's files come from one enclave directory in ROS 2's SROS2 layout, as
// scripts/site-pki.sh makes them:
//
//   cert.pem key.pem identity_ca.cert.pem permissions_ca.cert.pem governance.p7s permissions.p7s
//
// Before Cyclone sees them, each file is checked here with OpenSSL, so a refusal names the file
// and the reason (Cyclone's own refusal is a bare return code): the certificate must be signed by
// the identity CA and match the key, the governance and permissions must carry a valid signature
// of the permissions CA (a tampered permissions file fails here).

#include <stdexcept>
#include <string>

#include <dds/dds.h>

#include "intent/dds/dds_entity.h"

namespace intent::dds {

struct EnclaveFiles {
  std::string identity_ca;
  std::string certificate;
  std::string private_key;
  std::string permissions_ca;
  std::string governance;
  std::string permissions;
};

// The SROS2 file names inside an enclave directory.
EnclaveFiles enclaveFiles(const std::string& enclave_dir);

// A DdsError: every program that catches DdsError at start reports this one too.
class DdsSecurityError : public DdsError {
 public:
  DdsSecurityError(const std::string& file, const std::string& reason);
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

// Throws DdsSecurityError naming the first file that is missing, unreadable or fails its check.
void checkEnclave(const EnclaveFiles& files);

// Sets the dds.sec.* properties (plugin libraries and the files as file: URIs) on qos.
void applySecurity(dds_qos_t* qos, const EnclaveFiles& files);

}  // namespace intent::dds
