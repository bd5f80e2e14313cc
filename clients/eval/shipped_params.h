#pragma once
// The inference parameters the project ships, fitted on the five ETH/UCY scenes
// (server/sites/eth_ucy_inference_params.json, `intent-eval fit`): what `intent-eval goals
// --trajectories` scores as the product when no --params is given, so that a held-out data set
// is scored with the model fitted elsewhere, not with the paper's unfitted defaults.

#include <filesystem>
#include <optional>

namespace intent::eval_cli {

// The shipped file, found from this executable's folder upward (build/bin/intent-eval in a
// checkout, or any build tree inside it); nullopt where there is none (an installed binary).
std::optional<std::filesystem::path> shippedParamsFile();

}  // namespace intent::eval_cli
