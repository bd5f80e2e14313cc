#include "shipped_params.h"

#include <system_error>

namespace intent::eval_cli {

std::optional<std::filesystem::path> shippedParamsFile() {
  std::error_code error;
  std::filesystem::path dir = std::filesystem::read_symlink("/proc/self/exe", error).parent_path();
  if (error) return std::nullopt;
  // A build tree sits at most a few folders below the checkout (build/bin, build/asan/bin).
  for (int up = 0; up < 5 && !dir.empty(); ++up, dir = dir.parent_path()) {
    const auto candidate = dir / "server" / "sites" / "eth_ucy_inference_params.json";
    if (std::filesystem::is_regular_file(candidate, error)) return candidate;
    if (dir == dir.parent_path()) break;
  }
  return std::nullopt;
}

}  // namespace intent::eval_cli
