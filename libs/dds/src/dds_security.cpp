#include "intent/dds/dds_security.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>
#include <openssl/x509v3.h>

#include <filesystem>
#include <memory>

#include <dds/security/dds_security_api_defs.h>

#ifndef INTENT_DDS_SECURITY_LIB_DIR
#error "INTENT_DDS_SECURITY_LIB_DIR: the directory of Cyclone's libdds_security_*.so (server/dds/CMakeLists.txt)"
#endif

namespace intent::dds {

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using Bio = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

std::string openSslError() {
  const unsigned long e = ERR_get_error();
  ERR_clear_error();
  if (e == 0) return "no reason given";
  char text[256];
  ERR_error_string_n(e, text, sizeof text);
  return text;
}

Bio openFile(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw DdsSecurityError(path, "no such file");
  Bio bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) throw DdsSecurityError(path, "cannot be read: " + openSslError());
  return bio;
}

X509Ptr readCertificate(const std::string& path) {
  X509Ptr cert(PEM_read_bio_X509(openFile(path).get(), nullptr, nullptr, nullptr));
  if (!cert) throw DdsSecurityError(path, "not a PEM certificate: " + openSslError());
  return cert;
}

StorePtr trusting(const X509Ptr& ca, const std::string& ca_path) {
  StorePtr store(X509_STORE_new());
  if (!store || X509_STORE_add_cert(store.get(), ca.get()) != 1)
    throw DdsSecurityError(ca_path, "cannot be used as a CA: " + openSslError());
  return store;
}

void checkSignedBy(const X509Ptr& cert, const std::string& cert_path, const X509Ptr& ca, const std::string& ca_path) {
  const StorePtr store = trusting(ca, ca_path);
  StoreCtxPtr ctx(X509_STORE_CTX_new());
  if (!ctx || X509_STORE_CTX_init(ctx.get(), store.get(), cert.get(), nullptr) != 1)
    throw DdsSecurityError(cert_path, "cannot be checked: " + openSslError());
  if (X509_verify_cert(ctx.get()) != 1)
    throw DdsSecurityError(cert_path, std::string("not accepted by the identity CA ") + ca_path + ": " +
                                          X509_verify_cert_error_string(X509_STORE_CTX_get_error(ctx.get())));
}

void checkKeyMatches(const X509Ptr& cert, const std::string& key_path) {
  KeyPtr key(PEM_read_bio_PrivateKey(openFile(key_path).get(), nullptr, nullptr, nullptr));
  if (!key) throw DdsSecurityError(key_path, "not a PEM private key (or it needs a password): " + openSslError());
  if (X509_check_private_key(cert.get(), key.get()) != 1)
    throw DdsSecurityError(key_path, "does not belong to the identity certificate");
}

// An S/MIME document (governance, permissions) must verify against the permissions CA: a
// changed byte in the signed XML breaks the signature.
void checkSignedDocument(const std::string& path, const X509Ptr& ca, const std::string& ca_path) {
  BIO* content = nullptr;
  Pkcs7Ptr p7(SMIME_read_PKCS7(openFile(path).get(), &content));
  const Bio content_owner(content);
  if (!p7) throw DdsSecurityError(path, "not an S/MIME signed document: " + openSslError());
  const StorePtr store = trusting(ca, ca_path);
  // Purpose "any": the permissions CA signs documents, it is not an e-mail certificate.
  X509_STORE_set_purpose(store.get(), X509_PURPOSE_ANY);
  Bio out(BIO_new(BIO_s_mem()));
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT) != 1)
    throw DdsSecurityError(path, "signature does not verify against the permissions CA " + ca_path +
                                     " (tampered, or signed by another CA): " + openSslError());
}

std::string fileUri(const std::string& path) { return "file:" + std::filesystem::absolute(path).string(); }

}  // namespace

DdsSecurityError::DdsSecurityError(const std::string& file, const std::string& reason)
    : DdsError("DDS security file " + file + ": " + reason), file_(file) {}

EnclaveFiles enclaveFiles(const std::string& enclave_dir) {
  const std::filesystem::path d(enclave_dir);
  return {(d / "identity_ca.cert.pem").string(),    (d / "cert.pem").string(),       (d / "key.pem").string(),
          (d / "permissions_ca.cert.pem").string(), (d / "governance.p7s").string(), (d / "permissions.p7s").string()};
}

void checkEnclave(const EnclaveFiles& files) {
  const X509Ptr identity_ca = readCertificate(files.identity_ca);
  const X509Ptr cert = readCertificate(files.certificate);
  checkSignedBy(cert, files.certificate, identity_ca, files.identity_ca);
  checkKeyMatches(cert, files.private_key);
  const X509Ptr permissions_ca = readCertificate(files.permissions_ca);
  checkSignedDocument(files.governance, permissions_ca, files.permissions_ca);
  checkSignedDocument(files.permissions, permissions_ca, files.permissions_ca);
}

void applySecurity(dds_qos_t* qos, const EnclaveFiles& files) {
  const std::string lib = INTENT_DDS_SECURITY_LIB_DIR;
  dds_qset_prop(qos, DDS_SEC_PROP_AUTH_LIBRARY_PATH, (lib + "/libdds_security_auth.so").c_str());
  dds_qset_prop(qos, DDS_SEC_PROP_AUTH_LIBRARY_INIT, "init_authentication");
  dds_qset_prop(qos, DDS_SEC_PROP_AUTH_LIBRARY_FINALIZE, "finalize_authentication");
  dds_qset_prop(qos, DDS_SEC_PROP_CRYPTO_LIBRARY_PATH, (lib + "/libdds_security_crypto.so").c_str());
  dds_qset_prop(qos, DDS_SEC_PROP_CRYPTO_LIBRARY_INIT, "init_crypto");
  dds_qset_prop(qos, DDS_SEC_PROP_CRYPTO_LIBRARY_FINALIZE, "finalize_crypto");
  dds_qset_prop(qos, DDS_SEC_PROP_ACCESS_LIBRARY_PATH, (lib + "/libdds_security_ac.so").c_str());
  dds_qset_prop(qos, DDS_SEC_PROP_ACCESS_LIBRARY_INIT, "init_access_control");
  dds_qset_prop(qos, DDS_SEC_PROP_ACCESS_LIBRARY_FINALIZE, "finalize_access_control");
  dds_qset_prop(qos, DDS_SEC_PROP_AUTH_IDENTITY_CA, fileUri(files.identity_ca).c_str());
  dds_qset_prop(qos, DDS_SEC_PROP_AUTH_IDENTITY_CERT, fileUri(files.certificate).c_str());
  dds_qset_prop(qos, DDS_SEC_PROP_AUTH_PRIV_KEY, fileUri(files.private_key).c_str());
  dds_qset_prop(qos, DDS_SEC_PROP_ACCESS_PERMISSIONS_CA, fileUri(files.permissions_ca).c_str());
  dds_qset_prop(qos, DDS_SEC_PROP_ACCESS_GOVERNANCE, fileUri(files.governance).c_str());
  dds_qset_prop(qos, DDS_SEC_PROP_ACCESS_PERMISSIONS, fileUri(files.permissions).c_str());
}

}  // namespace intent::dds
