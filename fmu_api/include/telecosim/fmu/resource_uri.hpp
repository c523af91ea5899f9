#pragma once
/// @file
/// fmuResourceLocation (a URI, FMI 2.0 section 2.1.5) to a filesystem path.

#include <filesystem>
#include <string_view>

namespace telecosim::fmu {

/// Convert a `file:` URI to a local path: accepts `file:///abs/dir`,
/// `file://localhost/abs/dir` and the legacy `file:/abs/dir`; decodes
/// percent-escapes (`%20` -> space, UTF-8 bytes as `%C3%A9`).
/// @throws std::invalid_argument naming the URI if it has another scheme, a
///         remote host, a malformed escape or a relative path.
[[nodiscard]] std::filesystem::path file_uri_to_path(std::string_view uri);

/// The inverse, as an importer builds fmuResourceLocation: `file://` + the
/// absolute path with every byte outside RFC 3986's unreserved set and '/'
/// percent-encoded.
/// @pre `path` is absolute.
[[nodiscard]] std::string path_to_file_uri(const std::filesystem::path& path);

}  // namespace telecosim::fmu
