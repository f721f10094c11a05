// Compiles the generated models during static initialisation, before CppUTest starts counting
// allocations per test: the cached models live for the whole run and are not per-test leaks.
#include "tests/algorithms/cassie/cassie_mujoco_models.hpp"

namespace {
const bool g_models_loaded = cassie_test::model(cassie_test::Model::kSimulation) != nullptr &&
                             cassie_test::model(cassie_test::Model::kFullReduced) != nullptr &&
                             cassie_test::model(cassie_test::Model::kSimpleReduced) != nullptr &&
                             cassie_test::scratch_data(cassie_test::Model::kSimulation) != nullptr &&
                             cassie_test::scratch_data(cassie_test::Model::kFullReduced) != nullptr;
}  // namespace
