#pragma once
// The pages' files under the web root, by URL path. Requests come from
// anyone on the network, so nothing outside the root is ever served: the
// path is percent-decoded once (a NUL or a malformed escape is refused),
// segments "..", "." and hidden names are refused, and the file's canonical
// path (symbolic links resolved) must lie inside the root's.
#include <optional>
#include <string>
#include <string_view>

namespace c3d::classroom {

struct WebFile {
  std::string path;          // the file on disk
  std::string content_type;  // by its extension
};

/// The file for a request target ("/teacher?x=1" is teacher.html, "/" is
/// index.html), or nullopt when there is none or the target is refused.
std::optional<WebFile> resolve_web_file(const std::string& root, std::string_view target);

/// Percent-decoding of a URL component ('+' as space in queries). nullopt
/// for a malformed escape or a NUL.
std::optional<std::string> url_decode(std::string_view s, bool plus_is_space);

/// The value of a query parameter of a target ("/ws?code=A&name=B"), decoded.
std::optional<std::string> query_parameter(std::string_view target, std::string_view name);

}  // namespace c3d::classroom
