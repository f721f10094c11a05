#include "host_sim/udp_server/sim_server.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "hal/posix/udp_socket.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_player.hpp"
#include "host_sim/scenario/scenario_setup.hpp"
#include "host_sim/sim/cassie_sim.hpp"
#include "host_sim/udp_server/reply_faults.hpp"
#include "host_sim/udp_server/agility_log.hpp"

namespace host_sim::udp_server {

namespace {

constexpr int64_t kStepPeriod_ns = 500000;      // 2 kHz (facts §3)
constexpr int64_t kInputTimeout_ns = 10000000;  // cassiesim -r: inputs zeroed after 10 ms
constexpr int64_t kPollSlice_ns = 50000000;     // idle waits wake up this often to check limits
constexpr int kMaxDatagramsPerDrain = 64;
constexpr size_t kReceiveBufferBytes = 2048;

class Server {
 public:
  Server(const ServerOptions& options, ServerStats& stats)
      : options_(options),
        stats_(stats),
        faults_(options.loss_probability, options.seed, options.blackout_start_s, options.blackout_end_s) {}

  ~Server() {
    posix_udp::close_socket(fd_);
    if (truth_log_ != nullptr) std::fclose(truth_log_);
  }

  bool set_up(std::string& error) {
    if (options_.scenario_path.empty() && options_.scenario_lines.empty()) {
      SimOptions sim_options;
      sim_options.hold_pelvis = options_.hold_pelvis;
      sim_ = CassieSim::create(cassie_simulation_mjcf(), sim_options, &error);
    } else {
      if (!options_.scenario_path.empty() && !load_scenario_file(options_.scenario_path, &scenario_, &error)) {
        return false;
      }
      for (const std::string& line : options_.scenario_lines) {
        if (!parse_scenario(line, "--set", &scenario_, &error)) return false;
      }
      if (options_.hold_pelvis) scenario_.hold_pelvis = true;
      sim_ = create_scenario_sim(scenario_, &error);
      player_.reset(new ScenarioPlayer(scenario_));
    }
    if (!sim_) return false;
    if (!options_.log_path.empty() && !log_.open(options_.log_path, error)) return false;
    if (!options_.truth_log_path.empty()) {
      truth_log_ = std::fopen(options_.truth_log_path.c_str(), "w");
      if (truth_log_ == nullptr) {
        error = "cannot write " + options_.truth_log_path;
        return false;
      }
    }
    sockaddr_in local{};
    if (!posix_udp::make_endpoint(options_.address.c_str(), options_.port, local)) {
      error = "bad address '" + options_.address + "'";
      return false;
    }
    char message[160];
    fd_ = posix_udp::open_bound_socket(local, message, sizeof message);
    if (fd_ < 0) {
      error = message;
      return false;
    }
    posix_udp::request_fine_timer_slack();
    if (!options_.quiet) {
      char where[48];
      posix_udp::format_endpoint(local, where, sizeof where);
      std::fprintf(stderr, "cassie-sim: %s%s, waiting for input on %s\n",
                   options_.real_time ? "real time 2 kHz" : "lockstep", options_.hold_pelvis ? ", pelvis held" : "",
                   where);
    }
    return true;
  }

  void serve(const volatile std::sig_atomic_t& stop) {
    last_valid_ns_ = posix_udp::monotonic_ns();
    // Nothing happens before the controller's first valid packet (cassiesim "Waiting for input").
    while (!stop && !idle_expired()) {
      if (drain()) break;
      posix_udp::wait_readable(fd_, kPollSlice_ns);
    }
    if (!have_input_) return;
    const int64_t start_ns = last_valid_ns_;
    if (options_.real_time) {
      serve_real_time(stop);
    } else {
      serve_lockstep(stop);
    }
    // Lockstep serves until the last valid packet (an idle tail before --idle-exit is not serving
    // time); real time keeps stepping to the end.
    const int64_t end_ns = options_.real_time ? posix_udp::monotonic_ns() : last_valid_ns_;
    stats_.wall_time_s = 1e-9 * static_cast<double>(end_ns - start_ns);
  }

  // False if the log could not be written completely (a full disk).
  bool finish() {
    const bool log_ok = log_.close();
    if (!sim_) return log_ok;
    stats_.sim_time_s = sim_->time_s();
    stats_.pelvis_height_m = sim_->pelvis_truth().p_WB_m[2];
    return log_ok;
  }

 private:
  void serve_lockstep(const volatile std::sig_atomic_t& stop) {
    bool fresh = true;  // the first packet is already in input_
    while (!stop && !limit_reached()) {
      if (fresh) {
        step_and_reply();
        fresh = false;
        continue;
      }
      if (idle_expired()) return;
      fresh = drain();
      if (!fresh) posix_udp::wait_readable(fd_, kPollSlice_ns);
    }
  }

  void serve_real_time(const volatile std::sig_atomic_t& stop) {
    int64_t deadline_ns = posix_udp::monotonic_ns();
    while (!stop && !limit_reached() && !idle_expired()) {
      drain();
      if (have_input_ && posix_udp::monotonic_ns() - last_valid_ns_ > kInputTimeout_ns) {
        input_ = cassie_udp::CassieUserIn{};
        have_input_ = false;
        ++stats_.input_timeouts;
      }
      step_and_reply();
      deadline_ns += kStepPeriod_ns;
      const int64_t now_ns = posix_udp::monotonic_ns();
      if (now_ns > deadline_ns + kStepPeriod_ns) {
        ++stats_.late_steps;
        deadline_ns = now_ns;
      } else if (now_ns < deadline_ns) {
        posix_udp::sleep_until_ns(deadline_ns);
      }
    }
  }

  void step_and_reply() {
    const double t_before_s = sim_->time_s();
    double max_abs = 0.0;
    for (double torque : input_.torque) max_abs = std::fmax(max_abs, std::fabs(torque));
    stats_.max_abs_torque_Nm = std::fmax(stats_.max_abs_torque_Nm, max_abs);
    if (faults_.after_blackout(t_before_s)) {
      stats_.max_abs_torque_after_blackout_Nm = std::fmax(stats_.max_abs_torque_after_blackout_Nm, max_abs);
    }
    // The reply of this step describes the state before it (cassie_sim.hpp): log that state, under
    // the reply's tick (header steps since the start: one per step in lockstep).
    if (truth_log_ != nullptr) write_truth(stats_.steps + 1);
    sim_->step(input_, out_);
    ++stats_.steps;
    // The scenario's events and sensor faults, on the frame as in-process (scenario_player.hpp).
    const bool fault_drop = player_ && player_->on_step(*sim_, out_).drop_frame;
    if (log_.is_open()) log_.write(out_, input_);

    if (fault_drop) {
      ++stats_.dropped_fault;
      return;
    }
    switch (faults_.decide(sim_->time_s())) {
      case ReplyFate::kDropLoss: ++stats_.dropped_loss; return;
      case ReplyFate::kDropBlackout: ++stats_.dropped_blackout; return;
      case ReplyFate::kSend: break;
    }
    uint8_t reply[cassie_udp::kCassieOutDatagramBytes];
    cassie_udp::encode_cassie_out_datagram(out_, header_, reply, sizeof reply);
    if (posix_udp::send_datagram(fd_, reply, sizeof reply, peer_)) {
      ++stats_.replies_sent;
    } else {
      ++stats_.send_errors;
    }
  }

  void write_truth(uint64_t tick) {
    const PelvisTruth t = sim_->pelvis_truth();
    std::fprintf(truth_log_, "%llu %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n",
                 static_cast<unsigned long long>(tick), t.p_WB_m[0], t.p_WB_m[1], t.p_WB_m[2], t.q_WB_wxyz[0],
                 t.q_WB_wxyz[1], t.q_WB_wxyz[2], t.q_WB_wxyz[3], t.v_WB_W_m_s[0], t.v_WB_W_m_s[1], t.v_WB_W_m_s[2]);
  }

  // Reads everything queued; the newest valid command (tried on copies of the header state and
  // counters) becomes input_ and its source the peer. Rejections are recorded by decoding for
  // real, which changes nothing but the rejection counter. Returns true if a command was taken.
  bool drain() {
    bool have_candidate = false;
    for (int i = 0; i < kMaxDatagramsPerDrain; ++i) {
      size_t length = 0;
      sockaddr_in from{};
      const posix_udp::ReceiveStatus status = posix_udp::receive_datagram(fd_, rx_, sizeof rx_, length, from);
      if (status == posix_udp::ReceiveStatus::kEmpty) break;
      if (status == posix_udp::ReceiveStatus::kError) {
        ++stats_.receive_errors;
        break;
      }
      ++stats_.received;
      cassie_udp::PacketHeaderState trial_header = header_;
      cassie_udp::CodecCounters trial_counters = stats_.codec;
      cassie_udp::CassieUserIn scratch;
      if (cassie_udp::decode_cassie_user_in_datagram(rx_, length, trial_header, scratch, trial_counters) ==
          cassie_udp::DatagramStatus::kOk) {
        if (have_candidate) ++stats_.superseded;
        std::memcpy(candidate_, rx_, sizeof candidate_);
        candidate_from_ = from;
        have_candidate = true;
      } else {
        cassie_udp::decode_cassie_user_in_datagram(rx_, length, header_, scratch, stats_.codec);
      }
    }
    if (!have_candidate) return false;
    cassie_udp::decode_cassie_user_in_datagram(candidate_, sizeof candidate_, header_, input_, stats_.codec);
    peer_ = candidate_from_;
    have_input_ = true;
    last_valid_ns_ = posix_udp::monotonic_ns();
    return true;
  }

  bool limit_reached() const {
    if (options_.max_steps > 0 && stats_.steps >= options_.max_steps) return true;
    return options_.max_sim_time_s > 0.0 && sim_->time_s() >= options_.max_sim_time_s - 1e-9;
  }

  bool idle_expired() const {
    return options_.idle_exit_s > 0.0 &&
           posix_udp::monotonic_ns() - last_valid_ns_ > static_cast<int64_t>(options_.idle_exit_s * 1e9);
  }

  const ServerOptions& options_;
  ServerStats& stats_;
  ReplyFaults faults_;
  Scenario scenario_;                      // --scenario / --set (else unused)
  std::unique_ptr<ScenarioPlayer> player_;  // its events and faults, if given
  std::unique_ptr<CassieSim> sim_;
  AgilityLog log_;
  std::FILE* truth_log_ = nullptr;
  int fd_ = -1;
  cassie_udp::PacketHeaderState header_;
  cassie_udp::CassieUserIn input_;
  cassie_udp::CassieOut out_;
  bool have_input_ = false;
  sockaddr_in peer_{};
  sockaddr_in candidate_from_{};
  int64_t last_valid_ns_ = 0;
  uint8_t rx_[kReceiveBufferBytes] = {};
  uint8_t candidate_[cassie_udp::kCassieUserInDatagramBytes] = {};
};

}  // namespace

int run_sim_server(const ServerOptions& options, const volatile std::sig_atomic_t& stop, ServerStats& stats,
                   std::string& error) {
  stats = ServerStats{};
  Server server(options, stats);
  if (!server.set_up(error)) return 1;
  server.serve(stop);
  if (!server.finish()) {
    error = "log " + options.log_path + ": write failed (disk full?)";
    return 1;
  }
  return 0;
}

std::string format_server_summary(const ServerStats& s) {
  const cassie_udp::SequenceCounters& q = s.codec.sequence;
  const double rate = s.wall_time_s > 0.0 ? static_cast<double>(s.steps) / s.wall_time_s : 0.0;
  char line[700];
  std::snprintf(line, sizeof line,
                "cassie-sim: steps=%llu received=%llu accepted=%u wrong_size=%u superseded=%llu in_order=%u "
                "repeated=%u lost=%u loss_events=%u max_delay=%u replies=%llu dropped_loss=%llu "
                "dropped_blackout=%llu dropped_fault=%llu send_errors=%llu input_timeouts=%llu late_steps=%llu sim_time=%.4f "
                "pelvis_z=%.4f max_torque=%.6g max_torque_after_blackout=%.6g wall_s=%.3f steps_per_s=%.0f\n",
                static_cast<unsigned long long>(s.steps), static_cast<unsigned long long>(s.received),
                static_cast<unsigned>(s.codec.accepted), static_cast<unsigned>(s.codec.wrong_size),
                static_cast<unsigned long long>(s.superseded), static_cast<unsigned>(q.in_order),
                static_cast<unsigned>(q.repeated), static_cast<unsigned>(q.lost_packets),
                static_cast<unsigned>(q.loss_events), static_cast<unsigned>(q.max_delay),
                static_cast<unsigned long long>(s.replies_sent), static_cast<unsigned long long>(s.dropped_loss),
                static_cast<unsigned long long>(s.dropped_blackout), static_cast<unsigned long long>(s.dropped_fault),
                static_cast<unsigned long long>(s.send_errors),
                static_cast<unsigned long long>(s.input_timeouts), static_cast<unsigned long long>(s.late_steps),
                s.sim_time_s, s.pelvis_height_m, s.max_abs_torque_Nm, s.max_abs_torque_after_blackout_Nm,
                s.wall_time_s, rate);
  return line;
}

}  // namespace host_sim::udp_server
