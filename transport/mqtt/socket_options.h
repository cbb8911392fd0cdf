#pragma once
/// \file
/// Socket options for a TCP connection the process does not own (Paho neither sets them nor
/// exposes its socket).

namespace coral::transport::mqtt {

/// Sets TCP_NODELAY on this process's TCP sockets whose peer is `peer_port` (found through
/// /proc/self/fd): without it each small MQTT packet waits for a delayed ACK (40 ms on loopback).
void enable_tcp_nodelay(int peer_port);

}  // namespace coral::transport::mqtt
