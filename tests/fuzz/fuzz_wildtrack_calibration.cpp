// WILDTRACK's calibration pair (OpenCV FileStorage XML): the input is split at the first NUL
// into the extrinsic and the intrinsic file. DataFileError is the expected refusal.
#include "fuzz_input.h"
#include "intent/data/data_file_error.h"
#include "intent/data/wildtrack.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all = intent::fuzz::text(data, size);
  const std::size_t split = all.find('\0');
  intent::fuzz::MemoryInput extrinsic("extr"), intrinsic("intr");
  extrinsic.write(all.substr(0, split));
  intrinsic.write(split == std::string_view::npos ? std::string_view{} : all.substr(split + 1));
  try {
    intent::data::readWildtrackCalibration(extrinsic.path(), intrinsic.path());
  } catch (const intent::data::DataFileError&) {}
  return 0;
}
