#pragma once
/// \file
/// A private Mosquitto broker for tests and benchmarks: its own config in a temporary
/// directory, 127.0.0.1 on a free port, persistence on (so restart() keeps sessions and queued
/// messages), optional password file; started as a child process and stopped by its PID.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace coral::transport::testing {

/// Options of the test broker.
struct BrokerOptions {
  /// User/password pairs; when given, anonymous clients are refused.
  std::vector<std::pair<std::string, std::string>> users;
  /// The mosquitto executable.
  std::string executable = "mosquitto";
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
  /// tcp://127.0.0.1:<port>.
  std::string url() const;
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

}  // namespace coral::transport::testing
