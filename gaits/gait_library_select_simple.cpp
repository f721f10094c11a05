// The firmware's gait library when built with GAIT_LIBRARY=simple (Makefile; gaits/gait_library.hpp).
#include "gaits/gait_library.hpp"

namespace gaits {

const GaitLibrary& kGaitLibrary = kGaitLibrarySimple;
const GaitLibraryPlans& kGaitLibraryPlans = kGaitLibrarySimplePlans;

}  // namespace gaits
