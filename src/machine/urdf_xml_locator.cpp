#include "machine/urdf_xml_locator.hpp"

#include <tinyxml.h>

#include <array>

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

UrdfXmlLocator::UrdfXmlLocator(const std::string& file_label, const std::string& xml)
    : doc_(std::make_unique<Document>()) {
  doc_->xml.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc_->xml.Error())
    throw InputError(file_label, doc_->xml.ErrorRow(), "", "well-formed XML",
                     doc_->xml.ErrorDesc());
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
