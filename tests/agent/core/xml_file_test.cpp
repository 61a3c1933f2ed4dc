#include "coulomb/core/xml_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <sys/stat.h>
#include <unistd.h>

namespace coulomb {
namespace {

using ::testing::HasSubstr;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(XmlFile, MalformedXmlNamesFileAndLine) {
  EXPECT_THAT(error_of([] { XmlFile::parse("<a format=\"1\">\n<b>\n</a>", "x.xml"); }), HasSubstr("x.xml:2: malformed XML: mismatched element"));
}

TEST(XmlFile, AFileThatCannotBeReadIsNamedWithWhyNotCalledMalformed) {
  EXPECT_EQ(error_of([] { XmlFile::load("/nonexistent/file.xml"); }),
            "/nonexistent/file.xml: cannot open: No such file or directory");
  EXPECT_EQ(error_of([] { XmlFile::load("/tmp"); }), "/tmp: not a regular file");
  // A FIFO is refused at once instead of blocking the reader until someone writes to it.
  const std::string fifo = "/tmp/coulomb-xml-fifo-" + std::to_string(::getpid());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of([&] { XmlFile::load(fifo); }), fifo + ": not a regular file");
  ::unlink(fifo.c_str());
}

TEST(XmlFile, RootMustCarryASupportedFormatVersion) {
  const XmlFile ok = XmlFile::parse("<team format=\"1\"/>", "t.xml");
  EXPECT_STREQ(ok.root("team", 1).Name(), "team");
  EXPECT_THAT(error_of([] { XmlFile::parse("<team/>", "t.xml").root("team", 1); }), HasSubstr("has no format"));
  EXPECT_THAT(error_of([] { XmlFile::parse("<team format=\"2\"/>", "t.xml").root("team", 1); }),
              HasSubstr("format version 2 is not supported"));
  EXPECT_THAT(error_of([] { XmlFile::parse("<tree format=\"1\"/>", "t.xml").root("team", 1); }),
              HasSubstr("root element is <tree>, expected <team>"));
}

TEST(XmlFile, NumbersMustBeFiniteNumbers) {
  const XmlFile f = XmlFile::parse("<r format=\"1\">\n<e a=\"1.5\" b=\"x\" c=\"nan\" d=\"inf\" e=\"2 3\"/></r>", "n.xml");
  const auto& e = *f.root("r", 1).FirstChildElement();
  EXPECT_EQ(f.number(e, "a"), 1.5);
  EXPECT_THAT(error_of([&] { f.number(e, "b"); }), HasSubstr("n.xml:2: 'b' is not a number"));
  EXPECT_THAT(error_of([&] { f.number(e, "c"); }), HasSubstr("'c' must be finite"));
  EXPECT_THAT(error_of([&] { f.number(e, "d"); }), HasSubstr("'d' must be finite"));
  EXPECT_THAT(error_of([&] { f.number(e, "e"); }), HasSubstr("'e' is not a number"));
  EXPECT_THAT(error_of([&] { f.number(e, "z"); }), HasSubstr("<e> is missing attribute 'z'"));
  EXPECT_FALSE(f.optional_number(e, "z").has_value());
}

TEST(XmlFile, OnlyDecimalNumbersInRangeAreNumbers) {
  const XmlFile f = XmlFile::parse("<r format=\"1\"><e a=\" \" b=\"0x10\" c=\"1e-400\" d=\"1e308\" g=\" -2.5e1 \" s=\"5e-324\"/></r>", "n.xml");
  const auto& e = *f.root("r", 1).FirstChildElement();
  EXPECT_THAT(error_of([&] { f.number(e, "a"); }), HasSubstr("'a' is not a number"));  // blank is not 0
  EXPECT_THAT(error_of([&] { f.number(e, "b"); }), HasSubstr("'b' is not a number: \"0x10\""));
  EXPECT_THAT(error_of([&] { f.number(e, "c"); }), HasSubstr("'c' is not a number"));  // underflows to 0
  EXPECT_EQ(f.number(e, "d"), 1e308);
  EXPECT_EQ(f.number(e, "g"), -25.0);
  EXPECT_EQ(f.number(e, "s"), std::numeric_limits<double>::denorm_min());  // subnormal, written exactly
}

TEST(XmlFile, ADocumentTypeDeclarationIsRefused) {
  // tinyxml2 would skip it and leave "&b;" as text: the file would read differently elsewhere.
  const std::string laughs = "<?xml version=\"1.0\"?>\n<!DOCTYPE r [<!ENTITY a \"aaaa\"><!ENTITY b \"&a;&a;\">]>\n<r format=\"1\">&b;</r>";
  EXPECT_THAT(error_of([&] { XmlFile::parse(laughs, "d.xml"); }), HasSubstr("d.xml:2: a DOCTYPE (DTD) is not allowed"));
}

TEST(XmlFile, ASecondRootElementIsRejectedNotIgnored) {
  EXPECT_THAT(error_of([] { XmlFile::parse("<team format=\"1\"/>\n<team format=\"1\"/>", "t.xml").root("team", 1); }),
              HasSubstr("t.xml:2: a second root element <team>"));
}

TEST(XmlFile, UnknownAttributesAreRejected) {
  const XmlFile f = XmlFile::parse("<r format=\"1\" nmae=\"x\"/>", "u.xml");
  EXPECT_THAT(error_of([&] { f.only_attrs(f.root("r", 1), {"format", "name"}); }),
              HasSubstr("u.xml:1: <r> has unknown attribute 'nmae'"));
}

}  // namespace
}  // namespace coulomb
