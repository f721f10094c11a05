// The firmware's gait library when built with GAIT_LIBRARY=full (Makefile; gaits/gait_library.hpp).
#include "gaits/gait_library.hpp"

namespace gaits {

const GaitLibrary& kGaitLibrary = kGaitLibraryFull;
const GaitLibraryPlans& kGaitLibraryPlans = kGaitLibraryFullPlans;

}  // namespace gaits
