#include "net/tls.h"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/ssl.h>
#include <openssl/x509v3.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

#include "core/error.h"

namespace coral::net {

namespace {

// Every error OpenSSL queued on this thread, oldest first, in one line.
std::string openssl_errors() {
  std::string text;
  while (unsigned long code = ERR_get_error()) {
    char buffer[256];
    ERR_error_string_n(code, buffer, sizeof buffer);
    if (!text.empty()) text += "; ";
    text += buffer;
  }
  return text.empty() ? "no detail from OpenSSL" : text;
}

std::string subject_of(X509* certificate) {
  if (certificate == nullptr) return "";
  BIO* out = BIO_new(BIO_s_mem());
  X509_NAME_print_ex(out, X509_get_subject_name(certificate), 0, XN_FLAG_RFC2253);
  char* data = nullptr;
  long size = BIO_get_mem_data(out, &data);
  std::string text(data, static_cast<std::size_t>(size));
  BIO_free(out);
  return text;
}

struct X509Free {
  void operator()(X509* x) const { X509_free(x); }
};
using X509Ptr = std::unique_ptr<X509, X509Free>;

// Every certificate of a PEM file; throws naming the file when it has none or cannot be read.
std::vector<X509Ptr> read_certificates(const std::filesystem::path& path, const char* what) {
  std::FILE* file = std::fopen(path.c_str(), "r");
  if (file == nullptr)
    throw core::Error("cannot read the " + std::string(what) + " " + path.string(),
                      "give a PEM file that exists and can be read");
  std::vector<X509Ptr> certificates;
  while (X509* x = PEM_read_X509(file, nullptr, nullptr, nullptr)) certificates.emplace_back(x);
  std::fclose(file);
  ERR_clear_error();  // The read that ended the loop.
  if (certificates.empty())
    throw core::Error(
        "the " + std::string(what) + " " + path.string() + " holds no PEM certificate",
        "give certificates as PEM (-----BEGIN CERTIFICATE-----); convert a JADE keystore with "
        "`keytool -exportcert -rfc`");
  return certificates;
}

// A socket BIO that never raises SIGPIPE (send with MSG_NOSIGNAL), so no process has to ignore it.
int bio_write(BIO* bio, const char* data, int size) {
  BIO_clear_retry_flags(bio);
  ssize_t n = ::send(static_cast<int>(BIO_get_fd(bio, nullptr)), data, static_cast<size_t>(size),
                     MSG_NOSIGNAL);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR))
    BIO_set_retry_write(bio);
  return static_cast<int>(n);
}

int bio_read(BIO* bio, char* data, int size) {
  BIO_clear_retry_flags(bio);
  ssize_t n =
      ::recv(static_cast<int>(BIO_get_fd(bio, nullptr)), data, static_cast<size_t>(size), 0);
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) BIO_set_retry_read(bio);
  return static_cast<int>(n);
}

const BIO_METHOD* nosignal_socket() {
  static BIO_METHOD* method = [] {
    const BIO_METHOD* socket = BIO_s_socket();
    BIO_METHOD* m = BIO_meth_new(BIO_TYPE_SOCKET, "coral socket");
    BIO_meth_set_write(m, bio_write);
    BIO_meth_set_read(m, bio_read);
    BIO_meth_set_ctrl(m, BIO_meth_get_ctrl(socket));  // fd, flush, close flag: as a socket BIO
    BIO_meth_set_create(m, BIO_meth_get_create(socket));
    BIO_meth_set_destroy(m, BIO_meth_get_destroy(socket));
    return m;
  }();
  return method;
}

int context_index() {
  static const int index = SSL_CTX_get_ex_new_index(0, nullptr, nullptr, nullptr, nullptr);
  return index;
}

int session_index() {  // the SSL's TlsSession: where a refused peer's subject is noted
  static const int index = SSL_get_ex_new_index(0, nullptr, nullptr, nullptr, nullptr);
  return index;
}

}  // namespace

struct TlsContext::Friends {
  std::vector<X509Ptr> certificates;
  bool has(X509* certificate) const {
    for (const auto& f : certificates)
      if (X509_cmp(f.get(), certificate) == 0) return true;
    return false;
  }
};

namespace {

// A peer passes when its certificate is a friend, or (with CAs) when its chain verified.
int verify(int preverified, X509_STORE_CTX* store) {
  auto* ssl =
      static_cast<SSL*>(X509_STORE_CTX_get_ex_data(store, SSL_get_ex_data_X509_STORE_CTX_idx()));
  auto* context =
      static_cast<const TlsContext*>(SSL_CTX_get_ex_data(SSL_get_SSL_CTX(ssl), context_index()));
  X509* leaf = X509_STORE_CTX_get0_cert(store);
  if (context->has_friends()) {
    if (leaf != nullptr && context->friend_list()->has(leaf)) return 1;
    if (!context->has_ca()) {
      X509_STORE_CTX_set_error(store, X509_V_ERR_CERT_UNTRUSTED);
      preverified = 0;
    }
  }
  if (preverified == 0 && leaf != nullptr) {
    auto* session = static_cast<TlsSession*>(SSL_get_ex_data(ssl, session_index()));
    if (session != nullptr) session->note_refused(subject_of(leaf));
  }
  return preverified;
}

}  // namespace

TlsContext::~TlsContext() { SSL_CTX_free(ctx_); }

bool TlsContext::has_friends() const { return friends_ != nullptr; }

std::shared_ptr<TlsContext> TlsContext::server(const TlsFiles& files) {
  core::require(!files.certificate.empty() && !files.key.empty(),
                "a TLS server needs a certificate and its key (--tls-cert and --tls-key)");
  return make(files, true);
}

std::shared_ptr<TlsContext> TlsContext::client(const TlsFiles& files) { return make(files, false); }

std::shared_ptr<TlsContext> TlsContext::make(const TlsFiles& files, bool server) {
  if (files.certificate.empty() != files.key.empty())
    throw core::Error("a TLS certificate needs its key, and a key its certificate",
                      "give both --tls-cert and --tls-key, or neither");
  std::shared_ptr<TlsContext> context(new TlsContext());
  context->server_ = server;
  context->require_peer_ = server && files.require_peer;
  SSL_CTX* ctx = SSL_CTX_new(server ? TLS_server_method() : TLS_client_method());
  if (ctx == nullptr) throw core::Error("cannot make a TLS context: " + openssl_errors());
  context->ctx_ = ctx;
  SSL_CTX_set_min_proto_version(ctx, TLS1_2_VERSION);
  SSL_CTX_set_options(ctx, SSL_OP_NO_RENEGOTIATION | SSL_OP_IGNORE_UNEXPECTED_EOF);
  SSL_CTX_set_mode(ctx, SSL_MODE_ENABLE_PARTIAL_WRITE | SSL_MODE_ACCEPT_MOVING_WRITE_BUFFER |
                            SSL_MODE_RELEASE_BUFFERS);
  SSL_CTX_set_ex_data(ctx, context_index(), context.get());
  if (!files.certificate.empty()) {
    read_certificates(files.certificate, "certificate");  // names a file that is not PEM
    if (SSL_CTX_use_certificate_chain_file(ctx, files.certificate.c_str()) != 1)
      throw core::Error(
          "cannot use the certificate " + files.certificate.string() + ": " + openssl_errors(),
          "give a PEM certificate (chain)");
    EVP_PKEY* key = nullptr;
    if (std::FILE* file = std::fopen(files.key.c_str(), "r")) {
      key = PEM_read_PrivateKey(file, nullptr, nullptr, nullptr);
      std::fclose(file);
    }
    if (key == nullptr)
      throw core::Error("cannot read the key " + files.key.string() + ": " + openssl_errors(),
                        "give the certificate's private key as unencrypted PEM");
    const int used = SSL_CTX_use_PrivateKey(ctx, key);
    EVP_PKEY_free(key);
    if (used != 1 || SSL_CTX_check_private_key(ctx) != 1)
      throw core::Error("the key " + files.key.string() + " does not match the certificate " +
                            files.certificate.string(),
                        "give the key the certificate was made for");
    context->own_subject_ = subject_of(SSL_CTX_get0_certificate(ctx));
  }
  if (!files.ca.empty()) {
    read_certificates(files.ca, "CA file");
    if (SSL_CTX_load_verify_locations(ctx, files.ca.c_str(), nullptr) != 1)
      throw core::Error("cannot load the CA file " + files.ca.string() + ": " + openssl_errors(),
                        "give CA certificates as PEM");
    context->has_ca_ = true;
  }
  if (!files.friends.empty()) {
    context->friends_ = std::make_unique<Friends>();
    context->friends_->certificates = read_certificates(files.friends, "friend list");
  }
  if (server) {
    if (context->has_ca_ || context->friends_) {
      int mode = SSL_VERIFY_PEER | (files.require_peer ? SSL_VERIFY_FAIL_IF_NO_PEER_CERT : 0);
      SSL_CTX_set_verify(ctx, mode, verify);
      // Session IDs are per context; resumption must not skip the client check of another one.
      static const unsigned char kId[] = "coral-acc";
      SSL_CTX_set_session_id_context(ctx, kId, sizeof kId - 1);
    } else if (files.require_peer) {
      throw core::Error("client certificates are required but none is trusted",
                        "give --tls-ca or --tls-friends with --tls-require-client");
    }
  } else {
    if (!context->has_ca_ && !context->friends_) {
      SSL_CTX_set_default_verify_paths(ctx);
      context->has_ca_ = true;  // the system's CAs
    }
    SSL_CTX_set_verify(ctx, SSL_VERIFY_PEER, verify);
  }
  return context;
}

// ---- TlsSession ----

TlsSession::TlsSession(const std::shared_ptr<TlsContext>& context, int fd, const std::string& host)
    : context_(context), ssl_(SSL_new(context->native())) {
  BIO* bio = BIO_new(nosignal_socket());
  BIO_set_fd(bio, fd, BIO_NOCLOSE);
  SSL_set_bio(ssl_, bio, bio);
  SSL_set_ex_data(ssl_, session_index(), this);
  if (context->is_server()) {
    SSL_set_accept_state(ssl_);
  } else {
    SSL_set_connect_state(ssl_);
    if (!host.empty()) {
      SSL_set_tlsext_host_name(ssl_, host.c_str());
      if (context->has_ca()) SSL_set1_host(ssl_, host.c_str());
    }
  }
}

TlsSession::~TlsSession() { SSL_free(ssl_); }

TlsSession::Status TlsSession::status_of(int ret, bool handshaking) {
  const int code = SSL_get_error(ssl_, ret);
  switch (code) {
    case SSL_ERROR_WANT_READ:
      return Status::kWantRead;
    case SSL_ERROR_WANT_WRITE:
      return Status::kWantWrite;
    case SSL_ERROR_ZERO_RETURN:
      ERR_clear_error();
      return Status::kClosed;
    case SSL_ERROR_SYSCALL:
      error_ = errno != 0 ? std::string("the connection failed: ") + std::strerror(errno)
                          : "the peer closed the connection";
      ERR_clear_error();
      return handshaking ? Status::kFailed : Status::kClosed;
    default: {
      const long verified = SSL_get_verify_result(ssl_);
      if (handshaking && verified != X509_V_OK) {
        const std::string who = !refused_subject_.empty()
                                    ? "the peer's certificate (" + refused_subject_ + ")"
                                    : "the peer's certificate";
        error_ =
            verified == X509_V_ERR_CERT_UNTRUSTED && context_->has_friends() && !context_->has_ca()
                ? who + " is not on the friend list"
                : who + " is not trusted: " + X509_verify_cert_error_string(verified);
        ERR_clear_error();
      } else {
        const int reason = ERR_GET_REASON(ERR_peek_error());
        const bool ours = reason == SSL_R_SSLV3_ALERT_BAD_CERTIFICATE ||
                          reason == SSL_R_TLSV13_ALERT_CERTIFICATE_REQUIRED ||
                          reason == SSL_R_TLSV1_ALERT_UNKNOWN_CA ||
                          reason == SSL_R_SSLV3_ALERT_CERTIFICATE_UNKNOWN;
        error_ = (ours ? "the peer refused this side's certificate (or that it showed none): "
                  : handshaking ? "the TLS handshake failed: "
                                : "TLS failed: ") +
                 openssl_errors();
      }
      return Status::kFailed;
    }
  }
}

TlsSession::Status TlsSession::handshake() {
  if (established_) return Status::kDone;
  ERR_clear_error();
  errno = 0;
  const int ret = SSL_do_handshake(ssl_);
  if (ret != 1) return status_of(ret, true);
  established_ = true;
  peer_subject_ = subject_of(SSL_get0_peer_certificate(ssl_));
  return Status::kDone;
}

TlsSession::Result TlsSession::read(char* data, std::size_t size) {
  ERR_clear_error();
  errno = 0;
  std::size_t got = 0;
  const int ret = SSL_read_ex(ssl_, data, size, &got);
  if (ret == 1) return {Status::kDone, got};
  return {status_of(ret, false), 0};
}

TlsSession::Result TlsSession::write(const char* data, std::size_t size) {
  ERR_clear_error();
  errno = 0;
  std::size_t put = 0;
  const int ret = SSL_write_ex(ssl_, data, size, &put);
  if (ret == 1) return {Status::kDone, put};
  return {status_of(ret, false), 0};
}

bool TlsSession::pending() const { return SSL_has_pending(ssl_) == 1; }

void TlsSession::shutdown() {
  if (!established_) return;
  ERR_clear_error();
  SSL_shutdown(ssl_);
  ERR_clear_error();
}

std::string TlsSession::protocol() const {
  if (!established_) return "";
  return std::string(SSL_get_version(ssl_)) + " " + SSL_get_cipher_name(ssl_);
}

namespace {

// A plain recv's or send's outcome: `n` bytes (none read: the peer's end), or errno's.
TlsSession::Result plain(ssize_t n, bool reading, std::string* error) {
  using Status = TlsSession::Status;
  if (n == 0 && reading) return {Status::kClosed, 0};
  if (n >= 0) return {Status::kDone, static_cast<std::size_t>(n)};
  if (errno == EAGAIN || errno == EWOULDBLOCK)
    return {reading ? Status::kWantRead : Status::kWantWrite, 0};
  if (error) *error = std::strerror(errno);
  return {Status::kFailed, 0};
}

TlsSession::Result tls_outcome(TlsSession& tls, TlsSession::Result r, std::string* error) {
  if (r.status == TlsSession::Status::kFailed && error) *error = tls.error();
  return r;
}

}  // namespace

TlsSession::Result socket_read(int fd, TlsSession* tls, char* data, std::size_t size,
                               std::string* error) {
  if (tls) return tls_outcome(*tls, tls->read(data, size), error);
  for (;;) {
    const ssize_t n = ::recv(fd, data, size, 0);
    if (n < 0 && errno == EINTR) continue;
    return plain(n, true, error);
  }
}

TlsSession::Result socket_write(int fd, TlsSession* tls, const char* data, std::size_t size,
                                std::string* error) {
  if (tls) return tls_outcome(*tls, tls->write(data, size), error);
  for (;;) {
    const ssize_t n = ::send(fd, data, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    return plain(n, false, error);
  }
}

std::string certificate_subject(const std::filesystem::path& pem) {
  auto certificates = read_certificates(pem, "certificate");
  return subject_of(certificates.front().get());
}

}  // namespace coral::net
