#include "coulomb/core/xml_file.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <sys/stat.h>

namespace coulomb {
namespace {

[[noreturn]] void throw_parse_error(const std::string& name, const tinyxml2::XMLDocument& doc,
                                    tinyxml2::XMLError err) {
  if (err == tinyxml2::XML_ERROR_FILE_NOT_FOUND || err == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
      err == tinyxml2::XML_ERROR_FILE_READ_ERROR)
    throw ConfigError(name, 0, std::string("cannot read: ") + std::strerror(errno));
  // "XML_ERROR_MISMATCHED_ELEMENT" -> "mismatched element", plus tinyxml2's detail.
  std::string what = tinyxml2::XMLDocument::ErrorIDToName(err);
  if (what.rfind("XML_ERROR_", 0) == 0) what = what.substr(10);
  for (char& c : what) c = c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const std::string full = doc.ErrorStr() != nullptr ? doc.ErrorStr() : "";
  if (const auto colon = full.find(": ", full.find("Line number=")); colon != std::string::npos && full.find("Line number=") != std::string::npos)
    what += " (" + full.substr(colon + 2) + ")";
  throw ConfigError(name, doc.ErrorLineNum(), "malformed XML: " + what);
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

// tinyxml2 skips a DOCTYPE and leaves its entities unexpanded, so a file with one would mean
// something else to every other XML reader: coulomb's files are plain XML 1.0, without DTDs.
void refuse_doctype(const std::string& name, const tinyxml2::XMLDocument& doc) {
  for (const tinyxml2::XMLNode* n = doc.FirstChild(); n != nullptr; n = n->NextSibling())
    if (const tinyxml2::XMLUnknown* u = n->ToUnknown(); u != nullptr && std::strncmp(u->Value(), "DOCTYPE", 7) == 0)
      throw ConfigError(name, u->GetLineNum(), "a DOCTYPE (DTD) is not allowed: coulomb files are plain XML 1.0");
}

}  // namespace

std::string XmlFile::read(const std::string& path) {
  // Only a regular file of sane size is read: a FIFO would block the reader forever, a
  // directory or a device is not a config.
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw ConfigError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) throw ConfigError(path, 0, "not a regular file");
  if (st.st_size > kMaxXmlFileBytes)
    throw ConfigError(path, 0, "larger than " + std::to_string(kMaxXmlFileBytes >> 20) + " MiB: not a config file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int why = errno;  // saved at once: the stream does not promise to keep it
    throw ConfigError(path, 0, std::string("cannot read: ") + (why != 0 ? std::strerror(why) : "the file cannot be opened"));
  }
  std::string text;
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    // It may have grown since stat(): the bound holds for what is read.
    if (text.size() > static_cast<std::size_t>(kMaxXmlFileBytes))
      throw ConfigError(path, 0, "larger than " + std::to_string(kMaxXmlFileBytes >> 20) + " MiB: not a config file");
  }
  if (in.bad()) throw ConfigError(path, 0, "cannot read: an input error in the middle of the file");
  return text;
}

XmlFile XmlFile::load(const std::string& path) { return parse(read(path), path); }

XmlFile XmlFile::parse(const std::string& text, const std::string& name) {
  auto doc = std::make_unique<tinyxml2::XMLDocument>();
  const auto err = doc->Parse(text.c_str(), text.size());
  if (err != tinyxml2::XML_SUCCESS) throw_parse_error(name, *doc, err);
  refuse_doctype(name, *doc);
  return XmlFile(name, std::move(doc));
}

std::string XmlFile::root_name() const {
  const tinyxml2::XMLElement* r = doc_->RootElement();
  return r != nullptr ? r->Name() : "";
}

void XmlFile::fail(const tinyxml2::XMLElement& at, const std::string& message) const {
  throw ConfigError(name_, at.GetLineNum(), message);
}

const tinyxml2::XMLElement& XmlFile::root(const char* tag, int max_version) const {
  const tinyxml2::XMLElement* r = doc_->RootElement();
  if (r == nullptr) throw ConfigError(name_, 1, std::string("empty document, expected <") + tag + ">");
  if (std::strcmp(r->Name(), tag) != 0)
    fail(*r, std::string("root element is <") + r->Name() + ">, expected <" + tag + ">");
  // tinyxml2 reads a second top-level element too; XML allows one, and it would be ignored.
  if (const tinyxml2::XMLElement* second = r->NextSiblingElement())
    fail(*second, std::string("a second root element <") + second->Name() + ">: the file holds one <" + tag + ">");
  if (r->Attribute("format") == nullptr) fail(*r, std::string("<") + tag + "> has no format=\"N\" version");
  const int version = integer(*r, "format");
  if (version < 1 || version > max_version)
    fail(*r, "format version " + std::to_string(version) + " is not supported (this build reads 1.." +
                 std::to_string(max_version) + ")");
  return *r;
}

std::string XmlFile::attr(const tinyxml2::XMLElement& e, const char* name) const {
  const char* v = e.Attribute(name);
  if (v == nullptr) fail(e, std::string("<") + e.Name() + "> is missing attribute '" + name + "'");
  return v;
}

std::optional<std::string> XmlFile::optional_attr(const tinyxml2::XMLElement& e, const char* name) const {
  const char* v = e.Attribute(name);
  if (v == nullptr) return std::nullopt;
  return std::string(v);
}

double XmlFile::parse_number(const tinyxml2::XMLElement& e, const char* what, const std::string& text) const {
  // Decimal notation only: strtod also reads hexadecimal ("0x10").
  if (text.find_first_of("xX") != std::string::npos)
    fail(e, std::string("'") + what + "' is not a number: \"" + text + "\"");
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  const bool converted = end != begin;  // a blank value is not 0
  while (end != nullptr && *end == ' ') ++end;
  // Out of range is an overflow or an underflow to 0 ("1e-400"); a subnormal that coulomb
  // wrote itself (5e-324) reads back exactly.
  const bool lost = errno == ERANGE && (v == 0.0 || !std::isfinite(v));
  if (!converted || *end != '\0' || lost)
    fail(e, std::string("'") + what + "' is not a number: \"" + text + "\"");
  if (!std::isfinite(v)) fail(e, std::string("'") + what + "' must be finite, got \"" + text + "\"");
  return v;
}

double XmlFile::number(const tinyxml2::XMLElement& e, const char* name) const {
  return parse_number(e, name, attr(e, name));
}

std::optional<double> XmlFile::optional_number(const tinyxml2::XMLElement& e, const char* name) const {
  if (e.Attribute(name) == nullptr) return std::nullopt;
  return number(e, name);
}

int XmlFile::integer(const tinyxml2::XMLElement& e, const char* name) const {
  const std::string text = attr(e, name);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || v < -1000000000L || v > 1000000000L)
    fail(e, std::string("'") + name + "' is not an integer: \"" + text + "\"");
  return static_cast<int>(v);
}

bool XmlFile::boolean(const tinyxml2::XMLElement& e, const char* name) const {
  const std::string text = attr(e, name);
  if (text == "true" || text == "on" || text == "1") return true;
  if (text == "false" || text == "off" || text == "0") return false;
  fail(e, std::string("'") + name + "' must be true/false, got \"" + text + "\"");
}

std::optional<bool> XmlFile::optional_boolean(const tinyxml2::XMLElement& e, const char* name) const {
  if (e.Attribute(name) == nullptr) return std::nullopt;
  return boolean(e, name);
}

void XmlFile::only_attrs(const tinyxml2::XMLElement& e, const std::vector<const char*>& allowed) const {
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    bool known = false;
    for (const char* name : allowed) known = known || std::strcmp(a->Name(), name) == 0;
    if (!known) fail(e, std::string("<") + e.Name() + "> has unknown attribute '" + a->Name() + "'");
  }
}

}  // namespace coulomb
