#pragma once
// Strict command-line values for every host program (host_sim/apps, gaits/optimizer/apps, the UDP
// firmware and the sim server): a number is accepted only if the whole text is one number of the
// right kind inside the stated range, so "12x", "", "1e999", "-1" for a count or a value that does
// not fit the destination are errors, never a silent 0 or a wrapped value (atoi/atof). Host-only.
//
// Each parser returns false and writes a one-line reason to `error` ("--fps: 'abc' is not a
// number"); programs print it with their usage and exit 2 (the project's convention for bad
// arguments).
#include <cstdint>
#include <string>

namespace cli {

// A decimal integer in [lo, hi] (no sign for lo >= 0, no spaces, no trailing text).
bool parse_int(const std::string& option, const char* text, long long lo, long long hi, long long* value,
               std::string* error);
// Same, into an int (the range must fit an int).
bool parse_int(const std::string& option, const char* text, int lo, int hi, int* value, std::string* error);
// A decimal unsigned integer in [0, hi].
bool parse_uint64(const std::string& option, const char* text, uint64_t hi, uint64_t* value, std::string* error);
// A finite floating-point number in [lo, hi].
bool parse_double(const std::string& option, const char* text, double lo, double hi, double* value,
                  std::string* error);
// One of `choices` (a nullptr-terminated list); `index` is its position.
bool parse_choice(const std::string& option, const char* text, const char* const* choices, int* index,
                  std::string* error);

// True for "-h" and "--help".
bool is_help(const char* arg);

}  // namespace cli
