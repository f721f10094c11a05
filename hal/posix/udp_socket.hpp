#pragma once
// Small POSIX helpers for the Agility UDP link, shared by the firmware's UDP backend (hal/udp/),
// the simulator server (host_sim/udp_server/) and the loopback tests: IPv4 endpoints, a
// non-blocking bound datagram socket, one-datagram receive, send, a wait with nanosecond
// timeout, and the monotonic clock. No hal:: functions here (this library is linked into every
// hosted program, whatever its backend).
//
// IPv4 only, numeric addresses only (inet_pton): the Cassie network is a fixed private subnet
// and the tests use 127.0.0.1, so there is nothing to resolve.
#include <netinet/in.h>

#include <cstddef>
#include <cstdint>

namespace posix_udp {

// Fills `out` from a dotted-quad address and a port. False if the address does not parse.
bool make_endpoint(const char* address, uint16_t port, sockaddr_in& out);

bool same_endpoint(const sockaddr_in& a, const sockaddr_in& b);

// "a.b.c.d:port" into `text` (always NUL-terminated).
void format_endpoint(const sockaddr_in& endpoint, char* text, size_t text_size);

// A non-blocking UDP socket bound to `local`. Returns the descriptor, or −1 with a message in
// `error`.
int open_bound_socket(const sockaddr_in& local, char* error, size_t error_size);

void close_socket(int fd);

enum class ReceiveStatus : uint8_t {
  kDatagram,  // one datagram read
  kEmpty,     // nothing queued
  kError,     // a socket error other than "nothing queued" (errno kept)
};

// Reads one queued datagram without blocking. `length` is the datagram's real size, even when it
// was larger than `capacity` (then only `capacity` bytes were stored): a size check on `length`
// therefore sees oversized datagrams for what they are.
ReceiveStatus receive_datagram(int fd, uint8_t* buffer, size_t capacity, size_t& length, sockaddr_in& from);

// Sends one datagram; retries a few times on EINTR/EAGAIN/ENOBUFS (Agility's send_packet retries
// until it succeeds; a bounded retry keeps the 2 kHz loop bounded). False if it was not sent.
bool send_datagram(int fd, const uint8_t* bytes, size_t length, const sockaddr_in& to);

// Waits until `fd` is readable or `timeout_ns` has passed (ppoll, so sub-millisecond timeouts
// work). True if readable; false on timeout or on a signal (the caller re-checks its stop flag).
bool wait_readable(int fd, int64_t timeout_ns);

// CLOCK_MONOTONIC in nanoseconds.
int64_t monotonic_ns();

// CLOCK_THREAD_CPUTIME_ID in nanoseconds: CPU time the calling thread has used.
int64_t thread_cpu_ns();

// Sleeps until the absolute CLOCK_MONOTONIC time `deadline_ns` (clock_nanosleep, TIMER_ABSTIME:
// absolute deadlines do not accumulate drift). Returns early only on a signal.
void sleep_until_ns(int64_t deadline_ns);

// Asks the kernel for a 1 µs timer slack on this thread (default 50 µs), so 500 µs waits and
// deadlines are met to within scheduling jitter rather than the slack.
void request_fine_timer_slack();

}  // namespace posix_udp
