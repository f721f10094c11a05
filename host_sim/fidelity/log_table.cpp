#include "host_sim/fidelity/log_table.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>

namespace host_sim {

int LogTable::column(const std::string& name) const {
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

bool read_log_table(const std::string& path, LogTable* out, std::string* error) {
  *out = LogTable{};
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  std::string line;
  if (!std::getline(in, line) || line.empty()) {
    *error = path + ": no header row";
    return false;
  }
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    out->names.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  int line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    std::vector<double> row;
    row.reserve(out->names.size());
    const char* p = line.c_str();
    for (;;) {
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(p, &end);
      if (end == p || (*end != ',' && *end != '\0')) {
        *error = path + ":" + std::to_string(line_number) + ": field " + std::to_string(row.size() + 1) +
                 " is not a number";
        return false;
      }
      row.push_back(v);
      if (*end == '\0') break;
      p = end + 1;
    }
    if (row.size() != out->names.size()) {
      *error = path + ":" + std::to_string(line_number) + ": " + std::to_string(row.size()) + " fields, the header has " +
               std::to_string(out->names.size());
      return false;
    }
    out->rows.push_back(std::move(row));
  }
  return true;
}

}  // namespace host_sim
