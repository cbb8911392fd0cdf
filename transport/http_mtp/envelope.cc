#include "transport/http_mtp/envelope.h"

#include <charconv>

#include "core/error.h"
#include "core/markup.h"

namespace coral::transport::http_mtp {
namespace {

struct Node {
  std::string name;
  std::string text;
  std::vector<Node> children;
  const Node* child(std::string_view n) const {
    for (const auto& c : children)
      if (c.name == n) return &c;
    return nullptr;
  }
};

constexpr int kMaxDepth = 32;

class XmlReader {
 public:
  explicit XmlReader(std::string_view in) : in_(in) {}

  Node document() {
    skip_misc();
    if (!starts("<")) fail("expected the root element");
    Node root = element(0);
    skip_misc();
    if (pos_ != in_.size()) fail("text after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw core::Error("envelope XML: " + what + " at byte " + std::to_string(pos_));
  }
  bool starts(std::string_view s) const { return in_.substr(pos_, s.size()) == s; }
  void skip_space() {
    while (pos_ < in_.size() &&
           (in_[pos_] == ' ' || in_[pos_] == '\n' || in_[pos_] == '\r' || in_[pos_] == '\t'))
      ++pos_;
  }
  void skip_until(std::string_view end) {
    size_t at = in_.find(end, pos_);
    if (at == std::string_view::npos)
      fail("unterminated \"" + std::string(in_.substr(pos_, 4)) + "\"");
    pos_ = at + end.size();
  }
  void skip_misc() {
    for (;;) {
      skip_space();
      if (starts("<?"))
        skip_until("?>");
      else if (starts("<!--"))
        skip_until("-->");
      else
        return;
    }
  }
  std::string name() {
    size_t start = pos_;
    while (pos_ < in_.size() &&
           (std::isalnum(static_cast<unsigned char>(in_[pos_])) || in_[pos_] == '-' ||
            in_[pos_] == '_' || in_[pos_] == ':' || in_[pos_] == '.'))
      ++pos_;
    if (pos_ == start) fail("expected a name");
    return std::string(in_.substr(start, pos_ - start));
  }
  void text_into(std::string& out, char stop) {
    while (pos_ < in_.size() && in_[pos_] != stop) {
      if (in_[pos_] == '&') {
        size_t semi = in_.find(';', pos_);
        if (semi == std::string_view::npos || semi - pos_ > 8) fail("bad entity");
        std::string_view e = in_.substr(pos_ + 1, semi - pos_ - 1);
        if (e == "lt")
          out += '<';
        else if (e == "gt")
          out += '>';
        else if (e == "amp")
          out += '&';
        else if (e == "quot")
          out += '"';
        else if (e == "apos")
          out += '\'';
        else
          fail("unknown entity &" + std::string(e) + ";");
        pos_ = semi + 1;
      } else {
        out += in_[pos_++];
      }
    }
  }
  Node element(int depth) {
    if (depth > kMaxDepth) fail("elements nested too deeply");
    ++pos_;  // '<'
    Node node;
    node.name = name();
    for (;;) {  // Attributes are read and ignored.
      skip_space();
      if (starts("/>")) {
        pos_ += 2;
        return node;
      }
      if (starts(">")) {
        ++pos_;
        break;
      }
      name();
      skip_space();
      if (!starts("=")) fail("expected '=' after an attribute name");
      ++pos_;
      skip_space();
      if (pos_ >= in_.size() || (in_[pos_] != '"' && in_[pos_] != '\''))
        fail("expected a quoted value");
      char quote = in_[pos_++];
      std::string ignored;
      text_into(ignored, quote);
      if (pos_ >= in_.size()) fail("unterminated attribute value");
      ++pos_;
    }
    for (;;) {
      if (pos_ >= in_.size()) fail("missing </" + node.name + ">");
      if (starts("</")) {
        pos_ += 2;
        std::string end = name();
        if (end != node.name) fail("</" + end + "> closes <" + node.name + ">");
        skip_space();
        if (!starts(">")) fail("expected '>'");
        ++pos_;
        return node;
      }
      if (starts("<!--")) {
        skip_until("-->");
      } else if (starts("<![CDATA[")) {
        pos_ += 9;
        size_t end = in_.find("]]>", pos_);
        if (end == std::string_view::npos) fail("unterminated CDATA");
        node.text += in_.substr(pos_, end - pos_);
        pos_ = end + 3;
      } else if (starts("<")) {
        node.children.push_back(element(depth + 1));
      } else {
        text_into(node.text, '<');
      }
    }
  }

  std::string_view in_;
  size_t pos_ = 0;
};

std::string trim(std::string_view s) {
  size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  size_t b = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(a, b - a + 1));
}

acl::AgentId aid_of(const Node& node) {
  acl::AgentId aid;
  const Node* name = node.child("name");
  if (!name || trim(name->text).empty())
    throw core::Error("envelope XML: <agent-identifier> without <name>");
  aid.name = trim(name->text);
  if (const Node* addresses = node.child("addresses"))
    for (const auto& url : addresses->children)
      if (url.name == "url") aid.addresses.push_back(trim(url.text));
  if (const Node* resolvers = node.child("resolvers"))
    for (const auto& r : resolvers->children)
      if (r.name == "agent-identifier") aid.resolvers.push_back(aid_of(r));
  return aid;
}

std::vector<acl::AgentId> aids_in(const Node& node) {
  std::vector<acl::AgentId> aids;
  for (const auto& c : node.children)
    if (c.name == "agent-identifier") aids.push_back(aid_of(c));
  return aids;
}

using core::escape_markup;

void write_aid(const acl::AgentId& aid, std::string& out) {
  out += "<agent-identifier><name>" + escape_markup(aid.name) + "</name>";
  if (!aid.addresses.empty()) {
    out += "<addresses>";
    for (const auto& url : aid.addresses) out += "<url>" + escape_markup(url) + "</url>";
    out += "</addresses>";
  }
  if (!aid.resolvers.empty()) {
    out += "<resolvers>";
    for (const auto& r : aid.resolvers) write_aid(r, out);
    out += "</resolvers>";
  }
  out += "</agent-identifier>";
}

}  // namespace

std::string envelope_to_xml(const Envelope& e) {
  std::string out = "<?xml version=\"1.0\"?>\n<envelope><params index=\"1\">";
  if (!e.to.empty()) {
    out += "<to>";
    for (const auto& aid : e.to) write_aid(aid, out);
    out += "</to>";
  }
  if (e.from) {
    out += "<from>";
    write_aid(*e.from, out);
    out += "</from>";
  }
  if (!e.comments.empty()) out += "<comments>" + escape_markup(e.comments) + "</comments>";
  out += "<acl-representation>" + escape_markup(e.acl_representation) + "</acl-representation>";
  if (e.payload_length)
    out += "<payload-length>" + std::to_string(*e.payload_length) + "</payload-length>";
  if (!e.payload_encoding.empty())
    out += "<payload-encoding>" + escape_markup(e.payload_encoding) + "</payload-encoding>";
  if (!e.date.empty()) out += "<date>" + escape_markup(e.date) + "</date>";
  if (!e.intended_receivers.empty()) {
    out += "<intended-receiver>";
    for (const auto& aid : e.intended_receivers) write_aid(aid, out);
    out += "</intended-receiver>";
  }
  out += "</params></envelope>";
  return out;
}

Envelope parse_envelope(std::string_view xml) {
  Node root = XmlReader(xml).document();
  if (root.name != "envelope")
    throw core::Error("envelope XML: the root element is <" + root.name + ">, not <envelope>");
  Envelope e;
  bool any_params = false;
  for (const auto& params : root.children) {
    if (params.name != "params") continue;
    any_params = true;
    for (const auto& slot : params.children) {  // Later params override earlier ones.
      if (slot.name == "to")
        e.to = aids_in(slot);
      else if (slot.name == "from") {
        auto aids = aids_in(slot);
        if (aids.size() != 1) throw core::Error("envelope XML: <from> needs one agent-identifier");
        e.from = aids.front();
      } else if (slot.name == "comments")
        e.comments = slot.text;
      else if (slot.name == "acl-representation")
        e.acl_representation = trim(slot.text);
      else if (slot.name == "payload-encoding")
        e.payload_encoding = trim(slot.text);
      else if (slot.name == "date")
        e.date = trim(slot.text);
      else if (slot.name == "intended-receiver")
        e.intended_receivers = aids_in(slot);
      else if (slot.name == "payload-length") {
        std::string t = trim(slot.text);
        size_t n = 0;
        auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
        if (t.empty() || ec != std::errc() || p != t.data() + t.size())
          throw core::Error("envelope XML: <payload-length> \"" + t + "\" is not a byte count");
        e.payload_length = n;
      }
    }
  }
  if (!any_params) throw core::Error("envelope XML: <envelope> has no <params>");
  if (e.to.empty()) throw core::Error("envelope XML: no receiver in <to>");
  if (e.acl_representation.empty()) throw core::Error("envelope XML: no <acl-representation>");
  return e;
}

}  // namespace coral::transport::http_mtp
