#pragma once
// Agility's DiagnosticCodes (cassie_out_t.h): the only values cassie_out_t.messages[] may hold.
// unpack_cassie_out_t replaces any other value by 0 (facts §1, checked exhaustively for −5…2000
// against Agility's library: exactly these 40 non-zero codes survive), and so does our unpack.
#include <cstdint>

namespace cassie_udp {

constexpr int kNumDiagnosticCodes = 41;  // 0 ("no message") and the 40 non-zero codes

// Facts §1, in increasing order.
constexpr int16_t kDiagnosticCodes[kNumDiagnosticCodes] = {
    0,   5,   6,   7,   8,   10,  11,  200, 205, 210, 215, 220, 221, 225,
    230, 231, 235, 236, 240, 241, 242, 245, 246, 400, 410, 411, 590, 600,
    605, 610, 615, 620, 625, 630, 635, 640, 645, 700, 701, 703, 704,
};

// True iff `code` is one of kDiagnosticCodes.
constexpr bool is_diagnostic_code(int16_t code) {
  for (int i = 0; i < kNumDiagnosticCodes; ++i) {
    if (kDiagnosticCodes[i] == code) return true;
  }
  return false;
}

// The value Agility's unpack stores for a received code: the code itself if it is known, else 0.
constexpr int16_t sanitise_diagnostic_code(int16_t code) {
  return is_diagnostic_code(code) ? code : static_cast<int16_t>(0);
}

}  // namespace cassie_udp
