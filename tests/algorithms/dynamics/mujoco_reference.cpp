// Out-of-line part of the MuJoCo test reference (see mujoco_reference.hpp).
#include "tests/algorithms/dynamics/mujoco_reference.hpp"

#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include "CppUTest/TestHarness.h"
#include "CppUTest/MemoryLeakWarningPlugin.h"

namespace dynamics_test {

MujocoReference::MujocoReference(const std::string& xml) {
  char path[] = "/tmp/dynamics_test_XXXXXX.xml";
  const int fd = mkstemps(path, 4);
  if (fd < 0) {
    error_ = "cannot create a temporary file";
    return;
  }
  const ssize_t written = write(fd, xml.data(), xml.size());
  close(fd);
  if (written != static_cast<ssize_t>(xml.size())) {
    std::remove(path);
    error_ = "cannot write the temporary model file";
    return;
  }
  char error[1000] = "";
  MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
  model_ = mj_loadXML(path, nullptr, error, sizeof error);
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
  std::remove(path);
  if (model_ == nullptr) {
    error_ = error;
    return;
  }
  data_ = mj_makeData(model_);
}

}  // namespace dynamics_test
