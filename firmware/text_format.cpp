#include "firmware/text_format.hpp"

#include <cmath>

namespace fw {

void TextBuffer::clear() {
  size_ = 0;
  if (capacity_ > 0) data_[0] = '\0';
}

void TextBuffer::put(char c) {
  if (size_ + 1 >= capacity_) return;
  data_[size_++] = c;
  data_[size_] = '\0';
}

TextBuffer& TextBuffer::text(const char* s) {
  while (s != nullptr && *s != '\0') put(*s++);
  return *this;
}

TextBuffer& TextBuffer::uint(uint64_t value) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0 && n < 20);
  while (n > 0) put(digits[--n]);
  return *this;
}

TextBuffer& TextBuffer::int64(int64_t value) {
  if (value < 0) {
    put('-');
    return uint(static_cast<uint64_t>(-(value + 1)) + 1u);
  }
  return uint(static_cast<uint64_t>(value));
}

TextBuffer& TextBuffer::fixed(double value, int decimals) {
  if (std::isnan(value)) return text("nan");
  if (std::isinf(value)) return text(value > 0 ? "inf" : "-inf");
  if (decimals < 0) decimals = 0;
  if (decimals > 9) decimals = 9;
  if (value < 0) {
    put('-');
    value = -value;
  }
  uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  if (value > 1.8e19 / static_cast<double>(scale)) return text("big");
  const uint64_t scaled = static_cast<uint64_t>(value * static_cast<double>(scale) + 0.5);
  uint(scaled / scale);
  if (decimals > 0) {
    put('.');
    uint64_t fraction = scaled % scale;
    for (uint64_t div = scale / 10; div > 0; div /= 10) {
      put(static_cast<char>('0' + (fraction / div) % 10));
    }
  }
  return *this;
}

TextBuffer& TextBuffer::padded(const char* s, int width) {
  const int start = size_;
  text(s);
  while (size_ - start < width && size_ + 1 < capacity_) put(' ');
  return *this;
}

}  // namespace fw
