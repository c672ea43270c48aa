// A minimal XML reader for the tests: elements, attributes, text and the five predefined entities; enough to
// read back what io/vtk.cpp writes (VTK XML PolyData and .pvd collections) independently of the writer.
// Not for general XML: no DTDs, CDATA or namespaces. Throws std::runtime_error on malformed input.
#pragma once

#include <cctype>
#include <cstddef>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace demsph::verification {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  ///< the character data directly inside this element (entities decoded)
  std::vector<XmlElement> children;

  /// The attribute `key`; throws if absent.
  const std::string& attr(const std::string& key) const {
    const auto it = attributes.find(key);
    if (it == attributes.end()) throw std::runtime_error("<" + name + ">: no attribute " + key);
    return it->second;
  }
  /// The children called `childName`, in document order.
  std::vector<const XmlElement*> all(std::string_view childName) const {
    std::vector<const XmlElement*> out;
    for (const XmlElement& c : children)
      if (c.name == childName) out.push_back(&c);
    return out;
  }
  /// The one child called `childName`; throws unless there is exactly one.
  const XmlElement& one(std::string_view childName) const {
    const auto found = all(childName);
    if (found.size() != 1) {
      throw std::runtime_error("<" + name + ">: expected one <" + std::string(childName) + ">, found " +
                               std::to_string(found.size()));
    }
    return *found[0];
  }
};

class MiniXmlParser {
 public:
  explicit MiniXmlParser(std::string_view text) : s_(text) {}

  XmlElement parseDocument() {
    skipMisc();
    XmlElement root = parseElement();
    skipMisc();
    if (pos_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("XML: " + what + " at offset " + std::to_string(pos_));
  }
  bool startsWith(std::string_view p) const { return s_.substr(pos_, p.size()) == p; }
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  void skipPast(std::string_view end) {
    const std::size_t at = s_.find(end, pos_);
    if (at == std::string_view::npos) fail("unterminated construct, missing " + std::string(end));
    pos_ = at + end.size();
  }
  /// Whitespace, the XML declaration, processing instructions and comments.
  void skipMisc() {
    for (;;) {
      skipSpace();
      if (startsWith("<?")) {
        skipPast("?>");
      } else if (startsWith("<!--")) {
        skipPast("-->");
      } else {
        return;
      }
    }
  }
  std::string parseName() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_' ||
                                s_[pos_] == '-' || s_[pos_] == '.' || s_[pos_] == ':'))
      ++pos_;
    if (pos_ == start) fail("expected a name");
    return std::string(s_.substr(start, pos_ - start));
  }
  static std::string decode(std::string_view raw) {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      const std::size_t semi = raw.find(';', i);
      if (semi == std::string_view::npos) throw std::runtime_error("XML: unterminated entity");
      const std::string_view e = raw.substr(i + 1, semi - i - 1);
      if (e == "amp")
        out += '&';
      else if (e == "lt")
        out += '<';
      else if (e == "gt")
        out += '>';
      else if (e == "quot")
        out += '"';
      else if (e == "apos")
        out += '\'';
      else
        throw std::runtime_error("XML: unknown entity &" + std::string(e) + ";");
      i = semi;
    }
    return out;
  }
  XmlElement parseElement() {
    if (!startsWith("<")) fail("expected '<'");
    ++pos_;
    XmlElement e;
    e.name = parseName();
    for (;;) {
      skipSpace();
      if (startsWith("/>")) {
        pos_ += 2;
        return e;
      }
      if (startsWith(">")) {
        ++pos_;
        break;
      }
      const std::string key = parseName();
      skipSpace();
      if (!startsWith("=")) fail("expected '=' after attribute " + key);
      ++pos_;
      skipSpace();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\'')) fail("expected a quoted value");
      const char quote = s_[pos_++];
      const std::size_t end = s_.find(quote, pos_);
      if (end == std::string_view::npos) fail("unterminated attribute value");
      if (!e.attributes.emplace(key, decode(s_.substr(pos_, end - pos_))).second)
        fail("repeated attribute " + key);
      pos_ = end + 1;
    }
    for (;;) {
      const std::size_t lt = s_.find('<', pos_);
      if (lt == std::string_view::npos) fail("unterminated element <" + e.name + ">");
      e.text += decode(s_.substr(pos_, lt - pos_));
      pos_ = lt;
      if (startsWith("</")) {
        pos_ += 2;
        if (parseName() != e.name) fail("mismatched closing tag for <" + e.name + ">");
        skipSpace();
        if (!startsWith(">")) fail("expected '>'");
        ++pos_;
        return e;
      }
      if (startsWith("<!--")) {
        skipPast("-->");
        continue;
      }
      e.children.push_back(parseElement());
    }
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

inline XmlElement parseXml(std::string_view text) {
  return MiniXmlParser(text).parseDocument();
}

}  // namespace demsph::verification
