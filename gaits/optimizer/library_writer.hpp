#pragma once
// Writes solved gaits as the firmware's gait library (gaits/gait_library.hpp): generated C++ with
// one `const GaitLibraryEntry kGaitLibraryEntries[]` (durations and Bézier coefficients only),
// `const GaitLibrary <symbol>` (kGaitLibraryFull or kGaitLibrarySimple), and the full tables
// `<symbol>Plans` (host-only writer).
#include <string>
#include <vector>

#include "gaits/optimizer/gait_problem.hpp"

namespace gaits::opt {

// How one entry of the library was obtained (for the generated file's header comment).
struct LibraryEntryReport {
  double vx_mps = 0, vy_mps = 0;
  std::string route;  // e.g. "cold", "warm from 0.2", "via 0.5 then warm", "max_iter 3000"
  double seconds = 0; // wall time of every solve spent on this entry
};

// `solutions` is the grid row by row (gaits/gait_library.hpp): rows of `num_vx` entries with the
// same strictly increasing vx_mps, rows in strictly increasing vy_mps, the vy grid symmetric about
// 0; all of one model, all optimal; `reports` one per solution in the same order. Returns false
// (and writes nothing) if these do not hold or the file cannot be written. `command` is the command line that produced the file. If
// `shared_symbol` is not empty, entry `shared_index`'s full table is not written here: its plan
// points at that GaitTable (declared in gaits/gait_tables.hpp, written by write_gait_table from
// the same solution), so the data is generated once. `symbol` names the library (gait_library.hpp
// declares both models' libraries and their plans).
bool write_gait_library(const std::vector<GaitSolution>& solutions, const std::vector<LibraryEntryReport>& reports,
                        int num_vx, const std::string& command, const std::string& path, const std::string& symbol,
                        int shared_index = -1, const std::string& shared_symbol = "");

}  // namespace gaits::opt
