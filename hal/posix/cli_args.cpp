#include "hal/posix/cli_args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace cli {

namespace {
bool fail(std::string* error, const std::string& message) {
  if (error != nullptr) *error = message;
  return false;
}
std::string quoted(const char* text) { return std::string("'") + (text != nullptr ? text : "") + "'"; }
}  // namespace

bool parse_int(const std::string& option, const char* text, long long lo, long long hi, long long* value,
               std::string* error) {
  if (text == nullptr || *text == '\0' || std::strchr(" \t\n+", text[0]) != nullptr) {
    return fail(error, option + ": " + quoted(text) + " is not an integer");
  }
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text, &end, 10);
  if (end == text || *end != '\0') return fail(error, option + ": " + quoted(text) + " is not an integer");
  if (errno == ERANGE || v < lo || v > hi) {
    return fail(error, option + ": " + quoted(text) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  *value = v;
  return true;
}

bool parse_int(const std::string& option, const char* text, int lo, int hi, int* value, std::string* error) {
  long long v = 0;
  if (!parse_int(option, text, static_cast<long long>(lo), static_cast<long long>(hi), &v, error)) return false;
  *value = static_cast<int>(v);
  return true;
}

bool parse_uint64(const std::string& option, const char* text, uint64_t hi, uint64_t* value, std::string* error) {
  if (text == nullptr || *text < '0' || *text > '9') {
    return fail(error, option + ": " + quoted(text) + " is not an unsigned integer");
  }
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (*end != '\0') return fail(error, option + ": " + quoted(text) + " is not an unsigned integer");
  if (errno == ERANGE || v > hi) {
    return fail(error, option + ": " + quoted(text) + " is outside 0.." + std::to_string(hi));
  }
  *value = v;
  return true;
}

bool parse_double(const std::string& option, const char* text, double lo, double hi, double* value,
                  std::string* error) {
  if (text == nullptr || *text == '\0' || std::strchr(" \t\n", text[0]) != nullptr) {
    return fail(error, option + ": " + quoted(text) + " is not a number");
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0') return fail(error, option + ": " + quoted(text) + " is not a number");
  if (errno == ERANGE || !std::isfinite(v) || v < lo || v > hi) {
    char range[96];
    std::snprintf(range, sizeof range, "[%g, %g]", lo, hi);
    return fail(error, option + ": " + quoted(text) + " is outside " + range);
  }
  *value = v;
  return true;
}

bool parse_choice(const std::string& option, const char* text, const char* const* choices, int* index,
                  std::string* error) {
  std::string list;
  for (int i = 0; choices[i] != nullptr; ++i) {
    if (text != nullptr && std::strcmp(text, choices[i]) == 0) {
      *index = i;
      return true;
    }
    list += (i > 0 ? ", " : "") + std::string(choices[i]);
  }
  return fail(error, option + ": " + quoted(text) + " is not one of " + list);
}

bool is_help(const char* arg) { return std::strcmp(arg, "-h") == 0 || std::strcmp(arg, "--help") == 0; }

}  // namespace cli
