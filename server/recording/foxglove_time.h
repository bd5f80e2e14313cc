#pragma once
// A site stamp (seconds) as a Foxglove/protobuf Timestamp, rounded to the nanosecond as the MCAP
// log time is, so that a message's own time and its log time agree.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <google/protobuf/timestamp.pb.h>

namespace intent::recording {

inline void setFoxgloveStamp(google::protobuf::Timestamp* t, double stamp_s) {
  const long long ns = std::llround(std::max(0.0, stamp_s) * 1e9);
  t->set_seconds(ns / 1000000000);
  t->set_nanos(static_cast<std::int32_t>(ns % 1000000000));
}

}  // namespace intent::recording
