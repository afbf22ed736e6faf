#include "carrot/core/base64.h"

#include <gtest/gtest.h>

namespace carrot {
namespace {

std::vector<uint8_t> Bytes(const std::string& text) { return {text.begin(), text.end()}; }

TEST(Base64, MatchesRfc4648TestVectors) {
  const std::pair<const char*, const char*> vectors[] = {{"", ""},
                                                         {"f", "Zg=="},
                                                         {"fo", "Zm8="},
                                                         {"foo", "Zm9v"},
                                                         {"foob", "Zm9vYg=="},
                                                         {"fooba", "Zm9vYmE="},
                                                         {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, encoded] : vectors) {
    EXPECT_EQ(EncodeBase64(Bytes(plain)), encoded);
    const auto decoded = DecodeBase64(encoded);
    ASSERT_TRUE(decoded.has_value()) << encoded;
    EXPECT_EQ(*decoded, Bytes(plain));
  }
}

TEST(Base64, RoundTripsEveryByteAndRefusesGarbage) {
  std::vector<uint8_t> all(256);
  for (int i = 0; i < 256; ++i) all[i] = static_cast<uint8_t>(i);
  EXPECT_EQ(DecodeBase64(EncodeBase64(all)), all);
  for (const char* bad : {"abc", "ab!=", "a===", "Zm9v\\n"}) EXPECT_FALSE(DecodeBase64(bad).has_value()) << bad;
}

TEST(Base64, PacksCellsLeastSignificantBitFirst) {
  const uint8_t cells[10] = {1, 0, 0, 0, 0, 0, 0, 1, 0, 1};
  EXPECT_EQ(PackBits(cells, 10), (std::vector<uint8_t>{0x81, 0x02}));
}

}  // namespace
}  // namespace carrot
