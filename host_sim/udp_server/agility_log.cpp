#include "host_sim/udp_server/agility_log.hpp"

#include <cerrno>
#include <cstring>

#include "hal/cassie_udp/cassie_out_codec.hpp"
#include "hal/cassie_udp/cassie_user_in_codec.hpp"

namespace host_sim::udp_server {

bool AgilityLog::open(const std::string& path, std::string& error) {
  close();
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) {
    error = "cannot open log " + path + ": " + std::strerror(errno);
    return false;
  }
  failed_ = false;
  return true;
}

bool AgilityLog::write(const cassie_udp::CassieOut& out, const cassie_udp::CassieUserIn& in) {
  if (file_ == nullptr) return false;
  uint8_t record[kAgilityLogRecordBytes];
  cassie_udp::pack_cassie_out(out, record);
  cassie_udp::pack_cassie_user_in(in, record + cassie_udp::kCassieOutPackedBytes);
  const bool ok = std::fwrite(record, 1, sizeof record, file_) == sizeof record;
  if (!ok) failed_ = true;
  return ok;
}

bool AgilityLog::close() {
  if (file_ == nullptr) return !failed_;
  if (std::fflush(file_) != 0) failed_ = true;
  if (std::fclose(file_) != 0) failed_ = true;
  file_ = nullptr;
  return !failed_;
}

}  // namespace host_sim::udp_server
