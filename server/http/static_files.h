#pragma once
// The dashboard's files (web/) served read-only under /: index.html for /, a content type by
// extension, nothing outside the root (no "..", no dot-files, no node_modules except the
// packages the page imports through its import map).

#include <optional>
#include <string>
#include <string_view>

#include "http/reply.h"

namespace intent::server {

// nullopt when path names no file under root (the caller answers 404).
std::optional<Reply> serveStatic(const std::string& root, std::string_view path);

}  // namespace intent::server
