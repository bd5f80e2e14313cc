#pragma once
// A GoogleTest fixture with one real Cyclone participant on the loopback configuration; the
// test skips, saying why, where DDS cannot start (CYCLONEDDS_URI unset, no usable interface).

#include <gtest/gtest.h>

#include <cstdlib>

#include "intent/dds/dds_entity.h"

namespace intent::dds_test {

class ParticipantTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::getenv("CYCLONEDDS_URI")) GTEST_SKIP() << "CYCLONEDDS_URI is not set (tests/dds/cyclonedds-loopback.xml)";
    try {
      participant_ = dds::createParticipant();
    } catch (const dds::DdsError& e) {
      GTEST_SKIP() << "DDS cannot start here: " << e.what();
    }
  }
  dds::Entity participant_;
};

}  // namespace intent::dds_test
