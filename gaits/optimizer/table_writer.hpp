#pragma once
// Writes a solved gait as firmware-grade generated C++: one `const GaitTable` (gaits/gait_table.hpp)
// named `symbol`, declared in gaits/gait_tables.hpp.
#include <cstdio>
#include <string>

#include "gaits/optimizer/gait_problem.hpp"

namespace gaits::opt {

// `generator` names the program in the file's first line.
bool write_gait_table(const GaitSolution& s, const std::string& symbol, const std::string& path,
                      const std::string& generator = "build/host/gait-opt");

// The brace initializer of one GaitTable (no trailing ';'), `name` its name field; shared with the
// library writer. False if the solution does not fit the table's fixed sizes.
bool write_gait_table_initializer(std::FILE* f, const GaitSolution& s, const std::string& name);

}  // namespace gaits::opt
