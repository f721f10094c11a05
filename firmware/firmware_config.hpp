#pragma once
// The firmware's configuration: every component's Config, assembled once from the Cassie
// parameter table (algorithms/cassie/cassie_parameters.hpp) so no number is restated here.
#include "firmware/command_gate.hpp"
#include "firmware/scheduler.hpp"
#include "firmware/sensor_validation.hpp"
#include "firmware/supervisor.hpp"

namespace fw {

struct FirmwareConfig {
  SchedulerConfig scheduler;
  SupervisorConfig supervisor;
  SensorValidationConfig validation;
  CommandGateConfig gate;
  uint32_t stale_limit_ticks;  // consecutive ticks without a valid frame before kSensorStale
  double estop_threshold;      // radio SA channel below this (or NaN) = e-stop engaged
};

const FirmwareConfig& firmware_config();

}  // namespace fw
