#pragma once
// Writes a solved gait as firmware-grade generated C++: one `const GaitTable` (gaits/gait_table.hpp)
// named `symbol`, declared in gaits/gait_tables.hpp.
#include <string>

#include "gaits/optimizer/gait_problem.hpp"

namespace gaits::opt {

bool write_gait_table(const GaitSolution& s, const std::string& symbol, const std::string& path);

}  // namespace gaits::opt
