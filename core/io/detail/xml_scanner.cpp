#include "core/io/detail/xml_scanner.h"

#include <algorithm>

#include "core/io/detail/text_scanner.h"

namespace meshsmooth {

namespace {

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r';
}

bool ends_name(char c) {
  return is_blank(c) || c == '/' || c == '>' || c == '=' || c == '<' || c == '?';
}

}  // namespace

const std::string* XmlEvent::attribute(std::string_view key) const {
  for (const XmlAttribute& a : attributes)
    if (a.name == key) return &a.value;
  return nullptr;
}

long long XmlScanner::line_at(size_t offset) const {
  offset = std::min(offset, text_.size());
  return 1 + std::count(text_.begin(), text_.begin() + std::ptrdiff_t(offset), '\n');
}

void XmlScanner::skip_blanks() {
  while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
}

std::string_view XmlScanner::name_token() {
  const size_t start = pos_;
  while (pos_ < text_.size() && !ends_name(text_[pos_])) ++pos_;
  if (pos_ == start)
    throw error_at(start, pos_ < text_.size() ? "expected a name in a tag, found " +
                                                    quote_token(text_.substr(pos_, 1))
                                              : std::string("file ends inside a tag"));
  return text_.substr(start, pos_ - start);
}

void XmlScanner::skip_until(std::string_view end, size_t from, const char* what) {
  const size_t at = text_.find(end, pos_);
  if (at == std::string_view::npos) throw error_at(from, std::string("unterminated ") + what);
  pos_ = at + end.size();
}

XmlEvent XmlScanner::next() {
  for (;;) {
    XmlEvent ev;
    ev.offset = pos_;
    if (pos_ >= text_.size()) return ev;
    if (text_[pos_] != '<') {
      const size_t lt = text_.find('<', pos_);
      const size_t end = lt == std::string_view::npos ? text_.size() : lt;
      ev.kind = XmlEvent::Text;
      ev.text = text_.substr(pos_, end - pos_);
      pos_ = end;
      return ev;
    }
    const std::string_view rest = text_.substr(pos_);
    if (rest.substr(0, 4) == "<!--") {
      skip_until("-->", ev.offset, "comment");
      continue;
    }
    if (rest.substr(0, 9) == "<![CDATA[") {
      pos_ += 9;
      const size_t end = text_.find("]]>", pos_);
      if (end == std::string_view::npos) throw error_at(ev.offset, "unterminated CDATA section");
      ev.kind = XmlEvent::Text;
      ev.text = text_.substr(pos_, end - pos_);
      pos_ = end + 3;
      return ev;
    }
    if (rest.substr(0, 2) == "<?") {
      skip_until("?>", ev.offset, "processing instruction");
      continue;
    }
    if (rest.substr(0, 2) == "<!") {  // <!DOCTYPE ...> (no internal subset in VTK files)
      skip_until(">", ev.offset, "declaration");
      continue;
    }
    ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '/') {
      ++pos_;
      ev.kind = XmlEvent::End;
      ev.name = name_token();
      skip_blanks();
      if (pos_ >= text_.size() || text_[pos_] != '>')
        throw error_at(pos_, "expected '>' to close </" + std::string(ev.name));
      ++pos_;
      return ev;
    }
    ev.kind = XmlEvent::Start;
    ev.name = name_token();
    for (;;) {
      skip_blanks();
      if (pos_ >= text_.size()) throw error_at(ev.offset, "file ends inside a tag");
      if (text_[pos_] == '>') {
        ++pos_;
        return ev;
      }
      if (text_.substr(pos_, 2) == "/>") {
        pos_ += 2;
        ev.self_closing = true;
        return ev;
      }
      XmlAttribute a;
      a.name = name_token();
      skip_blanks();
      if (pos_ >= text_.size() || text_[pos_] != '=')
        throw error_at(pos_, "attribute " + quote_token(a.name) + " has no value");
      ++pos_;
      skip_blanks();
      const char quote = pos_ < text_.size() ? text_[pos_] : '\0';
      if (quote != '"' && quote != '\'')
        throw error_at(pos_, "attribute " + quote_token(a.name) + ": expected a quoted value");
      const size_t close = text_.find(quote, pos_ + 1);
      if (close == std::string_view::npos)
        throw error_at(pos_, "attribute " + quote_token(a.name) + ": unterminated value");
      const std::string_view raw = text_.substr(pos_ + 1, close - pos_ - 1);
      for (size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '<') throw error_at(pos_ + 1 + i, "'<' in an attribute value");
        if (raw[i] != '&') {
          a.value += raw[i];
          continue;
        }
        static const std::pair<std::string_view, char> entities[] = {
            {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
        bool known = false;
        for (const auto& [entity, c] : entities)
          if (raw.substr(i, entity.size()) == entity) {
            a.value += c;
            i += entity.size() - 1;
            known = true;
            break;
          }
        if (!known) throw error_at(pos_ + 1 + i, "unknown entity in an attribute value");
      }
      pos_ = close + 1;
      if (ev.attributes.size() >= 64) throw error_at(ev.offset, "more than 64 attributes in a tag");
      ev.attributes.push_back(std::move(a));
    }
  }
}

}  // namespace meshsmooth
