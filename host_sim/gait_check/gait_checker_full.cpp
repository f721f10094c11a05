// The checker's full-model instantiation (see gait_checker_impl.hpp for why it is a file of its own).
#include "host_sim/gait_check/gait_checker_impl.hpp"

namespace host_sim {

GaitCheckReport check_full_model_gait(const gaits::GaitTable& table, const GaitCheckConfig& config,
                                      const gaits::GaitTable* next) {
  return check_gait_of_model<CassieModelKind::kFull>(table, config, next);
}

}  // namespace host_sim
