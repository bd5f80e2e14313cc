#pragma once
// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, the zlib one) as MCAP uses it for
// chunks, the data section and the summary. Incremental: crc32Update(crc32Update(0, a), b)
// equals crc32 of a followed by b.

#include <cstddef>
#include <cstdint>
#include <span>

namespace intent::recording {

std::uint32_t crc32Update(std::uint32_t crc, std::span<const std::uint8_t> bytes);

}  // namespace intent::recording
