// The CSV log: header and rows agree, names carry their units, values land in the right columns,
// the documentation lists every column.
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "host_sim/log/sim_log.hpp"
#include "host_sim/scenario/scenario_setup.hpp"

#include "CppUTest/TestHarness.h"

namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  std::string f;
  while (std::getline(in, f, ',')) fields.push_back(f);
  return fields;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

TEST_GROUP(SimLog){};

TEST(SimLog, HeaderNamesAreUniqueAndCarryTheirUnits) {
  const std::vector<host_sim::LogColumn> columns = host_sim::sim_log_columns();
  std::set<std::string> names;
  const struct {
    const char* unit;
    const char* suffix;
  } units[] = {{"m", "_m"}, {"m/s", "_m_s"}, {"rad", "_rad"}, {"rad/s", "_rad_s"}, {"N·m", "_Nm"}, {"N", "_N"},
               {"m/s²", "_m_s2"}, {"s", "_s"}};
  for (const host_sim::LogColumn& c : columns) {
    CHECK_TEXT(names.insert(c.name).second, ("duplicate column " + c.name).c_str());
    CHECK_TEXT(!c.description.empty(), c.name.c_str());
    for (const auto& u : units) {
      if (c.unit == u.unit) CHECK_TEXT(ends_with(c.name, u.suffix), (c.name + " should end in " + u.suffix).c_str());
    }
  }
  LONGS_EQUAL(columns.size(), split(host_sim::sim_log_header().substr(0, host_sim::sim_log_header().size() - 1)).size());
  STRCMP_EQUAL("time_s", columns.front().name.c_str());
  const char* required[] = {"pelvis_p_WB_z_m", "pelvis_q_WB_w", "pelvis_v_WB_W_x_m_s", "pelvis_w_WB_B_z_rad_s",
                            "drive_left_knee_q_rad", "drive_right_foot_tau_Nm", "joint_left_shin_q_rad",
                            "imu_w_WI_I_x_rad_s", "imu_a_I_z_m_s2", "fw_mode", "cmd_left_hip_roll_Nm",
                            "cmd_right_foot_Nm", "grf_left_z_N", "grf_right_x_N", "contact_left", "contact_right",
                            "frame_delivered", "fault_bits"};
  for (const char* r : required) CHECK_TEXT(names.count(r) == 1, r);
}

TEST(SimLog, RowValuesLandInTheirNamedColumns) {
  host_sim::LogSample s;
  s.time_s = 1.25;
  s.tick = 2499;
  s.truth.p_WB_m[2] = 0.987654321;
  s.out.right_leg.knee_drive.torque = -12.5;
  s.out.pelvis.vector_nav.angular_velocity[0] = std::numeric_limits<double>::quiet_NaN();
  s.firmware_present = true;
  s.mode = 3;
  s.command_Nm[7] = 42.0;
  s.grf_W_N[1][2] = 310.5;
  s.contact[1] = true;
  s.frame_delivered = false;
  const std::vector<std::string> names = split(host_sim::sim_log_header().substr(0, host_sim::sim_log_header().size() - 1));
  std::string row = host_sim::format_sim_log_row(s);
  CHECK(row.back() == '\n');
  row.pop_back();
  const std::vector<std::string> values = split(row);
  LONGS_EQUAL(names.size(), values.size());
  auto value = [&](const char* name) {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return values[i];
    }
    FAIL(name);
    return std::string();
  };
  STRCMP_EQUAL("1.25", value("time_s").c_str());
  STRCMP_EQUAL("2499", value("tick").c_str());
  STRCMP_EQUAL("0.987654321", value("pelvis_p_WB_z_m").c_str());
  STRCMP_EQUAL("-12.5", value("drive_right_knee_tau_Nm").c_str());
  STRCMP_EQUAL("nan", value("imu_w_WI_I_x_rad_s").c_str());
  STRCMP_EQUAL("3", value("fw_mode").c_str());
  STRCMP_EQUAL("42", value("cmd_right_hip_pitch_Nm").c_str());
  STRCMP_EQUAL("310.5", value("grf_right_z_N").c_str());
  STRCMP_EQUAL("1", value("contact_right").c_str());
  STRCMP_EQUAL("0", value("contact_left").c_str());
  STRCMP_EQUAL("0", value("frame_delivered").c_str());
  // Without firmware: mode −1 and no firmware attitude.
  s.firmware_present = false;
  row = host_sim::format_sim_log_row(s);
  CHECK(row.find(",-1,nan,nan,") != std::string::npos);
}

TEST(SimLog, TruthAndContactComeFromTheSimulator) {
  host_sim::Scenario scenario;
  scenario.hold_pelvis = true;
  std::string error;
  auto sim = host_sim::create_scenario_sim(scenario, &error);
  CHECK_TEXT(sim != nullptr, error.c_str());
  cassie_udp::CassieOut out;
  const cassie_udp::CassieUserIn zero{};
  for (int i = 0; i < 400; ++i) sim->step(zero, out);
  host_sim::LogSample s;
  host_sim::fill_log_truth(*sim, &s);
  DOUBLES_EQUAL(sim->time_s(), s.time_s, 0.0);
  DOUBLES_EQUAL(sim->pelvis_truth().p_WB_m[2], s.truth.p_WB_m[2], 0.0);
  double grf[2][3];
  sim->foot_contact_forces(grf);
  for (int f = 0; f < 2; ++f) {
    DOUBLES_EQUAL(grf[f][2], s.grf_W_N[f][2], 0.0);
    CHECK_EQUAL(std::sqrt(grf[f][0] * grf[f][0] + grf[f][1] * grf[f][1] + grf[f][2] * grf[f][2]) > 1.0, s.contact[f]);
  }
  // Lift the held pelvis 0.3 m: no foot touches the ground any more.
  sim->data()->qpos[2] += 0.3;
  mj_forward(sim->model(), sim->data());
  host_sim::fill_log_truth(*sim, &s);
  CHECK_FALSE(s.contact[0] || s.contact[1]);
}

TEST(SimLog, DocumentationListsEveryColumn) {
  std::ifstream doc("docs/simulation.md");
  CHECK_TEXT(static_cast<bool>(doc), "docs/simulation.md must exist");
  std::stringstream text;
  text << doc.rdbuf();
  const std::string md = text.str();
  for (const host_sim::LogColumn& c : host_sim::sim_log_columns()) {
    // Columns are documented by name, or per drive/joint/axis group with a pattern like
    // `drive_<name>_q_rad` and the list of names.
    std::string key = c.name;
    const char* groups[] = {"drive_", "joint_", "cmd_"};
    bool grouped = false;
    for (const char* g : groups) grouped = grouped || key.rfind(g, 0) == 0;
    if (grouped) continue;
    CHECK_TEXT(md.find("`" + key + "`") != std::string::npos, ("docs/simulation.md lacks `" + key + "`").c_str());
  }
  const char* group_patterns[] = {"`drive_<drive>_q_rad`", "`drive_<drive>_dq_rad_s`", "`drive_<drive>_tau_Nm`",
                                  "`joint_<joint>_q_rad`", "`joint_<joint>_dq_rad_s`", "`cmd_<drive>_Nm`"};
  for (const char* p : group_patterns) CHECK_TEXT(md.find(p) != std::string::npos, p);
}

// issue 21 item 6: a full disk is an error, not a silently truncated log (/dev/full fails every
// write with ENOSPC).
TEST(SimLog, AFullDiskMakesCloseFail) {
  host_sim::SimLogWriter log;
  std::string error;
  CHECK(log.open("/dev/full", &error));
  host_sim::LogSample sample;
  for (int i = 0; i < 100; ++i) log.write(sample);
  CHECK_FALSE(log.close());
}
