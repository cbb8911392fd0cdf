#include "transport/testing/mosquitto_broker.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <pwd.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "core/error.h"
#include "net/testing/test_pki.h"

namespace coral::transport::testing {
namespace {

bool accepts_connections(int port) {
  int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return ok;
}

}  // namespace

int free_port() { return RefusingPort().port(); }  // bound, then released at once

RefusingPort::RefusingPort() : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  core::require(fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0,
                "no free TCP port on 127.0.0.1");
  socklen_t length = sizeof address;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&address), &length);
  port_ = ntohs(address.sin_port);
}

RefusingPort::~RefusingPort() {
  if (fd_ >= 0) ::close(fd_);
}

MosquittoBroker::MosquittoBroker(BrokerOptions options) : options_(std::move(options)) {
  char pattern[] = "/tmp/coral-mosquitto-XXXXXX";
  core::require(::mkdtemp(pattern) != nullptr, "cannot create a temporary directory");
  directory_ = pattern;
  port_ = free_port();
  std::ofstream config(directory_ + "/mosquitto.conf");
  // Run as the current user, so the broker can write its private directory when started by root.
  const passwd* me = ::getpwuid(::getuid());
  if (me) config << "user " << me->pw_name << "\n";
  config << "listener " << port_ << " 127.0.0.1\n"
         << "persistence true\npersistence_location " << directory_ << "/\n"
         << "set_tcp_nodelay true\nautosave_interval 0\nmax_queued_messages "
            "0\nmax_inflight_messages 0\n"
         << "log_dest file " << directory_ << "/mosquitto.log\n";
  if (!options_.acl_file.empty()) config << "acl_file " << options_.acl_file << "\n";
  if (options_.users.empty()) {
    config << "allow_anonymous true\n";
  } else {
    config << "allow_anonymous false\npassword_file " << directory_ << "/passwords\n";
    std::ofstream passwords(directory_ + "/passwords");
    for (const auto& [user, password] : options_.users)
      passwords << user << ":" << password << "\n";
    passwords.close();
    std::string command = "mosquitto_passwd -U " + directory_ + "/passwords";
    core::require(std::system(command.c_str()) == 0, "mosquitto_passwd failed");
  }
  if (options_.tls) {
    net::testing::make_test_pki(directory_);
    config << "cafile " << directory_ << "/ca.crt\ncertfile " << directory_
           << "/server.crt\nkeyfile " << directory_ << "/server.key\n"
           << "require_certificate " << (options_.require_client_certificate ? "true" : "false")
           << "\n";
  }
  config.close();
  start();
}

MosquittoBroker::~MosquittoBroker() {
  stop();
  std::error_code ignored;
  std::filesystem::remove_all(directory_, ignored);
}

std::string MosquittoBroker::url() const {
  return (options_.tls ? "ssl://127.0.0.1:" : "tcp://127.0.0.1:") + std::to_string(port_);
}

void MosquittoBroker::start() {
  if (pid_ > 0) return;
  std::string config = directory_ + "/mosquitto.conf";
  pid_ = ::fork();
  core::require(pid_ >= 0, "fork failed");
  if (pid_ == 0) {
    ::execlp(options_.executable.c_str(), options_.executable.c_str(), "-c", config.c_str(),
             static_cast<char*>(nullptr));
    ::_exit(127);
  }
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!accepts_connections(port_)) {
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      throw core::Error("mosquitto exited at start (see " + directory_ + "/mosquitto.log)",
                        "install it with scripts/setup (Debian package mosquitto)");
    }
    core::require(std::chrono::steady_clock::now() < deadline,
                  "mosquitto did not listen on port " + std::to_string(port_) + " within 20 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // Polling, not synchronization.
  }
}

void MosquittoBroker::stop() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  int status = 0;
  while (::waitpid(pid_, &status, WNOHANG) != pid_) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  pid_ = -1;
}

}  // namespace coral::transport::testing
