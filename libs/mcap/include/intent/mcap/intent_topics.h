#pragma once
// The project's own channels in an intentd recording (their contents: server/recording/
// session_record.h). Here, beside the container, so that tools reading a recording
// (intent-eval --mcap, intent-mcap) name them without linking the pipeline.

namespace intent::recording {

inline constexpr const char* kSiteTopic = "/intent/site";
inline constexpr const char* kInputsTopic = "/intent/inputs";
inline constexpr const char* kSnapshotTopic = "/intent/snapshot";
inline constexpr const char* kCommandsTopic = "/intent/commands";

}  // namespace intent::recording
