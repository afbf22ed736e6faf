#include "carrot/core/base64.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/binary_from_base64.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <cctype>

namespace carrot {
namespace {

namespace it = boost::archive::iterators;
using ToBase64 = it::base64_from_binary<it::transform_width<std::vector<uint8_t>::const_iterator, 6, 8>>;
using FromBase64 = it::transform_width<it::binary_from_base64<std::string::const_iterator>, 8, 6>;

}  // namespace

std::string EncodeBase64(const std::vector<uint8_t>& bytes) {
  std::string text(ToBase64(bytes.begin()), ToBase64(bytes.end()));
  text.append((3 - bytes.size() % 3) % 3, '=');
  return text;
}

std::optional<std::vector<uint8_t>> DecodeBase64(const std::string& text) {
  if (text.size() % 4 != 0) return std::nullopt;
  size_t padding = 0;
  while (padding < 2 && padding < text.size() && text[text.size() - 1 - padding] == '=') ++padding;
  const size_t data_chars = text.size() - padding;
  for (size_t i = 0; i < data_chars; ++i) {
    const char c = text[i];
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '+' && c != '/') return std::nullopt;
  }
  std::string body = text.substr(0, data_chars);
  body.append(padding, 'A');  // zero bits that decode into the bytes dropped below
  std::vector<uint8_t> bytes;
  try {
    bytes.assign(FromBase64(body.begin()), FromBase64(body.end()));
  } catch (const std::exception&) {
    return std::nullopt;
  }
  bytes.resize(bytes.size() - padding);
  return bytes;
}

std::vector<uint8_t> PackBits(const uint8_t* cells, size_t count) {
  std::vector<uint8_t> bytes((count + 7) / 8, 0);
  for (size_t i = 0; i < count; ++i)
    if (cells[i]) bytes[i / 8] |= static_cast<uint8_t>(1u << (i % 8));
  return bytes;
}

}  // namespace carrot
