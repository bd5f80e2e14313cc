#include "http/static_files.h"

#include <filesystem>
#include <fstream>
#include <iterator>

namespace intent::server {

namespace {

std::string contentType(const std::filesystem::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json" || ext == ".map") return "application/json";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".wasm") return "application/wasm";
  return "application/octet-stream";
}

bool safe(std::string_view path) {
  if (path.empty() || path.front() != '/' || path.find('\0') != std::string_view::npos) return false;
  std::size_t start = 1;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string_view part = path.substr(start, end - start);
    if (!part.empty() && part.front() == '.') return false;  // "..", ".git", dot-files
    if (part.find('\\') != std::string_view::npos || part.find('%') != std::string_view::npos) return false;
    start = end + 1;
  }
  // Dev files stay private: package manifests and the Node test tree.
  return !path.starts_with("/package") && !path.starts_with("/node_modules/.");
}

}  // namespace

std::optional<Reply> serveStatic(const std::string& root, std::string_view path) {
  if (root.empty() || !safe(path)) return std::nullopt;
  std::string rel(path.substr(1));
  if (rel.empty() || rel.back() == '/') rel += "index.html";
  std::filesystem::path file = std::filesystem::path(root) / rel;
  std::error_code ec;
  // npm packages written for bundlers import "./module" without its extension; resolve it
  // as a bundler would, so that they load through the page's import map unchanged.
  if (!std::filesystem::is_regular_file(file, ec) && path.starts_with("/node_modules/") && !file.has_extension())
    file += ".js";
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reply r{200, contentType(file), std::make_shared<const std::string>(std::move(body)), {}};
  r.headers.emplace_back("Cache-Control", "no-cache");
  return r;
}

}  // namespace intent::server
