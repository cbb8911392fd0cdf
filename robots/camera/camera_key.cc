#include "robots/camera/camera_key.h"

#include <openssl/core_names.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>

#include <fstream>
#include <iterator>
#include <mutex>

#include "core/error.h"

namespace coral::robots::camera {

// One keyed HMAC context, re-initialised (same key) for every message: keying costs more than
// hashing a datagram, so it is done once.
struct CameraKey::Mac {
  std::mutex mutex;
  EVP_MAC* mac = nullptr;
  EVP_MAC_CTX* context = nullptr;
  ~Mac() {
    EVP_MAC_CTX_free(context);
    EVP_MAC_free(mac);
  }
};

CameraKey::CameraKey(std::string bytes) : mac_(std::make_shared<Mac>()) {
  core::require(bytes.size() >= kMinimumSize,
                "a camera key of " + std::to_string(bytes.size()) + " bytes is too short",
                "at least " + std::to_string(kMinimumSize) +
                    " bytes; make one with: head -c 32 /dev/urandom | base64 > camera.key");
  mac_->mac = EVP_MAC_fetch(nullptr, "HMAC", nullptr);
  mac_->context = mac_->mac ? EVP_MAC_CTX_new(mac_->mac) : nullptr;
  char digest[] = "SHA256";
  OSSL_PARAM params[] = {OSSL_PARAM_construct_utf8_string(OSSL_MAC_PARAM_DIGEST, digest, 0),
                         OSSL_PARAM_construct_end()};
  if (mac_->context == nullptr ||
      EVP_MAC_init(mac_->context, reinterpret_cast<const unsigned char*>(bytes.data()),
                   bytes.size(), params) != 1)
    throw core::Error("OpenSSL cannot make an HMAC-SHA256 context for the camera key");
  OPENSSL_cleanse(bytes.data(), bytes.size());
}

CameraKey CameraKey::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw core::Error("cannot read the camera key file " + path.string(),
                      "give a file holding the shared key, the same for camera and robots");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!bytes.empty() && space(bytes.back())) bytes.pop_back();
  std::size_t first = 0;
  while (first < bytes.size() && space(bytes[first])) ++first;
  bytes.erase(0, first);
  try {
    return CameraKey(std::move(bytes));
  } catch (const core::Error& e) {
    throw core::Error("camera key file " + path.string() + ": " + e.what());
  }
}

Tag CameraKey::sign(std::span<const std::uint8_t> message) const {
  Tag tag{};
  std::size_t length = 0;
  std::lock_guard lock(mac_->mutex);
  if (EVP_MAC_init(mac_->context, nullptr, 0, nullptr) != 1 ||
      EVP_MAC_update(mac_->context, message.data(), message.size()) != 1 ||
      EVP_MAC_final(mac_->context, tag.data(), &length, tag.size()) != 1 || length != kTagSize)
    throw core::Error("OpenSSL failed to compute an HMAC-SHA256");
  return tag;
}

bool CameraKey::verify(std::span<const std::uint8_t> message,
                       std::span<const std::uint8_t> tag) const {
  if (tag.size() != kTagSize) return false;
  const Tag expected = sign(message);
  return CRYPTO_memcmp(expected.data(), tag.data(), kTagSize) == 0;
}

}  // namespace coral::robots::camera
