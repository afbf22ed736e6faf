#pragma once
// Base64 (RFC 4648, with padding) for compact binary fields in JSON files, such as occupancy
// grids packed one bit per cell.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace carrot {

std::string EncodeBase64(const std::vector<uint8_t>& bytes);
// std::nullopt when `text` is not padded base64.
std::optional<std::vector<uint8_t>> DecodeBase64(const std::string& text);

// 0/1 cells packed eight to a byte, cell i in bit (i % 8) of byte i / 8 (least significant first).
std::vector<uint8_t> PackBits(const uint8_t* cells, size_t count);

}  // namespace carrot
