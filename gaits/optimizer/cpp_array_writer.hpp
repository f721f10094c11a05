#pragma once
// Writes doubles as a C++ brace initialiser for the generated gait sources (table_writer.cpp,
// library_writer.cpp). 17 significant digits: the baked numbers are the solver's doubles bit for
// bit, so the firmware and the checker see exactly what IPOPT returned.
#include <cstdio>

namespace gaits::opt {

inline void write_cpp_array(std::FILE* f, const double* v, int n) {
  std::fputc('{', f);
  for (int i = 0; i < n; ++i) std::fprintf(f, "%s%.17g", i == 0 ? "" : ", ", v[i]);
  std::fputc('}', f);
}

}  // namespace gaits::opt
