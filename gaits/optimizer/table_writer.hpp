#pragma once
// Writes a solved gait as firmware-grade generated C++ (constexpr arrays; gaits/gait_table.hpp).
#include <string>

#include "gaits/optimizer/gait_problem.hpp"

namespace gaits::opt {

bool write_gait_table(const GaitSolution& s, const std::string& path);

}  // namespace gaits::opt
