#pragma once
// The packed layout of cassie_out_t, written once: every field in Agility's declaration order
// (facts §5). Packing, unpacking, size counting and the bool-byte check are visitors over this
// list (field_visitors.hpp). `S` is a message type or its const version, so the same list serves
// reading and writing. The byte offsets this produces are checked field by field against the
// facts' appendix table in tests/hal/cassie_udp/test_cassie_out_codec.cpp.
#include "hal/cassie_udp/cassie_out.hpp"

namespace cassie_udp {
namespace layout {

template <class V, class S>
constexpr void visit_target_pc(V& v, S& s) {
  v.field(s.ether_cat_status);
  v.field(s.ether_cat_notifications);
  v.field(s.task_execution_time);
  v.field(s.overload_counter);
  v.field(s.cpu_temperature);
}

template <class V, class S>
constexpr void visit_battery(V& v, S& s) {
  v.field(s.data_good);
  v.field(s.state_of_charge);
  v.field(s.voltage);
  v.field(s.current);
  v.field(s.temperature);
}

template <class V, class S>
constexpr void visit_radio(V& v, S& s) {
  v.field(s.radio_receiver_signal_good);
  v.field(s.receiver_medulla_signal_good);
  v.field(s.channel);
}

template <class V, class S>
constexpr void visit_vector_nav(V& v, S& s) {
  v.field(s.data_good);
  v.field(s.vpe_status);
  v.field(s.pressure);
  v.field(s.temperature);
  v.field(s.magnetic_field);
  v.field(s.angular_velocity);
  v.field(s.linear_acceleration);
  v.field(s.orientation);
}

template <class V, class S>
constexpr void visit_pelvis(V& v, S& s) {
  visit_target_pc(v, s.target_pc);
  visit_battery(v, s.battery);
  visit_radio(v, s.radio);
  visit_vector_nav(v, s.vector_nav);
  v.field(s.medulla_counter);
  v.field(s.medulla_cpu_load);
  v.field(s.bleeder_state);
  v.field(s.left_reed_switch_state);
  v.field(s.right_reed_switch_state);
  v.field(s.vtm_temperature);
}

template <class V, class S>
constexpr void visit_elmo(V& v, S& s) {
  v.field(s.status_word);
  v.field(s.position);
  v.field(s.velocity);
  v.field(s.torque);
  v.field(s.drive_temperature);
  v.field(s.dc_link_voltage);
  v.field(s.torque_limit);
  v.field(s.gear_ratio);
}

template <class V, class S>
constexpr void visit_joint(V& v, S& s) {
  v.field(s.position);
  v.field(s.velocity);
}

template <class V, class S>
constexpr void visit_leg(V& v, S& s) {
  visit_elmo(v, s.hip_roll_drive);
  visit_elmo(v, s.hip_yaw_drive);
  visit_elmo(v, s.hip_pitch_drive);
  visit_elmo(v, s.knee_drive);
  visit_elmo(v, s.foot_drive);
  visit_joint(v, s.shin_joint);
  visit_joint(v, s.tarsus_joint);
  visit_joint(v, s.foot_joint);
  v.field(s.medulla_counter);
  v.field(s.medulla_cpu_load);
  v.field(s.reed_switch_state);
}

template <class V, class S>
constexpr void visit_cassie_out(V& v, S& s) {
  visit_pelvis(v, s.pelvis);
  visit_leg(v, s.left_leg);
  visit_leg(v, s.right_leg);
  v.field(s.is_calibrated);
  v.diagnostic(s.messages);
}

}  // namespace layout
}  // namespace cassie_udp
