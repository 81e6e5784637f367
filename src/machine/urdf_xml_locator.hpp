#pragma once
// Line numbers of URDF elements, for error messages: urdfdom reports reasons but no lines.
// Parses the text with TinyXML (which urdfdom uses too) and looks elements up by name.
#include <memory>
#include <string>

namespace stemsim {

class UrdfXmlLocator {
 public:
  /// Throws InputError(file_label, <line>, <element>, "well-formed XML", <parser's reason>)
  /// when the text is not well-formed XML; <element> is the element open where the parser
  /// stopped, e.g. "link[base].collision" (empty if none).
  UrdfXmlLocator(const std::string& file_label, const std::string& xml);
  ~UrdfXmlLocator();

  /// 1-based line of <link name="..."> / <joint name="...">, 0 if not found.
  int link_line(const std::string& link) const;
  int joint_line(const std::string& joint) const;
  /// Line of a joint's child element (e.g. "axis"), else of the joint.
  int joint_child_line(const std::string& joint, const std::string& child) const;
  /// Line of a link's child element (e.g. "inertial"), else of the link.
  int link_child_line(const std::string& link, const std::string& child) const;
  /// Line of the geometry shape (<mesh>, <box>, ...) inside the index-th <collision> or
  /// <visual> (`element`) of a link, else of the link.
  int geometry_line(const std::string& link, const std::string& element, int index) const;

  /// For a parser message that names a link or joint ("[name]" or "'name'" or "\"name\""):
  /// that element's key ("link[name]" / "joint[name]") and line; empty key and 0 if none.
  struct Mention {
    std::string key;
    int line = 0;
  };
  Mention mentioned_element(const std::string& message) const;

 private:
  struct Document;
  std::unique_ptr<Document> doc_;
};

}  // namespace stemsim
