#pragma once
// Owning handles for MuJoCo models and data, and name lookups that report what is missing.
// (Loading MJCF text is host_sim/model/cassie_mjcf.hpp's load_mjcf_string.)
#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace host_sim {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData, MjDataDeleter>;

// Id of a named object, or -1 (with a message in *error if given) if the model has none.
int require_id(const mjModel* m, mjtObj type, const char* name, std::string* error);

}  // namespace host_sim
