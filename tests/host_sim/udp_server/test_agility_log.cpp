// The sim server's binary log (host_sim/udp_server/agility_log.hpp): records of the documented
// size, and a full disk reported (issue 21 item 6: /dev/full fails every write with ENOSPC).
#include <cstdio>
#include <string>

#include "host_sim/udp_server/agility_log.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(AgilityLog){};

TEST(AgilityLog, WritesWholeRecords) {
  const std::string path = "build/test_agility_log.bin";
  host_sim::udp_server::AgilityLog log;
  std::string error;
  CHECK_TEXT(log.open(path, error), error.c_str());
  const cassie_udp::CassieOut out{};
  const cassie_udp::CassieUserIn in{};
  for (int i = 0; i < 3; ++i) CHECK(log.write(out, in));
  CHECK(log.close());
  std::FILE* f = std::fopen(path.c_str(), "rb");
  CHECK(f != nullptr);
  std::fseek(f, 0, SEEK_END);
  LONGS_EQUAL(3 * host_sim::udp_server::kAgilityLogRecordBytes, std::ftell(f));
  std::fclose(f);
  std::remove(path.c_str());
}

TEST(AgilityLog, AFullDiskMakesCloseFail) {
  host_sim::udp_server::AgilityLog log;
  std::string error;
  CHECK(log.open("/dev/full", error));
  const cassie_udp::CassieOut out{};
  const cassie_udp::CassieUserIn in{};
  for (int i = 0; i < 100; ++i) log.write(out, in);
  CHECK_FALSE(log.close());
}
