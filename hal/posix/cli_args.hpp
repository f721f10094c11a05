#pragma once
// Strict command-line values for every host program (host_sim/apps, gaits/optimizer/apps, the UDP
// firmware and the sim server): a number is accepted only if the whole text is one number of the
// right kind inside the stated range, so "12x", "", "1e999", "-1" for a count or a value that does
// not fit the destination are errors, never a silent 0 or a wrapped value (atoi/atof). Host-only,
// header-only (every host program and test can use it without another library to link).
//
// Each parser returns false and writes a one-line reason to `error` ("--fps: 'abc' is not a
// number"); programs print it with their usage and exit 2 (the project's convention for bad
// arguments).
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace cli {

// A decimal integer in [lo, hi] (no sign for lo >= 0, no spaces, no trailing text).
inline bool parse_int(const std::string& option, const char* text, long long lo, long long hi, long long* value,
               std::string* error);
// Same, into an int (the range must fit an int).
inline bool parse_int(const std::string& option, const char* text, int lo, int hi, int* value, std::string* error);
// A decimal unsigned integer in [0, hi].
inline bool parse_uint64(const std::string& option, const char* text, uint64_t hi, uint64_t* value, std::string* error);
// A finite floating-point number in [lo, hi].
inline bool parse_double(const std::string& option, const char* text, double lo, double hi, double* value,
                  std::string* error);
// One of `choices` (a nullptr-terminated list); `index` is its position.
inline bool parse_choice(const std::string& option, const char* text, const char* const* choices, int* index,
                  std::string* error);

// True for "-h" and "--help".
inline bool is_help(const char* arg);

// A cursor over argv for option loops: each take_* consumes the current option's value(s), and
// the first error stops the loop (next() returns false, ok() false, error() says why).
//
//   cli::Args args(argc, argv);
//   while (args.next()) {
//     if (args.is("--vx")) args.take_double(-2.0, 2.0, &vx);
//     else if (args.is("--quiet")) quiet = true;
//     else args.unknown();
//   }
//   if (!args.ok()) { print args.error() and the usage; return 2; }
class Args {
 public:
  Args(int argc, char** argv) : argc_(argc), argv_(argv) {}
  bool next();
  const char* word() const { return argv_[i_]; }
  bool is(const char* name) const;
  bool is_help() const { return cli::is_help(word()); }
  bool take(const char** value);
  bool take(std::string* value);
  bool take_double(double lo, double hi, double* value);
  bool take_int(int lo, int hi, int* value);
  bool take_choice(const char* const* choices, int* index);
  void unknown();  // the current word is not an option of this program
  void fail(const std::string& message);
  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  const char* value_word();  // the next word, or nullptr (with the error set)
  int argc_;
  char** argv_;
  int i_ = 0;
  std::string option_;
  std::string error_;
};

// ---- implementation ----


namespace detail {
inline bool fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}
inline std::string quoted(const char* text) { return std::string("'") + (text != nullptr ? text : "") + "'"; }
}  // namespace detail

inline bool parse_int(const std::string& option, const char* text, long long lo, long long hi, long long* value,
               std::string* error) {
  if (text == nullptr || *text == '\0' || std::strchr(" \t\n+", text[0]) != nullptr) {
    return detail::fail(error, option + ": " + detail::quoted(text) + " is not an integer");
  }
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text, &end, 10);
  if (end == text || *end != '\0') return detail::fail(error, option + ": " + detail::quoted(text) + " is not an integer");
  if (errno == ERANGE || v < lo || v > hi) {
    return detail::fail(error, option + ": " + detail::quoted(text) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  *value = v;
  return true;
}

inline bool parse_int(const std::string& option, const char* text, int lo, int hi, int* value, std::string* error) {
  long long v = 0;
  if (!parse_int(option, text, static_cast<long long>(lo), static_cast<long long>(hi), &v, error)) return false;
  *value = static_cast<int>(v);
  return true;
}

inline bool parse_uint64(const std::string& option, const char* text, uint64_t hi, uint64_t* value, std::string* error) {
  if (text == nullptr || *text < '0' || *text > '9') {
    return detail::fail(error, option + ": " + detail::quoted(text) + " is not an unsigned integer");
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (*end != '\0') return detail::fail(error, option + ": " + detail::quoted(text) + " is not an unsigned integer");
  if (errno == ERANGE || v > hi) {
    return detail::fail(error, option + ": " + detail::quoted(text) + " is outside 0.." + std::to_string(hi));
  }
  *value = v;
  return true;
}

inline bool parse_double(const std::string& option, const char* text, double lo, double hi, double* value,
                  std::string* error) {
  if (text == nullptr || *text == '\0' || std::strchr(" \t\n", text[0]) != nullptr) {
    return detail::fail(error, option + ": " + detail::quoted(text) + " is not a number");
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') return detail::fail(error, option + ": " + detail::quoted(text) + " is not a number");
  if (errno == ERANGE || !std::isfinite(v) || v < lo || v > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
    return detail::fail(error, option + ": " + detail::quoted(text) + " is outside " + range);
  }
  *value = v;
  return true;
}

inline bool parse_choice(const std::string& option, const char* text, const char* const* choices, int* index,
                  std::string* error) {
  std::string list;
  for (int i = 0; choices[i] != nullptr; ++i) {
    if (text != nullptr && std::strcmp(text, choices[i]) == 0) {
      *index = i;
      return true;
    }
    list += (i > 0 ? ", " : "") + std::string(choices[i]);
  }
  return detail::fail(error, option + ": " + detail::quoted(text) + " is not one of " + list);
}

inline bool is_help(const char* arg) { return std::strcmp(arg, "-h") == 0 || std::strcmp(arg, "--help") == 0; }

inline bool Args::next() {
  if (!ok() || i_ + 1 >= argc_) return false;
  option_ = argv_[++i_];
  return true;
}

inline bool Args::is(const char* name) const { return std::strcmp(word(), name) == 0; }

inline const char* Args::value_word() {
  if (!ok()) return nullptr;
  if (i_ + 1 >= argc_) {
    fail(option_ + " needs a value");
    return nullptr;
  }
  return argv_[++i_];
}

inline bool Args::take(const char** value) {
  const char* v = value_word();
  if (v == nullptr) return false;
  *value = v;
  return true;
}

inline bool Args::take(std::string* value) {
  const char* v = value_word();
  if (v == nullptr) return false;
  *value = v;
  return true;
}

inline bool Args::take_double(double lo, double hi, double* value) {
  const char* v = value_word();
  return v != nullptr && parse_double(option_, v, lo, hi, value, &error_);
}

inline bool Args::take_int(int lo, int hi, int* value) {
  const char* v = value_word();
  return v != nullptr && parse_int(option_, v, lo, hi, value, &error_);
}

inline bool Args::take_choice(const char* const* choices, int* index) {
  const char* v = value_word();
  return v != nullptr && parse_choice(option_, v, choices, index, &error_);
}

inline void Args::unknown() { fail("unknown option '" + std::string(word()) + "'"); }

inline void Args::fail(const std::string& message) {
  if (ok()) error_ = message.empty() ? "bad arguments" : message;
}

}  // namespace cli
