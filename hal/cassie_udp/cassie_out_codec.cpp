#include "hal/cassie_udp/cassie_out_codec.hpp"

#include "hal/cassie_udp/cassie_out_layout.hpp"
#include "hal/cassie_udp/field_visitors.hpp"

namespace cassie_udp {
namespace {

constexpr size_t packed_size_of_layout() {
  wire::PackedSizeCounter counter;
  const CassieOut message{};
  layout::visit_cassie_out(counter, message);
  return counter.bytes;
}
static_assert(packed_size_of_layout() == kCassieOutPackedBytes,
              "cassie_out_t layout must pack to 697 bytes (facts §1)");

}  // namespace

void pack_cassie_out(const CassieOut& message, uint8_t* payload) {
  wire::PayloadWriter writer(payload);
  layout::visit_cassie_out(writer, message);
}

void unpack_cassie_out(const uint8_t* payload, CassieOut& message) {
  wire::PayloadReader reader(payload);
  layout::visit_cassie_out(reader, message);
}

int count_non_boolean_bytes_cassie_out(const uint8_t* payload) {
  wire::BooleanByteCheck check(payload);
  static constexpr CassieOut kLayoutOnly{};
  layout::visit_cassie_out(check, kLayoutOnly);
  return check.non_boolean_bytes();
}

}  // namespace cassie_udp
