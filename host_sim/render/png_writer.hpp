#pragma once
// PNG files without a compression library: 8-bit RGB, one IDAT chunk holding a zlib stream of
// stored (uncompressed) deflate blocks, with the CRC-32 and Adler-32 checksums the format needs.
// Frames are large (width × height × 3 bytes); tools/make_video.sh and `convert` recompress them.
#include <cstdint>
#include <string>
#include <vector>

namespace host_sim {

// Encodes `rgb` (rows top to bottom, 3 bytes per pixel) as a PNG file image.
std::vector<uint8_t> encode_png_rgb(int width, int height, const uint8_t* rgb);

bool write_png_rgb(const std::string& path, int width, int height, const uint8_t* rgb, std::string* error);

uint32_t crc32_png(const uint8_t* data, size_t size, uint32_t crc = 0);
uint32_t adler32(const uint8_t* data, size_t size);

}  // namespace host_sim
