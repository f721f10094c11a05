#include "hal/posix/udp_socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

namespace posix_udp {

namespace {
constexpr int kSendAttempts = 8;
constexpr int64_t kNsPerS = 1000000000;
}  // namespace

bool make_endpoint(const char* address, uint16_t port, sockaddr_in& out) {
  std::memset(&out, 0, sizeof out);
  out.sin_family = AF_INET;
  out.sin_port = htons(port);
  return address != nullptr && inet_pton(AF_INET, address, &out.sin_addr) == 1;
}

bool same_endpoint(const sockaddr_in& a, const sockaddr_in& b) {
  return a.sin_family == b.sin_family && a.sin_port == b.sin_port && a.sin_addr.s_addr == b.sin_addr.s_addr;
}

void format_endpoint(const sockaddr_in& endpoint, char* text, size_t text_size) {
  if (text_size == 0) return;
  char address[INET_ADDRSTRLEN] = "?";
  inet_ntop(AF_INET, &endpoint.sin_addr, address, sizeof address);
  std::snprintf(text, text_size, "%s:%u", address, static_cast<unsigned>(ntohs(endpoint.sin_port)));
}

int open_bound_socket(const sockaddr_in& local, char* error, size_t error_size) {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    std::snprintf(error, error_size, "socket: %s", std::strerror(errno));
    return -1;
  }
  if (bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    char where[48];
    format_endpoint(local, where, sizeof where);
    std::snprintf(error, error_size, "bind %s: %s", where, std::strerror(errno));
    close(fd);
    return -1;
  }
  return fd;
}

void close_socket(int fd) {
  if (fd >= 0) close(fd);
}

ReceiveStatus receive_datagram(int fd, uint8_t* buffer, size_t capacity, size_t& length, sockaddr_in& from) {
  for (int attempt = 0; attempt < 4; ++attempt) {
    socklen_t from_size = sizeof from;
    const ssize_t n = recvfrom(fd, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&from),
                               &from_size);
    if (n >= 0) {
      length = static_cast<size_t>(n);
      return ReceiveStatus::kDatagram;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return ReceiveStatus::kEmpty;
    return ReceiveStatus::kError;
  }
  return ReceiveStatus::kEmpty;
}

bool send_datagram(int fd, const uint8_t* bytes, size_t length, const sockaddr_in& to) {
  for (int attempt = 0; attempt < kSendAttempts; ++attempt) {
    const ssize_t n = sendto(fd, bytes, length, 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
    if (n == static_cast<ssize_t>(length)) return true;
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) continue;
    return false;
  }
  return false;
}

bool wait_readable(int fd, int64_t timeout_ns) {
  if (timeout_ns < 0) timeout_ns = 0;
  pollfd p{};
  p.fd = fd;
  p.events = POLLIN;
  timespec timeout{};
  timeout.tv_sec = static_cast<time_t>(timeout_ns / kNsPerS);
  timeout.tv_nsec = static_cast<long>(timeout_ns % kNsPerS);
  const int n = ppoll(&p, 1, &timeout, nullptr);
  return n > 0 && (p.revents & POLLIN) != 0;
}

int64_t monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<int64_t>(t.tv_sec) * kNsPerS + t.tv_nsec;
}

int64_t thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<int64_t>(t.tv_sec) * kNsPerS + t.tv_nsec;
}

void sleep_until_ns(int64_t deadline_ns) {
  timespec deadline{};
  deadline.tv_sec = static_cast<time_t>(deadline_ns / kNsPerS);
  deadline.tv_nsec = static_cast<long>(deadline_ns % kNsPerS);
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &deadline, nullptr);
}

void request_fine_timer_slack() { prctl(PR_SET_TIMERSLACK, 1000UL, 0UL, 0UL, 0UL); }

}  // namespace posix_udp
