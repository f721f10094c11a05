#include "gaits/optimizer/table_writer.hpp"

namespace gaits::opt {
bool write_gait_table(const GaitSolution&, const std::string&) { return false; }
}  // namespace gaits::opt
