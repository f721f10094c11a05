#pragma once
// Minimal, allocation-free text formatting for the firmware's console reports. newlib's printf
// family allocates (its %f goes through _dtoa_r), so the target formats numbers itself.
#include <cstdint>

namespace fw {

// Appends to a fixed caller-owned buffer; silently truncates (always NUL-terminated).
class TextBuffer {
 public:
  TextBuffer(char* storage, int capacity) : data_(storage), capacity_(capacity) { clear(); }
  void clear();
  TextBuffer& text(const char* s);
  TextBuffer& uint(uint64_t value);
  TextBuffer& int64(int64_t value);
  // Fixed-point with `decimals` digits (0..9); non-finite values print as "nan"/"inf".
  TextBuffer& fixed(double value, int decimals);
  // Left-aligned field: appends s and pads with spaces to `width` characters.
  TextBuffer& padded(const char* s, int width);
  const char* c_str() const { return data_; }
  int size() const { return size_; }

 private:
  void put(char c);
  char* data_;
  int capacity_;
  int size_ = 0;
};

}  // namespace fw
