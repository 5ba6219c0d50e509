// A pull scanner for the XML that VTK's XML files (.vtu) are made of: start and end tags with
// their attributes, and the text between them, over the whole file held in memory. Comments,
// processing instructions and the document type are skipped; CDATA comes back as text. Not a
// general XML parser: no DTD, no namespaces, no entities beyond the five predefined ones (and
// those only in attribute values: VTK's numbers and base64 have none). Errors name the file and
// the line of the offending byte. Cost: one pass over the bytes; memory: the attributes of one tag.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "core/mesh/error.h"

namespace meshsmooth {

struct XmlAttribute {
  std::string_view name;
  std::string value;  ///< entities replaced
};

struct XmlEvent {
  enum Kind { Start, End, Text, Eof };
  Kind kind = Eof;
  std::string_view name;                 ///< Start and End: the tag name
  std::vector<XmlAttribute> attributes;  ///< Start
  bool self_closing = false;             ///< Start: <tag .../>
  std::string_view text;                 ///< Text: as in the file
  size_t offset = 0;                     ///< where the event starts in the text

  /// The value of attribute `key`, or null.
  const std::string* attribute(std::string_view key) const;
};

class XmlScanner {
 public:
  /// `text` and `name` must outlive the scanner; `name` is used in messages.
  XmlScanner(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  /// The next tag or text; Eof at the end. Throws MeshError for malformed markup.
  XmlEvent next();
  /// Continues from `offset` (after data the caller read itself, as VTK's raw appended data).
  void seek(size_t offset) { pos_ = offset; }
  size_t position() const { return pos_; }

  /// 1-based line of byte `offset` (counted on demand: only errors need it).
  long long line_at(size_t offset) const;
  /// "FILE:LINE: what" for the byte at `offset`.
  MeshError error_at(size_t offset, const std::string& what) const {
    return file_error(name_, line_at(offset), what);
  }

 private:
  void skip_until(std::string_view end, size_t from, const char* what);
  std::string_view name_token();
  void skip_blanks();

  std::string_view text_;
  const std::string& name_;
  size_t pos_ = 0;
};

}  // namespace meshsmooth
