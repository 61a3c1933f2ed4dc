#pragma once
// A scripted MSL referee box on loopback for the tests of the base station's link to it: it
// accepts the station and writes what a test says.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <string>

namespace coulomb {

// A scripted referee box on loopback: it accepts the base station and writes what a test says.
class ScriptedBox {
 public:
  ScriptedBox() {
    listener_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    EXPECT_EQ(::bind(listener_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(::listen(listener_, 4), 0);
    socklen_t length = sizeof a;
    ::getsockname(listener_, reinterpret_cast<sockaddr*>(&a), &length);
    port_ = ntohs(a.sin_port);
  }
  ~ScriptedBox() {
    hang_up();
    ::close(listener_);
  }
  std::uint16_t port() const { return port_; }
  // True once a base station connected (waits up to a second).
  bool accept_station() {
    pollfd p{listener_, POLLIN, 0};
    if (::poll(&p, 1, 1000) != 1) return false;
    station_ = ::accept(listener_, nullptr, nullptr);
    return station_ >= 0;
  }
  // A connection waiting to be accepted (after 50 ms).
  bool station_waiting() {
    pollfd p{listener_, POLLIN, 0};
    return ::poll(&p, 1, 50) == 1;
  }
  void write(const std::string& bytes) { ASSERT_EQ(::send(station_, bytes.data(), bytes.size(), MSG_NOSIGNAL), static_cast<ssize_t>(bytes.size())); }
  void hang_up() {
    if (station_ >= 0) ::close(station_);
    station_ = -1;
  }
  // What the station sent, up to its first terminator (waits up to a second).
  std::string read_message() {
    std::string got;
    char c = 0;
    while (true) {
      pollfd p{station_, POLLIN, 0};
      if (::poll(&p, 1, 1000) != 1 || ::recv(station_, &c, 1, 0) != 1) return got;
      if (c == '\0') return got;
      got.push_back(c);
    }
  }

 private:
  int listener_{-1};
  int station_{-1};
  std::uint16_t port_{0};
};

}  // namespace coulomb
