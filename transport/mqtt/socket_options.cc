#include "transport/mqtt/socket_options.h"

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <cstdlib>

namespace coral::transport::mqtt {

// Nagle's algorithm with delayed ACKs turns every small MQTT packet into a 40 ms wait on
// loopback.
void enable_tcp_nodelay(int peer_port) {
  DIR* fds = ::opendir("/proc/self/fd");
  if (!fds) return;
  while (dirent* entry = ::readdir(fds)) {
    int fd = std::atoi(entry->d_name);
    if (fd <= 2) continue;
    sockaddr_storage peer{};
    socklen_t length = sizeof peer;
    if (::getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &length) != 0) continue;
    int port = peer.ss_family == AF_INET ? ntohs(reinterpret_cast<sockaddr_in*>(&peer)->sin_port)
               : peer.ss_family == AF_INET6
                   ? ntohs(reinterpret_cast<sockaddr_in6*>(&peer)->sin6_port)
                   : -1;
    if (port != peer_port) continue;
    int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  ::closedir(fds);
}

}  // namespace coral::transport::mqtt
