#include "transport/testing/jade_peer.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "core/error.h"

namespace coral::transport::testing {

namespace {

constexpr char kJadeAnswer[] =
    "HTTP/1.1 200 OK\r\nContent-Type: text/html\r\nCache-Control: no-cache\r\n"
    "Connection: Keep-Alive\r\n\r\n<html><body><h1>200 OK</h1></body></html>\r\n";

std::string crlf(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '\n' ? std::string("\r\n") : std::string(1, c);
  return out;
}

void write_all(int fd, const std::string& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return;
    done += static_cast<size_t>(n);
  }
}

// Appends what one read brings to `buffer`; false on EOF, error, stop, or 30 s of silence.
bool fill(int fd, int stop_fd, std::string& buffer) {
  pollfd fds[2] = {{fd, POLLIN, 0}, {stop_fd, POLLIN, 0}};
  if (::poll(fds, stop_fd >= 0 ? 2 : 1, 30000) <= 0) return false;
  if (stop_fd >= 0 && (fds[1].revents & POLLIN)) return false;
  char chunk[8192];
  ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
  if (n <= 0) return false;
  buffer.append(chunk, static_cast<size_t>(n));
  return true;
}

}  // namespace

std::string JadeCapture::bytes() const {
  std::string out = request_line + "\r\n";
  for (const auto& [name, value] : headers) out += name + ": " + value + "\r\n";
  return out + "\r\n" + body;
}

JadeCapture read_jade_capture(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::Error("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  JadeCapture capture;
  const size_t blank = text.find("\n\n");
  std::istringstream head(text.substr(0, blank));
  std::getline(head, capture.request_line);
  std::string line;
  while (std::getline(head, line)) {
    auto colon = line.find(':');
    capture.headers[line.substr(0, colon)] = line.substr(colon + 2);
  }
  const std::string body = text.substr(blank + 2);
  const std::string content_type = capture.headers["Content-Type"];
  const size_t q = content_type.find('"');
  const std::string boundary = "--" + content_type.substr(q + 1, content_type.rfind('"') - q - 1);
  const size_t xml = body.find("<?xml");
  const size_t xml_end = body.find("\n" + boundary, xml);
  const size_t acl = body.find("Content-Type: application/text\n\n", xml_end) +
                     std::string("Content-Type: application/text\n\n").size();
  const size_t acl_end = body.find("\n" + boundary + "--");
  // Framing (CRLF) | envelope (its own LF) | framing | payload (its own LF) | framing.
  capture.body = crlf(body.substr(0, xml)) + body.substr(xml, xml_end - xml) +
                 crlf(body.substr(xml_end, acl - xml_end)) + body.substr(acl, acl_end - acl) +
                 crlf(body.substr(acl_end));
  capture.payload = body.substr(acl, acl_end - acl);
  return capture;
}

// ---- server ----

JadeLikeServer::JadeLikeServer(JadeServerMode mode) : mode_(mode) {
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listen_fd_, 64) != 0)
    throw core::Error("JadeLikeServer: cannot listen on 127.0.0.1");
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  if (::pipe2(stop_pipe_, O_CLOEXEC) != 0) throw core::Error("JadeLikeServer: pipe");
  acceptor_ = std::thread([this] { accept_loop(); });
}

JadeLikeServer::~JadeLikeServer() {
  char x = 'x';
  [[maybe_unused]] auto n = ::write(stop_pipe_[1], &x, 1);
  acceptor_.join();
  for (auto& t : threads_) t.join();
  ::close(listen_fd_);
  ::close(stop_pipe_[0]);
  ::close(stop_pipe_[1]);
}

std::string JadeLikeServer::url() const {
  return "http://127.0.0.1:" + std::to_string(port_) + "/acc";
}

void JadeLikeServer::accept_loop() {
  for (;;) {
    pollfd fds[2] = {{listen_fd_, POLLIN, 0}, {stop_pipe_[0], POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0) return;
    if (fds[1].revents & POLLIN) return;
    int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    int connection;
    {
      std::lock_guard lock(mutex_);
      connection = ++connections_;
    }
    threads_.emplace_back([this, fd, connection] { serve(fd, connection); });
  }
}

void JadeLikeServer::serve(int fd, int connection) {
  std::string buffer;
  for (int number = 1;; ++number) {
    ReceivedRequest request;
    request.connection = connection;
    // Header lines up to the blank line.
    bool ok = true;
    bool first = true;
    for (;;) {
      size_t nl;
      while ((nl = buffer.find('\n')) == std::string::npos)
        if (!(ok = fill(fd, stop_pipe_[0], buffer))) break;
      if (!ok) break;
      std::string line = buffer.substr(0, nl > 0 && buffer[nl - 1] == '\r' ? nl - 1 : nl);
      buffer.erase(0, nl + 1);
      if (first) {
        request.request_line = line;
        first = false;
        if (mode_ == JadeServerMode::kDropSecond && number == 2) {
          ok = false;  // Closed with the request unread: the client must send it again.
          break;
        }
        continue;
      }
      if (line.empty()) break;
      auto colon = line.find(':');
      request.headers[line.substr(0, colon)] =
          colon == std::string::npos ? "" : line.substr(line.find_first_not_of(' ', colon + 1));
    }
    if (!ok) break;
    size_t length = 0;
    for (const auto& [name, value] : request.headers)
      if (name == "Content-Length" || name == "content-length") length = std::stoul(value);
    while (buffer.size() < length)
      if (!(ok = fill(fd, stop_pipe_[0], buffer))) break;
    if (!ok) break;
    request.body = buffer.substr(0, length);
    buffer.erase(0, length);
    {
      std::lock_guard lock(mutex_);
      requests_.push_back(std::move(request));
    }
    received_.notify_all();
    if (mode_ == JadeServerMode::kNeverAnswer) continue;
    write_all(fd, kJadeAnswer);
    if (mode_ == JadeServerMode::kCloseAfterAnswer) break;
  }
  ::close(fd);
}

bool JadeLikeServer::wait_for_requests(std::size_t count, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return received_.wait_for(lock, timeout, [&] { return requests_.size() >= count; });
}

std::vector<ReceivedRequest> JadeLikeServer::requests() const {
  std::lock_guard lock(mutex_);
  return requests_;
}

int JadeLikeServer::connections() const {
  std::lock_guard lock(mutex_);
  return connections_;
}

// ---- client ----

JadeLikeClient::JadeLikeClient(int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0)
    throw core::Error("JadeLikeClient: cannot connect to 127.0.0.1:" + std::to_string(port));
}

JadeLikeClient::~JadeLikeClient() { ::close(fd_); }

void JadeLikeClient::send(const std::string& bytes) { write_all(fd_, bytes + "\r\n"); }

std::optional<std::string> JadeLikeClient::read_line(
    std::chrono::steady_clock::time_point deadline) {
  size_t nl;
  while ((nl = buffer_.find('\n')) == std::string::npos) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd fd{fd_, POLLIN, 0};
    if (left.count() <= 0 || ::poll(&fd, 1, static_cast<int>(left.count())) <= 0)
      return std::nullopt;
    char chunk[8192];
    ssize_t n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n <= 0) return std::nullopt;
    buffer_.append(chunk, static_cast<size_t>(n));
  }
  std::string line = buffer_.substr(0, nl > 0 && buffer_[nl - 1] == '\r' ? nl - 1 : nl);
  buffer_.erase(0, nl + 1);
  return line;
}

std::optional<int> JadeLikeClient::read_status(std::chrono::milliseconds timeout,
                                               std::vector<std::string>* skipped,
                                               std::map<std::string, std::string>* headers) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  std::optional<std::string> line;
  while ((line = read_line(deadline)) && line->rfind("HTTP/1.", 0) != 0)
    if (skipped) skipped->push_back(*line);
  if (!line) return std::nullopt;
  int status = std::stoi(line->substr(9, 3));
  while ((line = read_line(deadline)) && !line->empty()) {
    auto colon = line->find(':');
    if (headers && colon != std::string::npos)
      (*headers)[line->substr(0, colon)] = line->substr(line->find_first_not_of(' ', colon + 1));
  }
  return status;
}

}  // namespace coral::transport::testing
