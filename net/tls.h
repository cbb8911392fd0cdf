#pragma once
/// \file
/// TLS for the platform's HTTP doors (issue 33, part 1): the ACC of the HTTP MTP, its sender and
/// the dashboard. One `TlsContext` holds what a side needs — its certificate and key, whom it
/// trusts — read from PEM files once; `TlsSession` is one connection's TLS over a non-blocking
/// socket, driven by the caller's event loop (it never blocks and never owns the socket).
///
/// Whom a side trusts:
/// - `ca`: a PEM bundle of CA certificates; a peer's chain must verify against one of them (the
///   client also checks that the server's certificate names the host it dialled).
/// - `friends`: a PEM bundle of trusted certificates — a friend list, as JADE's HTTPS MTP has
///   (`jade.mtp.http.https.FriendListAuthentication`): a peer is trusted when the certificate it
///   presents is one of them, byte for byte, self-signed or not, whatever name it carries.
/// - Both: a peer that passes either is trusted. Neither: a client trusts the system's CAs; a
///   server verifies no client.
/// A server with `require_peer` refuses (during the handshake) a client without a trusted
/// certificate; without it, a client may present one, and its subject is then known to the
/// permissions (platform/permissions.h `subject:`).
///
/// TLS 1.2 and 1.3 only; renegotiation is refused (RFC 5746 storms cost nothing); a session's
/// buffers are released while it is idle (SSL_MODE_RELEASE_BUFFERS), so an idle TLS connection
/// costs little more than a plain one.

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>

using SSL_CTX = struct ssl_ctx_st;
using SSL = struct ssl_st;

namespace coral::net {

/// Where a side's TLS material is (PEM files).
struct TlsFiles {
  std::filesystem::path certificate;  ///< this side's certificate (chain), PEM
  std::filesystem::path key;          ///< its private key, PEM, unencrypted
  std::filesystem::path ca;           ///< CA certificates peers' chains must verify against
  std::filesystem::path friends;      ///< certificates trusted as they are (a friend list)
  bool require_peer = false;          ///< server: a client without a trusted certificate is refused
};

class TlsContext {
 public:
  /// A server's context: `certificate` and `key` are required. Throws core::Error naming the
  /// file that is missing or wrong (not PEM, key not matching the certificate, no certificate
  /// in a bundle).
  static std::shared_ptr<TlsContext> server(const TlsFiles& files);
  /// A client's context: `certificate`/`key` optional (both or neither: a client certificate).
  static std::shared_ptr<TlsContext> client(const TlsFiles& files);
  ~TlsContext();
  TlsContext(const TlsContext&) = delete;
  TlsContext& operator=(const TlsContext&) = delete;

  bool is_server() const { return server_; }
  /// A server that refuses clients without a trusted certificate.
  bool requires_peer() const { return require_peer_; }
  /// Whether the peer's certificate is checked against a friend list.
  bool has_friends() const;
  /// Whether the peer's certificate is checked against CAs (a client also checks the host name).
  bool has_ca() const { return has_ca_; }
  SSL_CTX* native() const { return ctx_; }
  /// The subject (RFC 4514 text) of this side's own certificate; empty without one.
  const std::string& own_subject() const { return own_subject_; }

  struct Friends;
  const Friends* friend_list() const { return friends_.get(); }

 private:
  TlsContext() = default;
  static std::shared_ptr<TlsContext> make(const TlsFiles& files, bool server);
  SSL_CTX* ctx_ = nullptr;
  bool server_ = false;
  bool require_peer_ = false;
  bool has_ca_ = false;
  std::string own_subject_;
  std::unique_ptr<Friends> friends_;
};

/// One connection's TLS, on a non-blocking socket the caller owns and polls.
class TlsSession {
 public:
  /// What an operation needs before it can go on.
  enum class Status { kDone, kWantRead, kWantWrite, kClosed, kFailed };
  struct Result {
    Status status = Status::kDone;
    std::size_t bytes = 0;  ///< read or written (kDone)
  };

  /// A session on `fd`; a client names the `host` it dialled (checked against the certificate
  /// when the context has CAs, and sent as SNI).
  TlsSession(const std::shared_ptr<TlsContext>& context, int fd, const std::string& host = "");
  ~TlsSession();
  TlsSession(const TlsSession&) = delete;
  TlsSession& operator=(const TlsSession&) = delete;

  /// Advances the handshake: kDone once it is complete.
  Status handshake();
  bool established() const { return established_; }
  /// Reads up to `size` bytes; kDone with bytes > 0, or what it waits for.
  Result read(char* data, std::size_t size);
  /// Writes up to `size` bytes (a part may be written: see bytes).
  Result write(const char* data, std::size_t size);
  /// Whether bytes already decrypted wait to be read (the socket will not say).
  bool pending() const;
  /// Sends close_notify (best effort; never waits).
  void shutdown();

  /// Why the session failed (the handshake's or the last operation's), naming the peer's fault
  /// when it is known ("the peer's certificate is not on the friend list", …).
  const std::string& error() const { return error_; }
  /// The peer certificate's subject (RFC 4514); empty when it presented none.
  const std::string& peer_subject() const { return peer_subject_; }
  /// The negotiated protocol ("TLSv1.3") and cipher, once established.
  std::string protocol() const;
  /// (For the certificate check.) Notes the subject of a certificate the check refused.
  void note_refused(std::string subject) { refused_subject_ = std::move(subject); }

 private:
  Status status_of(int ret, bool handshaking);
  std::shared_ptr<TlsContext> context_;
  SSL* ssl_ = nullptr;
  bool established_ = false;
  std::string error_;
  std::string peer_subject_;
  std::string refused_subject_;
};

/// One read or write on a non-blocking socket that may carry TLS (`tls` null: plain), in the
/// terms of TlsSession: kDone with the bytes moved, kWantRead / kWantWrite when the socket must
/// be readable / writable first, kClosed at the end of the peer's stream, kFailed with `error`
/// (when given) saying why. An interrupted call is retried.
TlsSession::Result socket_read(int fd, TlsSession* tls, char* data, std::size_t size,
                               std::string* error = nullptr);
TlsSession::Result socket_write(int fd, TlsSession* tls, const char* data, std::size_t size,
                                std::string* error = nullptr);

/// The RFC 4514 text of a certificate file's subject (for the permissions and the log); throws
/// core::Error naming the file.
std::string certificate_subject(const std::filesystem::path& pem);

}  // namespace coral::net
