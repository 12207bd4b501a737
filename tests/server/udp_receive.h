#pragma once
// Reading a test client's datagrams in the protocol tests.
#include <chrono>
#include <string>
#include <vector>

#include "server/net/udp_client.h"

namespace pg::server::testing {

// Every datagram until none has arrived for `quiet`.
inline std::vector<std::string> receiveAll(UdpClient& c, std::chrono::milliseconds quiet = std::chrono::milliseconds(200)) {
  std::vector<std::string> out;
  while (auto m = c.receive(quiet)) out.push_back(*m);
  return out;
}

// Datagrams up to and including the first that starts with `prefix` (or until none has arrived
// for `timeout`), everything read on the way.
inline std::vector<std::string> receiveUntil(UdpClient& c, const std::string& prefix,
                                             std::chrono::milliseconds timeout = std::chrono::milliseconds(3000)) {
  std::vector<std::string> out;
  while (auto m = c.receive(timeout)) {
    out.push_back(*m);
    if (m->rfind(prefix, 0) == 0) break;
  }
  return out;
}

}  // namespace pg::server::testing
