#pragma once
/// \file
/// A private Mosquitto broker for tests and benchmarks: its own config in a temporary
/// directory, 127.0.0.1 on a free port, persistence on (so restart() keeps sessions and queued
/// messages), optional password file, optional TLS with certificates made for the occasion by
/// the openssl command; started as a child process and stopped by its PID.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace coral::transport::testing {

/// Options of the test broker.
struct BrokerOptions {
  /// User/password pairs; when given, anonymous clients are refused.
  std::vector<std::pair<std::string, std::string>> users;
  /// An ACL file for the broker (acl_file), e.g. the shipped transport/mqtt/mosquitto/coral.acl.
  std::string acl_file;
  /// The mosquitto executable.
  std::string executable = "mosquitto";
  /// TLS only: the fixture makes a CA, a server certificate for 127.0.0.1 and localhost, and a
  /// client certificate, all signed by that CA.
  bool tls = false;
  /// TLS: refuse clients that present no certificate signed by the CA.
  bool require_client_certificate = false;
};

/// A running Mosquitto broker owned by the test.
class MosquittoBroker {
 public:
  /// Starts the broker and waits until it accepts connections; throws core::Error.
  explicit MosquittoBroker(BrokerOptions options = {});
  /// Stops it (SIGTERM, then SIGKILL) and removes the directory.
  ~MosquittoBroker();
  MosquittoBroker(const MosquittoBroker&) = delete;
  MosquittoBroker& operator=(const MosquittoBroker&) = delete;

  /// The port it listens on.
  int port() const { return port_; }
  /// tcp://127.0.0.1:<port>, or ssl://127.0.0.1:<port> with TLS.
  std::string url() const;
  /// TLS: the CA certificate, a client certificate and its key (PEM files); a second CA that
  /// signed nothing here (for refusals).
  std::string ca_file() const { return directory_ + "/ca.crt"; }
  std::string client_cert_file() const { return directory_ + "/client.crt"; }
  std::string client_key_file() const { return directory_ + "/client.key"; }
  std::string other_ca_file() const { return directory_ + "/other-ca.crt"; }
  /// Stops the broker gracefully (it saves its persistence file).
  void stop();
  /// Starts it again on the same port with the same state.
  void start();

 private:
  BrokerOptions options_;
  std::string directory_;
  int port_ = 0;
  pid_t pid_ = -1;
};

/// A TCP port on 127.0.0.1 that was free a moment ago.
int free_port();

/// A TCP port on 127.0.0.1 bound, but not listening, for as long as this lives: a connection to
/// it is refused, and no other socket of the run can be given it meanwhile (a port from
/// free_port() can be handed to the next server that asks, even the test's own).
class RefusingPort {
 public:
  RefusingPort();
  ~RefusingPort();
  RefusingPort(const RefusingPort&) = delete;
  RefusingPort& operator=(const RefusingPort&) = delete;
  int port() const { return port_; }

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace coral::transport::testing
