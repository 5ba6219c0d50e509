#include "core/io/detail/base64.h"

namespace meshsmooth {

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// 0..63 for a base64 character, 64 for '=', 65 for a blank, 66 for anything else.
struct DecodeTable {
  uint8_t value[256];
  DecodeTable() {
    for (uint8_t& v : value) v = 66;
    for (int i = 0; i < 64; ++i) value[static_cast<unsigned char>(kAlphabet[i])] = uint8_t(i);
    value[static_cast<unsigned char>('=')] = 64;
    for (unsigned char c : {' ', '\t', '\n', '\r'}) value[c] = 65;
  }
};

}  // namespace

size_t decode_base64(std::string_view text, std::vector<uint8_t>& out) {
  static const DecodeTable table;
  out.reserve(out.size() + text.size() / 4 * 3);
  uint8_t group[4];
  int have = 0;
  size_t group_start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const uint8_t v = table.value[static_cast<unsigned char>(text[i])];
    if (v == 65) continue;
    if (v == 66) return have ? group_start : i;
    // Padding only as the last one or two characters of a group, after at least two data ones.
    if (v == 64 && have < 2) return have ? group_start : i;
    if (have > 0 && group[have - 1] == 64 && v != 64) return group_start;
    if (have == 0) group_start = i;
    group[have++] = v;
    if (have < 4) continue;
    have = 0;
    const uint32_t bits = uint32_t(group[0]) << 18 | uint32_t(group[1]) << 12 |
                          uint32_t(group[2] & 63) << 6 | uint32_t(group[3] & 63);
    out.push_back(uint8_t(bits >> 16));
    if (group[2] != 64) out.push_back(uint8_t(bits >> 8));
    if (group[3] != 64) out.push_back(uint8_t(bits));
  }
  return have ? group_start : std::string_view::npos;
}

void encode_base64(const uint8_t* data, size_t n, std::string& out) {
  out.reserve(out.size() + (n + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const uint32_t bits = uint32_t(data[i]) << 16 | uint32_t(data[i + 1]) << 8 | data[i + 2];
    for (int shift : {18, 12, 6, 0}) out.push_back(kAlphabet[(bits >> shift) & 63]);
  }
  if (i == n) return;
  const uint32_t bits = uint32_t(data[i]) << 16 | (i + 1 < n ? uint32_t(data[i + 1]) << 8 : 0);
  out.push_back(kAlphabet[bits >> 18]);
  out.push_back(kAlphabet[(bits >> 12) & 63]);
  out.push_back(i + 1 < n ? kAlphabet[(bits >> 6) & 63] : '=');
  out.push_back('=');
}

}  // namespace meshsmooth
