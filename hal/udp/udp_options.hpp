#pragma once
// Command line of cassie-fw-udp (the firmware on the Agility UDP link), see usage_text().
#include "hal/udp/udp_backend.hpp"

namespace hal::udp {

enum class ParseResult : unsigned char {
  kRun,    // options parsed, run the firmware
  kHelp,   // --help was given: print usage, exit 0
  kError,  // bad option or value: message written, exit 2
};

// Parses argv into `options` (which holds the defaults on entry). On kError `error` says why.
ParseResult parse_options(int argc, char** argv, Options& options, char* error, unsigned error_size);

const char* usage_text();

}  // namespace hal::udp
