#include "hal/cassie_udp/cassie_user_in_codec.hpp"

#include "hal/cassie_udp/cassie_user_in_layout.hpp"
#include "hal/cassie_udp/field_visitors.hpp"

namespace cassie_udp {
namespace {

constexpr size_t packed_size_of_layout() {
  wire::PackedSizeCounter counter;
  const CassieUserIn message{};
  layout::visit_cassie_user_in(counter, message);
  return counter.bytes;
}
static_assert(packed_size_of_layout() == kCassieUserInPackedBytes,
              "cassie_user_in_t layout must pack to 58 bytes (facts §1)");

}  // namespace

void pack_cassie_user_in(const CassieUserIn& message, uint8_t* payload) {
  wire::PayloadWriter writer(payload);
  layout::visit_cassie_user_in(writer, message);
}

void unpack_cassie_user_in(const uint8_t* payload, CassieUserIn& message) {
  wire::PayloadReader reader(payload);
  layout::visit_cassie_user_in(reader, message);
}

}  // namespace cassie_udp
