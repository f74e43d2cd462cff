#include "common/xml_outline.h"

#include <algorithm>
#include <cctype>
#include <cstdint>

#include "common/input_error.h"
#include "common/input_limits.h"

namespace kitchensim::internal {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool IsNameChar(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.' ||
         c == ':';
}

void AppendUtf8(std::uint32_t code, std::string& out) {
  if (code < 0x80) {
    out.push_back(static_cast<char>(code));
  } else if (code < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (code >> 6)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  } else if (code < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (code >> 12)));
    out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (code >> 18)));
    out.push_back(static_cast<char>(0x80 | ((code >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
  }
}

// A character reference "&#65;" or "&#x41;" at the start of `raw`: its length, and the code
// point in *code (0 when `raw` does not start with one, or names no Unicode character).
std::size_t CharacterReference(std::string_view raw, std::uint32_t* code) {
  if (raw.size() < 4 || raw.substr(0, 2) != "&#") return 0;
  const bool hex = raw[2] == 'x';
  std::uint32_t value = 0;
  std::size_t i = hex ? 3 : 2;
  const std::size_t first = i;
  for (; i < raw.size() && raw[i] != ';'; ++i) {
    const char c = raw[i];
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    if (hex && c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    if (hex && c >= 'A' && c <= 'F') digit = c - 'A' + 10;
    if (digit < 0 || value > 0x10FFFF) return 0;
    value = value * (hex ? 16 : 10) + static_cast<std::uint32_t>(digit);
  }
  if (i == first || i == raw.size() || value == 0 || value > 0x10FFFF) return 0;
  *code = value;
  return i + 1;
}

// The entities XML predefines and character references, decoded as XML parsers (urdfdom's
// TinyXML among them) decode them; anything else is left as it is.
std::string DecodeEntities(std::string_view raw) {
  static constexpr std::pair<std::string_view, char> kEntities[] = {
      {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
  std::string out;
  out.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size();) {
    bool replaced = false;
    if (raw[i] == '&') {
      std::uint32_t code = 0;
      if (const std::size_t length = CharacterReference(raw.substr(i), &code)) {
        AppendUtf8(code, out);
        i += length;
        continue;
      }
      for (const auto& [entity, c] : kEntities) {
        if (raw.substr(i, entity.size()) == entity) {
          out.push_back(c);
          i += entity.size();
          replaced = true;
          break;
        }
      }
    }
    if (!replaced) out.push_back(raw[i++]);
  }
  return out;
}

// Scanner state: the text, the cursor and the line-start offsets for turning offsets into lines.
class Scanner {
 public:
  Scanner(std::string_view text, const std::string& file) : text_(text), file_(file) {
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') newlines_.push_back(i);
    }
  }

  int LineAt(std::size_t offset) const {
    return 1 + static_cast<int>(std::lower_bound(newlines_.begin(), newlines_.end(), offset) -
                                newlines_.begin());
  }

  [[noreturn]] void Fail(std::size_t offset, const std::string& message) const {
    throw InputError(file_, LineAt(offset), "", "malformed XML: " + message);
  }

  std::vector<XmlElement> Run() {
    std::vector<XmlElement> elements;
    std::vector<int> open;  // stack of open element indices
    bool root_closed = false;
    while (pos_ < text_.size()) {
      const std::size_t lt = text_.find('<', pos_);
      if (lt == std::string_view::npos) break;
      pos_ = lt;
      if (StartsWith("<!--")) {
        SkipPast("-->", "comment opened here is never closed");
      } else if (StartsWith("<![CDATA[")) {
        SkipPast("]]>", "CDATA section opened here is never closed");
      } else if (StartsWith("<?")) {
        SkipPast("?>", "processing instruction opened here is never closed");
      } else if (StartsWith("<!")) {
        SkipPast(">", "declaration opened here is never closed");
      } else if (StartsWith("</")) {
        const std::size_t start = pos_;
        pos_ += 2;
        const std::string name = ReadName(start);
        SkipSpace();
        if (pos_ >= text_.size() || text_[pos_] != '>')
          Fail(start, "closing tag </" + name + " has no '>'");
        ++pos_;
        if (open.empty()) Fail(start, "closing tag </" + name + "> without an open element");
        const XmlElement& top = elements[open.back()];
        if (top.name != name) {
          Fail(start, "closing tag </" + name + "> does not match <" + top.name +
                          "> opened on line " + std::to_string(top.line));
        }
        open.pop_back();
        if (open.empty()) root_closed = true;
      } else {
        const std::size_t start = pos_;
        if (root_closed) Fail(start, "a second root element after the document's root");
        ++pos_;
        XmlElement element;
        element.name = ReadName(start);
        element.line = LineAt(start);
        element.parent = open.empty() ? -1 : open.back();
        bool self_closing = ReadAttributes(start, &element);
        const int index = static_cast<int>(elements.size());
        if (element.parent >= 0) elements[element.parent].children.push_back(index);
        elements.push_back(std::move(element));
        if (self_closing) {
          if (open.empty()) root_closed = true;
        } else {
          open.push_back(index);
          // TinyXML and pugixml recurse per level: stop here, with the line, before they do
          if (static_cast<int>(open.size()) > limits::kMaxNesting) {
            throw InputError(file_, LineAt(start), "nesting",
                             "elements nested more than " + std::to_string(limits::kMaxNesting) +
                                 " levels deep: no robot or mesh description needs so many, and "
                                 "the XML parser would run out of stack");
          }
        }
      }
    }
    if (!open.empty()) {
      const XmlElement& top = elements[open.back()];
      throw InputError(file_, top.line, "",
                       "malformed XML: element <" + top.name + "> is never closed");
    }
    if (elements.empty()) throw InputError(file_, LineAt(text_.size()), "", "no XML element found");
    return elements;
  }

 private:
  bool StartsWith(std::string_view prefix) const {
    return text_.substr(pos_, prefix.size()) == prefix;
  }
  void SkipPast(std::string_view terminator, const std::string& message) {
    const std::size_t end = text_.find(terminator, pos_);
    if (end == std::string_view::npos) Fail(pos_, message);
    pos_ = end + terminator.size();
  }
  void SkipSpace() {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
  }
  std::string ReadName(std::size_t tag_start) {
    const std::size_t begin = pos_;
    while (pos_ < text_.size() && IsNameChar(text_[pos_])) ++pos_;
    if (pos_ == begin) Fail(tag_start, "a tag without a name");
    return std::string(text_.substr(begin, pos_ - begin));
  }
  // Reads attributes up to the end of the start tag; returns whether the tag is self-closing.
  bool ReadAttributes(std::size_t tag_start, XmlElement* element) {
    while (true) {
      SkipSpace();
      if (pos_ >= text_.size()) Fail(tag_start, "tag <" + element->name + " is never closed");
      if (StartsWith("/>")) {
        pos_ += 2;
        return true;
      }
      if (text_[pos_] == '>') {
        ++pos_;
        return false;
      }
      const std::size_t attribute_start = pos_;
      std::string key = ReadName(tag_start);
      SkipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '=') {
        Fail(attribute_start, "attribute '" + key + "' of <" + element->name + "> has no value");
      }
      ++pos_;
      SkipSpace();
      if (pos_ >= text_.size() || (text_[pos_] != '"' && text_[pos_] != '\'')) {
        Fail(attribute_start, "value of attribute '" + key + "' is not quoted");
      }
      const char quote = text_[pos_++];
      const std::size_t end = text_.find(quote, pos_);
      if (end == std::string_view::npos) {
        Fail(attribute_start, "value of attribute '" + key + "' is never closed");
      }
      const std::string_view raw = text_.substr(pos_, end - pos_);
      if (raw.find('<') != std::string_view::npos) {
        Fail(attribute_start, "value of attribute '" + key + "' contains '<'");
      }
      element->attributes.emplace_back(std::move(key), DecodeEntities(raw));
      pos_ = end + 1;
    }
  }

  std::string_view text_;
  const std::string& file_;
  std::vector<std::size_t> newlines_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<std::string> XmlElement::Attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes) {
    if (k == key) return v;
  }
  return std::nullopt;
}

XmlOutline XmlOutline::Scan(std::string_view text, const std::string& file) {
  XmlOutline outline;
  outline.elements_ = Scanner(text, file).Run();
  return outline;
}

std::vector<int> XmlOutline::ChildrenNamed(int parent, std::string_view name) const {
  std::vector<int> out;
  for (int child : elements_.at(parent).children) {
    if (elements_[child].name == name) out.push_back(child);
  }
  return out;
}

int XmlOutline::FirstChildNamed(int parent, std::string_view name) const {
  for (int child : elements_.at(parent).children) {
    if (elements_[child].name == name) return child;
  }
  return -1;
}

}  // namespace kitchensim::internal
