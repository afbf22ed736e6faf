#pragma once
// LibTorch archives are zip files whose entries are stored uncompressed and checked against a
// CRC-32. A mutated input almost never has the right CRCs, so the reader would refuse it
// before the unpickler or carrot's checks see it; FixZipCrcs recomputes them in place (each
// local header and central-directory entry it can find within bounds), so the mutations reach
// the contents.
#include <array>
#include <cstdint>
#include <string>

namespace carrot::fuzz {

inline uint32_t Crc32(const uint8_t* data, size_t size) {
  static const std::array<uint32_t, 256> table = [] {
    std::array<uint32_t, 256> t{};
    for (uint32_t i = 0; i < 256; ++i) {
      uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
  return crc ^ 0xFFFFFFFFu;
}

inline void FixZipCrcs(std::string* bytes) {
  auto* b = reinterpret_cast<uint8_t*>(bytes->data());
  const size_t size = bytes->size();
  auto u16 = [&](size_t at) -> uint32_t { return b[at] | (b[at + 1] << 8); };
  auto u32 = [&](size_t at) -> uint32_t { return u16(at) | (u16(at + 2) << 16); };
  auto put32 = [&](size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + i] = static_cast<uint8_t>(v >> (8 * i));
  };
  if (size < 22) return;
  size_t end = size - 22;  // end-of-central-directory record, searched backwards
  while (end > 0 && u32(end) != 0x06054b50u) --end;
  if (u32(end) != 0x06054b50u) return;
  const uint32_t entries = u16(end + 10);
  size_t entry = u32(end + 16);
  for (uint32_t i = 0; i < entries && entry + 46 <= size && u32(entry) == 0x02014b50u; ++i) {
    const uint32_t method = u16(entry + 10), stored = u32(entry + 20);
    const size_t local = u32(entry + 42);
    if (method == 0 && local + 30 <= size && u32(local) == 0x04034b50u) {
      const size_t data = local + 30 + u16(local + 26) + u16(local + 28);
      if (data <= size && stored <= size - data) {
        const uint32_t crc = Crc32(b + data, stored);
        put32(entry + 16, crc);
        put32(local + 14, crc);
      }
    }
    entry += 46 + u16(entry + 28) + u16(entry + 30) + u16(entry + 32);
  }
}

}  // namespace carrot::fuzz
