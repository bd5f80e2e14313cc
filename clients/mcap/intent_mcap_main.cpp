// intent-mcap: look into and repair MCAP recordings.
//   intent-mcap info FILE            one line per channel (topic, schema, messages), then totals
//   intent-mcap repair FILE [OUT]    rewrite a file cut short (kill -9, power loss) with its
//                                    summary; in place unless OUT is given
//   intent-mcap cat FILE TOPIC       a JSON channel's messages, one a line, in file order
//                                    (e.g. /intent/commands | jq)
// Exit status: 0 done, 1 unreadable or corrupt file, 2 bad arguments.

#include <iostream>
#include <map>
#include <string>

#include "intent/mcap/mcap_reader.h"

namespace {

constexpr const char* kUsage =
    "usage: intent-mcap info FILE | intent-mcap repair FILE [OUT] | intent-mcap cat FILE TOPIC\n";

int info(const std::string& path) {
  using namespace intent::recording;
  const McapContents c = readMcap(path);
  std::map<std::uint16_t, std::size_t> counts;
  for (const auto& m : c.messages) ++counts[m.channel_id];
  for (const auto& [id, ch] : c.channels) {
    const auto s = c.schemas.find(ch.schema_id);
    std::cout << ch.topic << "\t" << (s != c.schemas.end() ? s->second.name : "-") << "\t" << ch.message_encoding
              << "\t" << counts[id] << "\n";
  }
  std::cout << "messages " << c.messages.size() << "\nchunks " << c.chunks << "\nmessage_indexes "
            << c.message_indexes << "\nsummary " << (c.has_summary ? "yes" : "no") << "\nchunk_indexes "
            << c.chunk_indexes.size() << "\ntruncated " << (c.truncated ? "yes" : "no") << "\n";
  return 0;
}

int cat(const std::string& path, const std::string& topic) {
  using namespace intent::recording;
  const McapContents c = readMcap(path);
  const Channel* channel = c.channel(topic);
  if (!channel) {
    std::cerr << "intent-mcap: " << path << " has no channel " << topic << "\n";
    return 1;
  }
  if (channel->message_encoding != "json") {
    std::cerr << "intent-mcap: " << topic << " is " << channel->message_encoding << ", not json\n";
    return 1;
  }
  for (const auto& m : c.messages)
    if (m.channel_id == channel->id) {
      std::cout.write(reinterpret_cast<const char*>(m.data.data()), static_cast<std::streamsize>(m.data.size()));
      std::cout << "\n";
    }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string command = argv[1];
  try {
    if (command == "info" && argc == 3) return info(argv[2]);
    if (command == "cat" && argc == 4) return cat(argv[2], argv[3]);
    if (command == "repair" && (argc == 3 || argc == 4)) {
      const std::string out = argc == 4 ? argv[3] : argv[2];
      const auto r = intent::recording::repairMcap(argv[2], out);
      std::cout << "repaired " << out << ": " << r.messages << " messages from " << r.chunks_before << " chunks"
                << (r.was_truncated ? " (the file had been cut short)" : " (the file was complete)") << "\n";
      return 0;
    }
  } catch (const std::exception& e) {
    std::cerr << "intent-mcap: " << e.what() << "\n";
    return 1;
  }
  std::cerr << kUsage;
  return 2;
}
