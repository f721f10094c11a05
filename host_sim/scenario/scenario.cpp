#include "host_sim/scenario/scenario.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace host_sim {

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// One statement being parsed: its tokens and where it came from, for error messages.
class Statement {
 public:
  Statement(const std::string& source, int line, std::vector<std::string> tokens, std::string* error)
      : source_(source), line_(line), tokens_(std::move(tokens)), error_(error) {}

  const std::string& key() const { return tokens_[0]; }
  size_t arguments() const { return tokens_.size() - 1; }
  const std::string& argument(size_t i) const { return tokens_[i + 1]; }

  bool fail(const std::string& message) {
    *error_ = source_ + ":" + std::to_string(line_) + ": " + message;
    return false;
  }

  // Argument counts: exactly `n`, or between `lo` and `hi`.
  bool expect(size_t n, const char* usage) { return expect_between(n, n, usage); }
  bool expect_between(size_t lo, size_t hi, const char* usage) {
    if (arguments() < lo || arguments() > hi) return fail("'" + key() + "' expects: " + usage);
    return true;
  }

  bool number(size_t i, double* value) {
    const std::string& text = argument(i);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      return fail("'" + key() + "': '" + text + "' is not a finite number");
    }
    *value = v;
    return true;
  }
  bool number_at_least(size_t i, double min, double* value, const char* what) {
    if (!number(i, value)) return false;
    if (*value < min) return fail("'" + key() + "': " + what + " must be >= " + format(min) + ", got " + argument(i));
    return true;
  }
  bool number_positive(size_t i, double* value, const char* what) {
    if (!number(i, value)) return false;
    if (!(*value > 0.0)) return fail("'" + key() + "': " + what + " must be > 0, got " + argument(i));
    return true;
  }
  bool unsigned_integer(size_t i, uint64_t* value) {
    const std::string& text = argument(i);
    errno = 0;
    char* end = nullptr;
    if (text.empty() || text[0] == '-') return fail("'" + key() + "': '" + text + "' is not an unsigned integer");
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (end == text.c_str() || *end != '\0' || errno == ERANGE) {
      return fail("'" + key() + "': '" + text + "' is not an unsigned integer");
    }
    *value = v;
    return true;
  }
  bool integer_in(size_t i, int lo, int hi, int* value) {
    uint64_t v = 0;
    if (!unsigned_integer(i, &v)) return false;
    if (v < static_cast<uint64_t>(lo) || v > static_cast<uint64_t>(hi)) {
      return fail("'" + key() + "': " + argument(i) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    *value = static_cast<int>(v);
    return true;
  }
  bool on_off(size_t i, bool* value) {
    if (argument(i) == "on") {
      *value = true;
    } else if (argument(i) == "off") {
      *value = false;
    } else {
      return fail("'" + key() + "' expects on or off, got '" + argument(i) + "'");
    }
    return true;
  }
  // A time window T DURATION at arguments i, i+1.
  bool window(size_t i, double* start_s, double* duration_s) {
    return number_at_least(i, 0.0, start_s, "the time") && number_positive(i + 1, duration_s, "the duration");
  }

 private:
  static std::string format(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
  const std::string& source_;
  int line_;
  std::vector<std::string> tokens_;
  std::string* error_;
};

struct FieldName {
  const char* name;
  SensorField field;
  int components;
};
constexpr FieldName kFields[] = {
    {"gyro", SensorField::kGyro, 3},
    {"accel", SensorField::kAccel, 3},
    {"orientation", SensorField::kOrientation, 4},
    {"drive_position", SensorField::kDrivePosition, 10},
    {"drive_velocity", SensorField::kDriveVelocity, 10},
    {"drive_torque", SensorField::kDriveTorque, 10},
    {"joint_position", SensorField::kJointPosition, 6},
    {"joint_velocity", SensorField::kJointVelocity, 6},
};

bool parse_terrain(Statement& s, Terrain& terrain) {
  if (s.arguments() < 1) return s.fail("'terrain' expects: flat | slope DEG | rough AMPLITUDE_M [SEED] | step HEIGHT_M X_M");
  const std::string& kind = s.argument(0);
  if (kind == "flat") {
    if (!s.expect(1, "flat")) return false;
    terrain.kind = TerrainKind::kFlat;
  } else if (kind == "slope") {
    double deg = 0.0;
    if (!s.expect(2, "slope DEG") || !s.number(1, &deg)) return false;
    if (std::fabs(deg) >= 45.0) return s.fail("'terrain slope': |angle| must be < 45 degrees, got " + s.argument(1));
    terrain.kind = TerrainKind::kSlope;
    terrain.slope_rad = deg * kDegToRad;
  } else if (kind == "rough") {
    if (!s.expect_between(2, 3, "rough AMPLITUDE_M [SEED]") || !s.number_positive(1, &terrain.rough_amplitude_m, "the amplitude")) {
      return false;
    }
    if (terrain.rough_amplitude_m > 0.2) return s.fail("'terrain rough': amplitude must be <= 0.2 m, got " + s.argument(1));
    terrain.rough_seed = 0;
    if (s.arguments() == 3 && !s.unsigned_integer(2, &terrain.rough_seed)) return false;
    terrain.kind = TerrainKind::kRough;
  } else if (kind == "step") {
    if (!s.expect(3, "step HEIGHT_M X_M") || !s.number_positive(1, &terrain.step_height_m, "the height") ||
        !s.number(2, &terrain.step_x_m)) {
      return false;
    }
    if (std::fabs(terrain.step_x_m) > 100.0) return s.fail("'terrain step': |x| must be <= 100 m, got " + s.argument(2));
    if (terrain.step_height_m > 0.5) return s.fail("'terrain step': height must be <= 0.5 m, got " + s.argument(1));
    terrain.kind = TerrainKind::kStep;
  } else {
    return s.fail("unknown terrain '" + kind + "' (flat, slope, rough, step)");
  }
  return true;
}

bool parse_fault(Statement& s, Scenario& scenario) {
  if (s.arguments() < 1) return s.fail("'fault' expects a kind: nan imu_invalid encoder_jump frozen lost");
  SensorFault f;
  const std::string& kind = s.argument(0);
  if (kind == "nan") {
    if (!s.expect(5, "nan T DURATION FIELD INDEX") || !s.window(1, &f.start_s, &f.duration_s)) return false;
    f.kind = FaultKind::kNan;
    const FieldName* found = nullptr;
    for (const FieldName& n : kFields) {
      if (s.argument(3) == n.name) found = &n;
    }
    if (found == nullptr) {
      return s.fail("unknown sensor field '" + s.argument(3) +
                    "' (gyro accel orientation drive_position drive_velocity drive_torque joint_position joint_velocity)");
    }
    f.field = found->field;
    if (!s.integer_in(4, 0, found->components - 1, &f.index)) return false;
  } else if (kind == "imu_invalid" || kind == "frozen" || kind == "lost") {
    if (!s.expect(3, (kind + " T DURATION").c_str()) || !s.window(1, &f.start_s, &f.duration_s)) return false;
    f.kind = kind == "imu_invalid" ? FaultKind::kImuInvalid : kind == "frozen" ? FaultKind::kFrozen : FaultKind::kLost;
  } else if (kind == "encoder_jump") {
    if (!s.expect(6, "encoder_jump T DURATION drive|joint INDEX OFFSET_RAD") || !s.window(1, &f.start_s, &f.duration_s)) {
      return false;
    }
    f.kind = FaultKind::kEncoderJump;
    if (s.argument(3) == "drive") {
      f.field = SensorField::kDrivePosition;
      if (!s.integer_in(4, 0, 9, &f.index)) return false;
    } else if (s.argument(3) == "joint") {
      f.field = SensorField::kJointPosition;
      if (!s.integer_in(4, 0, 5, &f.index)) return false;
    } else {
      return s.fail("'fault encoder_jump' expects drive or joint, got '" + s.argument(3) + "'");
    }
    if (!s.number(5, &f.offset_rad)) return false;
    if (std::fabs(f.offset_rad) > 10.0) return s.fail("'fault encoder_jump': |offset| must be <= 10 rad, got " + s.argument(5));
  } else {
    return s.fail("unknown fault kind '" + kind + "' (nan imu_invalid encoder_jump frozen lost)");
  }
  scenario.faults.push_back(f);
  return true;
}

bool parse_mismatch(Statement& s, ModelMismatch& mismatch) {
  if (!s.expect(2, "mass|spring|friction SCALE")) return false;
  double* target = nullptr;
  if (s.argument(0) == "mass") {
    target = &mismatch.mass_scale;
  } else if (s.argument(0) == "spring") {
    target = &mismatch.spring_scale;
  } else if (s.argument(0) == "friction") {
    target = &mismatch.friction_scale;
  } else {
    return s.fail("unknown mismatch '" + s.argument(0) + "' (mass, spring, friction)");
  }
  if (!s.number_positive(1, target, "the scale")) return false;
  // A plausible robot, not an arbitrary model: mass within ±50 % (payload, missing parts), spring
  // stiffness ×0.25..4 (a different leaf spring), friction ×0.1..10. Outside this MuJoCo's
  // integrator is not stable at 0.5 ms (mass 0.005 makes it reset every step).
  const double lo = target == &mismatch.mass_scale ? 0.5 : target == &mismatch.spring_scale ? 0.25 : 0.1;
  const double hi = target == &mismatch.mass_scale ? 2.0 : target == &mismatch.spring_scale ? 4.0 : 10.0;
  if (*target < lo || *target > hi) {
    return s.fail("'mismatch " + s.argument(0) + "': scale must be in [" + format_number(lo) + ", " + format_number(hi) +
                  "], got " + s.argument(1));
  }
  return true;
}

// Simulator-mismatch keys (docs/simulation.md, "Simulator mismatch"). Ranges are physical: scales
// that keep the quantity non-negative and within a few times the model's, MuJoCo's own stability
// limit for constraint time constants (≥ 2 timesteps = 1 ms), delays the delay lines can hold.
constexpr const char* kSimMismatchKeys[] = {"hold_mode",          "hold_release",   "joint_damping_scale",
                                            "armature_scale",     "achilles_stiffness_scale",
                                            "contact_solref",     "contact_solimp", "contact_cone",
                                            "contact_solver",     "actuation_delay_ms", "sensor_delay_steps"};

bool is_sim_mismatch_key(const std::string& key) {
  for (const char* k : kSimMismatchKeys) {
    if (key == k) return true;
  }
  return false;
}

bool number_in(Statement& s, size_t i, double lo, double hi, double* value, const char* what) {
  if (!s.number(i, value)) return false;
  if (*value < lo || *value > hi) {
    std::ostringstream range;
    range << lo << ".." << hi;
    return s.fail("'" + s.key() + "': " + what + " must be in " + range.str() + ", got " + s.argument(i));
  }
  return true;
}

bool parse_sim_mismatch(Statement& s, Scenario& sc) {
  const std::string& key = s.key();
  ModelMismatch& m = sc.mismatch;
  if (key == "hold_mode") {
    if (!s.expect(1, "spring|slide")) return false;
    if (s.argument(0) != "spring" && s.argument(0) != "slide") {
      return s.fail("'hold_mode' expects spring or slide, got '" + s.argument(0) + "'");
    }
    sc.hold_slide = s.argument(0) == "slide";
  } else if (key == "hold_release") {
    if (!s.expect(1, "T") || !s.number_at_least(0, 0.0, &sc.hold_release_s, "the time")) return false;
  } else if (key == "joint_damping_scale") {
    if (!s.expect(1, "SCALE") || !number_in(s, 0, 0.0, 5.0, &m.damping_scale, "the scale")) return false;
  } else if (key == "armature_scale") {
    if (!s.expect(1, "SCALE") || !number_in(s, 0, 0.0, 5.0, &m.armature_scale, "the scale")) return false;
  } else if (key == "achilles_stiffness_scale") {
    // timeconst 5 ms / √scale must stay >= 1 ms (scale <= 25) and <= 25 ms (a loop, not a rubber band).
    if (!s.expect(1, "SCALE") || !number_in(s, 0, 0.04, 25.0, &m.achilles_stiffness_scale, "the scale")) return false;
  } else if (key == "contact_solref") {
    if (!s.expect(2, "TIMECONST DAMPRATIO") ||
        !number_in(s, 0, 0.001, 0.1, &m.contact_solref[0], "the time constant (s)") ||
        !number_in(s, 1, 0.05, 10.0, &m.contact_solref[1], "the damping ratio")) {
      return false;
    }
  } else if (key == "contact_solimp") {
    if (!s.expect_between(3, 5, "DMIN DMAX WIDTH [MID POWER]")) return false;
    double v[5] = {0.0, 0.0, 0.0, 0.5, 2.0};  // MuJoCo's defaults of mid and power
    if (!number_in(s, 0, 0.0001, 0.9999, &v[0], "dmin") || !number_in(s, 1, 0.0001, 0.9999, &v[1], "dmax") ||
        !number_in(s, 2, 1e-5, 0.1, &v[2], "the width (m)")) {
      return false;
    }
    if (s.arguments() >= 4 && !number_in(s, 3, 0.0001, 0.9999, &v[3], "mid")) return false;
    if (s.arguments() == 5 && !number_in(s, 4, 1.0, 10.0, &v[4], "the power")) return false;
    if (v[0] > v[1]) return s.fail("'contact_solimp': dmin must be <= dmax");
    for (int i = 0; i < 5; ++i) m.contact_solimp[i] = v[i];
  } else if (key == "contact_cone") {
    if (!s.expect(1, "pyramidal|elliptic")) return false;
    if (s.argument(0) != "pyramidal" && s.argument(0) != "elliptic") {
      return s.fail("'contact_cone' expects pyramidal or elliptic, got '" + s.argument(0) + "'");
    }
    m.contact_cone = s.argument(0) == "pyramidal" ? 0 : 1;
  } else if (key == "contact_solver") {
    if (!s.expect(1, "pgs|cg|newton")) return false;
    const std::string& v = s.argument(0);
    if (v != "pgs" && v != "cg" && v != "newton") return s.fail("'contact_solver' expects pgs, cg or newton, got '" + v + "'");
    m.contact_solver = v == "pgs" ? 0 : v == "cg" ? 1 : 2;
  } else if (key == "actuation_delay_ms") {
    double ms = 0.0;
    if (!s.expect(1, "MS") || !number_in(s, 0, 0.0, 10.0, &ms, "the delay (ms)")) return false;
    const double steps = ms / 0.5;
    if (std::fabs(steps - std::round(steps)) > 1e-9) {
      return s.fail("'actuation_delay_ms': the delay line runs in 0.5 ms steps, got " + s.argument(0));
    }
    m.actuation_delay_steps = static_cast<int>(std::lround(steps));
  } else if (key == "sensor_delay_steps") {
    if (!s.expect(1, "N") || !s.integer_in(0, 0, 10, &m.sensor_delay_steps)) return false;
  }
  return true;
}

bool parse_statement(Statement& s, Scenario& sc) {
  const std::string& key = s.key();
  if (key == "name") {
    if (!s.expect(1, "NAME")) return false;
    if (!is_plain_name(s.argument(0))) {
      return s.fail("'name': '" + s.argument(0) + "' is not a plain file name (letters, digits, '_', '-', '.'; at most 64; not starting with '.')");
    }
    sc.name = s.argument(0);
  } else if (key == "duration") {
    if (!s.expect(1, "SECONDS") || !s.number_positive(0, &sc.duration_s, "the duration")) return false;
    if (sc.duration_s < 5e-4) return s.fail("'duration' must be at least one tick (0.0005 s)");
    if (sc.duration_s > 3600.0) return s.fail("'duration' must be <= 3600 s");
  } else if (key == "seed") {
    if (!s.expect(1, "N") || !s.unsigned_integer(0, &sc.seed)) return false;
  } else if (key == "hold_pelvis") {
    if (!s.expect(1, "on|off") || !s.on_off(0, &sc.hold_pelvis)) return false;
  } else if (key == "imu_noise") {
    if (!s.expect(1, "on|off") || !s.on_off(0, &sc.imu_noise)) return false;
  } else if (key == "log_decimation") {
    if (!s.expect(1, "N") || !s.integer_in(0, 1, 2000, &sc.log_decimation)) return false;
  } else if (key == "terrain") {
    return parse_terrain(s, sc.terrain);
  } else if (key == "floor_friction") {
    if (!s.expect(1, "MU") || !s.number_positive(0, &sc.terrain.floor_friction, "the friction")) return false;
    // Physical floors: ice ≈ 0.02, rubber on concrete ≈ 1, nothing real is far above 2.
    if (sc.terrain.floor_friction < 0.01 || sc.terrain.floor_friction > 5.0) {
      return s.fail("'floor_friction' must be in [0.01, 5], got " + s.argument(0));
    }
  } else if (key == "push") {
    Push p;
    if (!s.expect(5, "T FX FY FZ DURATION") || !s.number_at_least(0, 0.0, &p.time_s, "the time")) return false;
    for (int i = 0; i < 3; ++i) {
      if (!s.number(1 + i, &p.force_W_N[i])) return false;
    }
    if (!s.number_positive(4, &p.duration_s, "the duration")) return false;
    // A push is a person or a test rig: 2 kN is six body weights of the 33 kg robot, and its
    // impulse is capped at 500 N·s (the robot at 15 m/s), beyond which no controller is tested.
    const double force_N = std::sqrt(p.force_W_N[0] * p.force_W_N[0] + p.force_W_N[1] * p.force_W_N[1] +
                                     p.force_W_N[2] * p.force_W_N[2]);
    if (force_N > 2000.0) return s.fail("'push': |F| must be <= 2000 N, got " + format_number(force_N) + " N");
    if (force_N * p.duration_s > 500.0) {
      return s.fail("'push': impulse |F|·duration must be <= 500 N·s, got " + format_number(force_N * p.duration_s));
    }
    sc.pushes.push_back(p);
  } else if (key == "radio") {
    RadioEvent r;
    if (!s.expect(3, "T CHANNEL VALUE") || !s.number_at_least(0, 0.0, &r.time_s, "the time") ||
        !s.integer_in(1, 0, 15, &r.channel) || !s.number(2, &r.value)) {
      return false;
    }
    if (std::fabs(r.value) > 1.0) return s.fail("'radio': value must be in [-1, 1], got " + s.argument(2));
    sc.radio_events.push_back(r);
  } else if (key == "estop") {
    RadioEvent r;
    if (!s.expect(1, "T") || !s.number_at_least(0, 0.0, &r.time_s, "the time")) return false;
    r.channel = 8;
    r.value = -1.0;
    sc.radio_events.push_back(r);
  } else if (key == "fault") {
    return parse_fault(s, sc);
  } else if (key == "udp_loss") {
    if (!s.expect(1, "FRACTION") || !s.number_at_least(0, 0.0, &sc.udp.loss_fraction, "the fraction")) return false;
    if (sc.udp.loss_fraction > 1.0) return s.fail("'udp_loss': fraction must be <= 1, got " + s.argument(0));
  } else if (key == "udp_latency_ms") {
    double ms = 0.0;
    if (!s.expect(1, "MS") || !s.number_at_least(0, 0.0, &ms, "the latency")) return false;
    if (ms > 1000.0) return s.fail("'udp_latency_ms' must be <= 1000, got " + s.argument(0));
    sc.udp.latency_s = ms * 1e-3;
  } else if (key == "udp_blackout") {
    if (!s.expect(2, "T DURATION") || !s.window(0, &sc.udp.blackout_start_s, &sc.udp.blackout_duration_s)) return false;
  } else if (key == "mismatch") {
    return parse_mismatch(s, sc.mismatch);
  } else if (is_sim_mismatch_key(key)) {
    return parse_sim_mismatch(s, sc);
  } else {
    return s.fail("unknown key '" + key + "'");
  }
  return true;
}

}  // namespace

bool is_plain_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name[0] == '.') return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

namespace {

std::string default_name(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.rfind('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base;
}

}  // namespace

bool parse_scenario(const std::string& text, const std::string& source, Scenario* scenario, std::string* error) {
  std::string scratch;
  if (error == nullptr) error = &scratch;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> tokens;
    std::string word;
    while (words >> word) tokens.push_back(word);
    if (tokens.empty()) continue;
    Statement statement(source, number, std::move(tokens), error);
    if (!parse_statement(statement, *scenario)) return false;
  }
  if (scenario->faults.size() > 32) {
    *error = source + ": at most 32 faults per scenario";
    return false;
  }
  for (const SensorFault& f : scenario->faults) {
    if (f.start_s >= scenario->duration_s) {
      *error = source + ": fault '" + fault_kind_name(f.kind) + "' starts after the end of the run";
      return false;
    }
  }
  return true;
}

bool load_scenario_file(const std::string& path, Scenario* scenario, std::string* error) {
  std::string scratch;
  if (error == nullptr) error = &scratch;
  // A directory opens as a stream on Linux and reads as empty: it would run the default scenario.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    *error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  if (!S_ISREG(st.st_mode)) {
    *error = path + ": not a regular file";
    return false;
  }
  if (st.st_size > (1 << 20)) {
    *error = path + ": larger than 1 MiB, not a scenario";
    return false;
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    *error = path + ": cannot open (" + std::strerror(errno) + ")";
    return false;
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad() || (!file.eof() && file.fail() && st.st_size > 0)) {
    *error = path + ": read error";
    return false;
  }
  const std::string content = text.str();
  if (content.find('\0') != std::string::npos) {
    *error = path + ": contains a NUL byte, not a text scenario";
    return false;
  }
  *scenario = Scenario{};
  scenario->name = default_name(path);
  scenario->source = path;
  if (!parse_scenario(content, path, scenario, error)) return false;
  if (!is_plain_name(scenario->name)) {
    *error = path + ": the file name '" + scenario->name + "' is not a plain scenario name: give one with 'name'";
    return false;
  }
  return true;
}

const char* terrain_kind_name(TerrainKind kind) {
  switch (kind) {
    case TerrainKind::kFlat: return "flat";
    case TerrainKind::kSlope: return "slope";
    case TerrainKind::kRough: return "rough";
    case TerrainKind::kStep: return "step";
  }
  return "?";
}

const char* fault_kind_name(FaultKind kind) {
  switch (kind) {
    case FaultKind::kNan: return "nan";
    case FaultKind::kImuInvalid: return "imu_invalid";
    case FaultKind::kEncoderJump: return "encoder_jump";
    case FaultKind::kFrozen: return "frozen";
    case FaultKind::kLost: return "lost";
  }
  return "?";
}

const char* sensor_field_name(SensorField field) {
  for (const FieldName& n : kFields) {
    if (n.field == field) return n.name;
  }
  return "?";
}

}  // namespace host_sim
