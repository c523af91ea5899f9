#include "telecosim/fmu/resource_uri.hpp"

#include <gtest/gtest.h>

namespace telecosim::fmu {
namespace {

TEST(ResourceUri, AcceptsTheThreeFileForms) {
  EXPECT_EQ(file_uri_to_path("file:///tmp/a/resources"), "/tmp/a/resources");
  EXPECT_EQ(file_uri_to_path("file://localhost/tmp/a"), "/tmp/a");
  EXPECT_EQ(file_uri_to_path("file:/tmp/a"), "/tmp/a");
}

TEST(ResourceUri, DecodesSpacesAndUtf8) {
  EXPECT_EQ(file_uri_to_path("file:///tmp/my%20dir/caf%C3%A9"), "/tmp/my dir/caf\xC3\xA9");
}

TEST(ResourceUri, RoundTripsAnyPath) {
  const std::filesystem::path p = "/tmp/odd name/%/é/#?";
  const std::string uri = path_to_file_uri(p);
  EXPECT_EQ(uri, "file:///tmp/odd%20name/%25/%C3%A9/%23%3F");
  EXPECT_EQ(file_uri_to_path(uri), p);
}

TEST(ResourceUri, RejectsWhatIsNotALocalAbsolutePath) {
  EXPECT_THROW((void)file_uri_to_path("http://example.org/x"), std::invalid_argument);
  EXPECT_THROW((void)file_uri_to_path("file://remote-host/x"), std::invalid_argument);
  EXPECT_THROW((void)file_uri_to_path("file:relative/x"), std::invalid_argument);
  EXPECT_THROW((void)file_uri_to_path("file:///x%2"), std::invalid_argument);
  EXPECT_THROW((void)file_uri_to_path("file:///x%zz"), std::invalid_argument);
  try {
    (void)file_uri_to_path("ftp://x");
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ftp://x"), std::string::npos);
  }
}

}  // namespace
}  // namespace telecosim::fmu
