// Base64 (RFC 4648, standard alphabet) as VTK's XML files use it for "binary" data: an array is
// the encoding of a size header followed by the encoding of its bytes, each padded on its own or
// both in one stream, depending on the writer; decoding quantum by quantum reads both alike.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace meshsmooth {

/// Decodes `text`, skipping blanks (a writer may break lines), into `out` (appended). Each group
/// of four characters gives 3 bytes, or fewer where it ends in '=' padding; a padded group may be
/// followed by more groups (two streams written one after the other). Returns the offset in
/// `text` of the first character that is neither base64 nor blank nor valid padding (npos when
/// all of `text` decoded); a group cut short by it or by the end is not decoded. O(text).
size_t decode_base64(std::string_view text, std::vector<uint8_t>& out);

/// Appends the encoding of `n` bytes at `data` to `out`, padded. O(n).
void encode_base64(const uint8_t* data, size_t n, std::string& out);

}  // namespace meshsmooth
