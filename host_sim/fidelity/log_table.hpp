#pragma once
// A simulation log (log.csv, docs/simulation.md) read back into memory by column name (host-only):
// what the plan-versus-execution analysis reads after a run.
#include <string>
#include <vector>

namespace host_sim {

struct LogTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;  // rows[r][c]; "nan"/"inf" read as such
  // Column index of `name`, or −1.
  int column(const std::string& name) const;
};

// Reads a header row and numeric rows (every row as many fields as the header). False with a
// message naming the file and line on a missing file, a short row or a field that is not a number.
bool read_log_table(const std::string& path, LogTable* out, std::string* error);

}  // namespace host_sim
