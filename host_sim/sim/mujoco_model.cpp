#include "host_sim/sim/mujoco_model.hpp"

namespace host_sim {

int require_id(const mjModel* m, mjtObj type, const char* name, std::string* error) {
  const int id = mj_name2id(m, type, name);
  if (id < 0 && error) *error += std::string("model has no object named '") + name + "'\n";
  return id;
}

}  // namespace host_sim
