#pragma once
// The server's binary log (`cassie-sim -l FILE`), the record layout of Agility's cassiesim log:
// one 755-byte record per simulator step, no file header,
//   bytes   0..696  packed cassie_out_t  (what the step reported; facts appendix layout)
//   bytes 697..754  packed cassie_user_in_t (the command the step applied: torque[10] float32
//                   at 697 + 4i, telemetry[9] int16 at 737 + 2i)
// little-endian, float32 for every double, exactly as on the wire without the 2-byte header.
// Record k belongs to the step that ended at simulated time (k + 1) × 0.5 ms.
#include <cstdint>
#include <cstdio>
#include <string>

#include "hal/cassie_udp/cassie_out.hpp"
#include "hal/cassie_udp/cassie_user_in.hpp"

namespace host_sim::udp_server {

constexpr size_t kAgilityLogRecordBytes = cassie_udp::kCassieOutPackedBytes + cassie_udp::kCassieUserInPackedBytes;

class AgilityLog {
 public:
  AgilityLog() = default;
  ~AgilityLog() { close(); }
  AgilityLog(const AgilityLog&) = delete;
  AgilityLog& operator=(const AgilityLog&) = delete;

  // Creates (truncates) `path`. False with a message in `error` if it cannot be opened.
  bool open(const std::string& path, std::string& error);
  bool is_open() const { return file_ != nullptr; }
  // Appends one record; false after a write error.
  bool write(const cassie_udp::CassieOut& out, const cassie_udp::CassieUserIn& in);
  // False if any write, the flush or the close failed (a full disk): the log is incomplete.
  bool close();

 private:
  std::FILE* file_ = nullptr;
  bool failed_ = false;
};

}  // namespace host_sim::udp_server
