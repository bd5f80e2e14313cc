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

#include "intent/cli/cli.h"
#include "intent/mcap/mcap_reader.h"

namespace {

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
  std::cout << "messages " << c.messages.size() << "\nchunks " << c.chunks << "\nmessage_indexes " << c.message_indexes
            << "\nsummary " << (c.has_summary ? "yes" : "no") << "\nchunk_indexes " << c.chunk_indexes.size()
            << "\ntruncated " << (c.truncated ? "yes" : "no") << "\n";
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
  CLI::App app{"intent-mcap: look into and repair MCAP recordings.", "intent-mcap"};
  app.require_subcommand(1);
  std::string file, topic, out;
  auto* info_cmd = app.add_subcommand("info", "one line per channel (topic, schema, encoding, messages), then totals");
  info_cmd->add_option("FILE", file, "the recording")->required();
  auto* repair_cmd = app.add_subcommand("repair", "rewrite a file cut short (kill -9, power loss) with its summary");
  repair_cmd->add_option("FILE", file, "the recording")->required();
  repair_cmd->add_option("OUT", out, "where to write it (default: in place)");
  auto* cat_cmd = app.add_subcommand("cat", "a JSON channel's messages, one a line, in file order");
  cat_cmd->add_option("FILE", file, "the recording")->required();
  cat_cmd->add_option("TOPIC", topic, "the channel, e.g. /intent/commands")->required();
  if (const auto exit_code = intent::cli::parse(app, argc, argv)) return *exit_code;
  try {
    if (*info_cmd) return info(file);
    if (*cat_cmd) return cat(file, topic);
    if (out.empty()) out = file;
    const auto r = intent::recording::repairMcap(file, out);
    std::cout << "repaired " << out << ": " << r.messages << " messages from " << r.chunks_before << " chunks"
              << (r.was_truncated ? " (the file had been cut short)" : " (the file was complete)") << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "intent-mcap: " << e.what() << "\n";
    return 1;
  }
}
