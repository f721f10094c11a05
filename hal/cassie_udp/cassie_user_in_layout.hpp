#pragma once
// The packed layout of cassie_user_in_t (facts §5), written once; see cassie_out_layout.hpp for
// how the visitors use it.
#include "hal/cassie_udp/cassie_user_in.hpp"

namespace cassie_udp {
namespace layout {

template <class V, class S>
constexpr void visit_cassie_user_in(V& v, S& s) {
  v.field(s.torque);
  v.field(s.telemetry);
}

}  // namespace layout
}  // namespace cassie_udp
