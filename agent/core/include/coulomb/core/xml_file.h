#pragma once
// Reading coulomb's XML files: every accessor that can fail throws ConfigError naming the
// file and the element's line, so no caller ever falls back to a silent default.
#include <tinyxml2.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coulomb/core/errors.h"

namespace coulomb {

// Configs are small: a larger file is refused before it is read.
constexpr long kMaxXmlFileBytes = 64L << 20;

// Escapes text for an XML attribute value or element body.
std::string xml_escape(const std::string& text);

class XmlFile {
 public:
  static XmlFile load(const std::string& path);
  // The text of a regular file of at most kMaxXmlFileBytes, or ConfigError.
  static std::string read(const std::string& path);
  static XmlFile parse(const std::string& text, const std::string& name);

  const std::string& name() const { return name_; }
  // The root element's name ("" for a document without one): what kind of file this is.
  std::string root_name() const;
  // The root element, checked for its tag and a format="N" attribute with 1 <= N <= max_version.
  const tinyxml2::XMLElement& root(const char* tag, int max_version) const;

  [[noreturn]] void fail(const tinyxml2::XMLElement& at, const std::string& message) const;

  std::string attr(const tinyxml2::XMLElement& e, const char* name) const;
  std::optional<std::string> optional_attr(const tinyxml2::XMLElement& e, const char* name) const;
  double number(const tinyxml2::XMLElement& e, const char* name) const;
  std::optional<double> optional_number(const tinyxml2::XMLElement& e, const char* name) const;
  int integer(const tinyxml2::XMLElement& e, const char* name) const;
  bool boolean(const tinyxml2::XMLElement& e, const char* name) const;
  std::optional<bool> optional_boolean(const tinyxml2::XMLElement& e, const char* name) const;
  // Rejects any attribute not in `allowed`: a misspelt attribute must not be ignored.
  void only_attrs(const tinyxml2::XMLElement& e, const std::vector<const char*>& allowed) const;
  double parse_number(const tinyxml2::XMLElement& e, const char* what, const std::string& text) const;

 private:
  XmlFile(std::string name, std::unique_ptr<tinyxml2::XMLDocument> doc)
      : name_(std::move(name)), doc_(std::move(doc)) {}
  std::string name_;
  std::unique_ptr<tinyxml2::XMLDocument> doc_;
};

}  // namespace coulomb
