// Negative test of tools/check_no_heap.sh: an image that uses a dynamic Eigen type must be
// rejected. Under EIGEN_NO_MALLOC the allocation would also assert at run time; the build-time
// check catches it before the image can exist.
#include <Eigen/Core>

namespace {
volatile double g_sink = 0.0;
}

int firmware_main() {
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(4, 4);
  g_sink = m.sum();
  return 0;
}
