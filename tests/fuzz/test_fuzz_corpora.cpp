// Replays the corpus of every fuzz target (tests/fuzz/corpus/<target>/, grown and minimised by
// tools/fuzz.sh) through the target's function in the normal test suites, so that each input the
// fuzzer found interesting keeps being checked against its properties (a violation traps, which
// fails the test binary). Targets: tests/fuzz/fuzz_*.cpp.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "CppUTest/TestHarness.h"

int fuzz_firmware_input(const uint8_t* data, size_t size);
int fuzz_scenario_parser(const uint8_t* data, size_t size);
int fuzz_sim_server_datagram(const uint8_t* data, size_t size);
int fuzz_command_line(const uint8_t* data, size_t size);

namespace {

// Runs every file of the corpus; returns how many.
int replay(const char* target, int (*fuzz)(const uint8_t*, size_t)) {
  const std::filesystem::path dir = std::filesystem::path("tests/fuzz/corpus") / target;
  CHECK_TEXT(std::filesystem::is_directory(dir), dir.c_str());
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LONGS_EQUAL(0, fuzz(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
    ++files;
  }
  return files;
}

}  // namespace

TEST_GROUP(FuzzCorpora){};

TEST(FuzzCorpora, FirmwareInput) { CHECK(replay("firmware_input", fuzz_firmware_input) >= 3); }
TEST(FuzzCorpora, ScenarioParser) { CHECK(replay("scenario_parser", fuzz_scenario_parser) >= 10); }
TEST(FuzzCorpora, SimServerDatagram) { CHECK(replay("sim_server_datagram", fuzz_sim_server_datagram) >= 3); }
TEST(FuzzCorpora, CommandLine) { CHECK(replay("command_line", fuzz_command_line) >= 5); }
