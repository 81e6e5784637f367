#include "machine/urdf_xml_locator.hpp"

#include <tinyxml.h>

#include <array>
#include <cctype>
#include <cstring>
#include <vector>

#include "core/input_error.hpp"

namespace stemsim {

struct UrdfXmlLocator::Document {
  TiXmlDocument xml;
  const TiXmlElement* robot() const { return xml.RootElement(); }
  const TiXmlElement* named(const char* tag, const std::string& name) const {
    if (robot() == nullptr) return nullptr;
    for (const TiXmlElement* e = robot()->FirstChildElement(tag); e != nullptr;
         e = e->NextSiblingElement(tag)) {
      const char* n = e->Attribute("name");
      if (n != nullptr && name == n) return e;
    }
    return nullptr;
  }
};

namespace {

/// Offset in `text` of TinyXML's 1-based (row, col); TinyXML advances tabs to tab stops.
std::size_t offset_of(const std::string& text, int row, int col, int tab_size) {
  std::size_t i = 0;
  for (int r = 1; r < row && i < text.size(); ++i) r += text[i] == '\n';
  for (int c = 1; c < col && i < text.size() && text[i] != '\n'; ++i)
    c = text[i] == '\t' && tab_size > 0 ? ((c - 1) / tab_size + 1) * tab_size + 1 : c + 1;
  return i;
}

/// "tag" or "tag[name]" of the start tag text `<tag ...`.
std::string element_label(const std::string& tag_text) {
  std::size_t end = 1;
  while (end < tag_text.size() && !std::isspace(static_cast<unsigned char>(tag_text[end])) &&
         tag_text[end] != '>' && tag_text[end] != '/' && tag_text[end] != '<')
    ++end;
  std::string label = tag_text.substr(1, end - 1);
  for (const char quote : {'"', '\''}) {
    const std::size_t at = tag_text.find(std::string(" name=") + quote);
    if (at == std::string::npos) continue;
    const std::size_t open = at + 7, close = tag_text.find(quote, open);
    if (close != std::string::npos) return label + "[" + tag_text.substr(open, close - open) + "]";
  }
  return label;
}

/// The element the parser was inside at `error_offset` (e.g. "link[base].collision"; the
/// <robot> root is left out, as in every other URDF key), from a light scan of the tags before
/// it. Empty when nothing was open.
std::string open_element_path(const std::string& text, std::size_t error_offset) {
  std::vector<std::string> open;  // labels
  std::size_t p = 0;
  while ((p = text.find('<', p)) != std::string::npos && p < error_offset) {
    auto skip_to = [&](const char* terminator) {
      const std::size_t e = text.find(terminator, p);
      p = e == std::string::npos ? text.size() : e + std::strlen(terminator);
    };
    if (text.compare(p, 4, "<!--") == 0) { skip_to("-->"); continue; }
    if (text.compare(p, 9, "<![CDATA[") == 0) { skip_to("]]>"); continue; }
    if (text.compare(p, 2, "<?") == 0) { skip_to("?>"); continue; }
    if (text.compare(p, 2, "<!") == 0) { skip_to(">"); continue; }
    const std::size_t close = text.find('>', p + 1);
    const std::string tag = text.substr(p, close == std::string::npos ? std::string::npos
                                                                       : close + 1 - p);
    if (close == std::string::npos || close >= error_offset) {
      if (tag.size() > 1 && tag[1] != '/') open.push_back(element_label(tag));  // the bad tag
      break;
    }
    p = close + 1;
    if (tag[1] == '/') {
      const std::string name = element_label("<" + tag.substr(2));
      if (open.empty() || open.back().substr(0, open.back().find('[')) != name) break;  // mismatch
      open.pop_back();
    } else if (tag[tag.size() - 2] != '/') {
      open.push_back(element_label(tag));
    }
  }
  std::string path;
  for (std::size_t i = 0; i < open.size(); ++i) {
    if (i == 0 && open.size() > 1 && open[0].rfind("robot", 0) == 0) continue;
    path += (path.empty() ? "" : ".") + open[i];
  }
  return path;
}

}  // namespace

UrdfXmlLocator::UrdfXmlLocator(const std::string& file_label, const std::string& xml)
    : doc_(std::make_unique<Document>()) {
  doc_->xml.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc_->xml.Error()) {
    // The key names the element the parser was inside (TinyXML gives only row and column).
    const std::size_t at =
        offset_of(xml, doc_->xml.ErrorRow(), doc_->xml.ErrorCol(), doc_->xml.TabSize());
    throw InputError(file_label, doc_->xml.ErrorRow(), open_element_path(xml, at),
                     "well-formed XML", doc_->xml.ErrorDesc());
  }
}

UrdfXmlLocator::~UrdfXmlLocator() = default;

int UrdfXmlLocator::link_line(const std::string& link) const {
  const TiXmlElement* e = doc_->named("link", link);
  return e != nullptr ? e->Row() : 0;
}

int UrdfXmlLocator::joint_line(const std::string& joint) const {
  const TiXmlElement* e = doc_->named("joint", joint);
  return e != nullptr ? e->Row() : 0;
}

int UrdfXmlLocator::joint_child_line(const std::string& joint, const std::string& child) const {
  const TiXmlElement* e = doc_->named("joint", joint);
  if (e == nullptr) return 0;
  const TiXmlElement* c = e->FirstChildElement(child.c_str());
  return c != nullptr ? c->Row() : e->Row();
}

int UrdfXmlLocator::link_child_line(const std::string& link, const std::string& child) const {
  const TiXmlElement* e = doc_->named("link", link);
  if (e == nullptr) return 0;
  const TiXmlElement* c = e->FirstChildElement(child.c_str());
  return c != nullptr ? c->Row() : e->Row();
}

int UrdfXmlLocator::geometry_line(const std::string& link, const std::string& element,
                                  int index) const {
  const TiXmlElement* l = doc_->named("link", link);
  if (l == nullptr) return 0;
  const TiXmlElement* e = l->FirstChildElement(element.c_str());
  for (int i = 0; i < index && e != nullptr; ++i) e = e->NextSiblingElement(element.c_str());
  if (e == nullptr) return l->Row();
  const TiXmlElement* geometry = e->FirstChildElement("geometry");
  if (geometry == nullptr) return e->Row();
  const TiXmlElement* shape = geometry->FirstChildElement();
  return shape != nullptr ? shape->Row() : geometry->Row();
}

UrdfXmlLocator::Mention UrdfXmlLocator::mentioned_element(const std::string& message) const {
  if (doc_->robot() == nullptr) return {};
  for (const char* tag : {"joint", "link"}) {
    for (const TiXmlElement* e = doc_->robot()->FirstChildElement(tag); e != nullptr;
         e = e->NextSiblingElement(tag)) {
      const char* n = e->Attribute("name");
      if (n == nullptr || *n == '\0') continue;
      const std::string name = n;
      for (const auto& [open, close] :
           std::array<std::pair<char, char>, 3>{{{'[', ']'}, {'\'', '\''}, {'"', '"'}}}) {
        if (message.find(open + name + close) != std::string::npos)
          return {std::string(tag) + "[" + name + "]", e->Row()};
      }
    }
  }
  return {};
}

}  // namespace stemsim
