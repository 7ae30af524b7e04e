#pragma once
// A small XML well-formedness checker and tree for the tests of SVG output
// (no XML library in the build): one root element, matched tags, quoted
// unique attributes, only the predefined and numeric entity references, no
// raw '<' or '&' in text. Enough to catch what a writer can get wrong; not a
// validating parser (no DTDs, no CDATA).
#include <cctype>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;  // values with references resolved
  std::vector<XmlElement> children;
  std::string text;  // character data directly inside, references resolved

  // Every element below (and including) this one with that name, in document order.
  void collect(const std::string& tag, std::vector<const XmlElement*>& out) const {
    if (name == tag) out.push_back(this);
    for (const auto& c : children) c.collect(tag, out);
  }
  std::vector<const XmlElement*> all(const std::string& tag) const {
    std::vector<const XmlElement*> out;
    collect(tag, out);
    return out;
  }
  std::string attribute(const std::string& key) const {
    const auto it = attributes.find(key);
    return it == attributes.end() ? std::string() : it->second;
  }
};

// Throws std::runtime_error("offset N: what") when `text` is not well formed.
class XmlParser {
 public:
  explicit XmlParser(const std::string& text) : s_(text) {}

  XmlElement document() {
    if (s_.compare(0, 5, "<?xml") == 0) skip_past("?>");
    misc();
    XmlElement root = element();
    misc();
    if (p_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("offset " + std::to_string(p_) + ": " + what);
  }
  bool at(const char* t) const { return s_.compare(p_, std::char_traits<char>::length(t), t) == 0; }
  void skip_past(const char* t) {
    const auto e = s_.find(t, p_);
    if (e == std::string::npos) fail(std::string("no closing ") + t);
    p_ = e + std::char_traits<char>::length(t);
  }
  void spaces() {
    while (p_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[p_]))) ++p_;
  }
  void misc() {  // whitespace and comments around the root
    for (spaces(); at("<!--"); spaces()) skip_past("-->");
  }
  std::string name() {
    const std::size_t b = p_;
    while (p_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[p_])) || s_[p_] == '-' || s_[p_] == '_' ||
                              s_[p_] == ':' || s_[p_] == '.'))
      ++p_;
    if (p_ == b || std::isdigit(static_cast<unsigned char>(s_[b])) || s_[b] == '-') fail("expected a name");
    return s_.substr(b, p_ - b);
  }
  // After '&': one reference, resolved (numeric ones below 128 only: ASCII is all the tests need).
  char reference() {
    const auto e = s_.find(';', p_);
    if (e == std::string::npos) fail("unterminated reference");
    const std::string r = s_.substr(p_, e - p_);
    p_ = e + 1;
    static const std::map<std::string, char> named = {
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    if (const auto it = named.find(r); it != named.end()) return it->second;
    if (r.size() > 1 && r[0] == '#') {
      const long v = r[1] == 'x' ? std::stol(r.substr(2), nullptr, 16) : std::stol(r.substr(1));
      if (v > 0 && v < 128) return static_cast<char>(v);
    }
    fail("unknown reference &" + r + ";");
  }
  std::string quoted() {
    if (p_ >= s_.size() || (s_[p_] != '"' && s_[p_] != '\'')) fail("attribute value not quoted");
    const char q = s_[p_++];
    std::string v;
    while (p_ < s_.size() && s_[p_] != q) {
      if (s_[p_] == '<') fail("'<' in an attribute value");
      v += s_[p_] == '&' ? (++p_, reference()) : s_[p_++];
    }
    if (p_ >= s_.size()) fail("unterminated attribute value");
    ++p_;
    return v;
  }
  XmlElement element() {
    if (!at("<")) fail("expected an element");
    ++p_;
    XmlElement e;
    e.name = name();
    for (;;) {
      const std::size_t before = p_;
      spaces();
      if (at("/>")) {
        p_ += 2;
        return e;
      }
      if (at(">")) {
        ++p_;
        break;
      }
      if (p_ == before) fail("expected a space before an attribute");
      const std::string key = name();
      spaces();
      if (!at("=")) fail("expected '=' after " + key);
      ++p_;
      spaces();
      if (!e.attributes.emplace(key, quoted()).second) fail("attribute " + key + " twice");
    }
    for (;;) {  // content
      if (p_ >= s_.size()) fail("element " + e.name + " not closed");
      if (at("</")) {
        p_ += 2;
        if (name() != e.name) fail("closing tag does not match <" + e.name + ">");
        spaces();
        if (!at(">")) fail("expected '>'");
        ++p_;
        return e;
      }
      if (at("<!--")) {
        skip_past("-->");
      } else if (at("<")) {
        e.children.push_back(element());
      } else if (s_[p_] == '&') {
        ++p_;
        e.text += reference();
      } else {
        e.text += s_[p_++];
      }
    }
  }

  const std::string& s_;
  std::size_t p_ = 0;
};

inline XmlElement parse_xml(const std::string& text) { return XmlParser(text).document(); }
