// Specification of the interruption handler: the first SIGINT or SIGTERM only asks, a second ends
// the process, and a hold (SignalsHeldBack) lets a few renames finish first. Each case that sends a
// signal runs in a child process (a gtest death test).
#include "Core/Common/Interruption.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>

namespace spacetime {
namespace {

TEST(Interruption, ARequestIsSeenUntilItIsCleared) {
  clearInterruption();
  EXPECT_FALSE(interruptionRequested());
  requestInterruption();
  EXPECT_TRUE(interruptionRequested());
  clearInterruption();
  EXPECT_FALSE(interruptionRequested());
}

TEST(Interruption, TheFirstSigintAsksAndTheSecondEndsTheProcessBySigint) {
  EXPECT_EXIT(
      {
        clearInterruption();
        const InterruptionHandler handler;
        std::raise(SIGINT);
        if (!interruptionRequested()) std::_Exit(3);
        std::fprintf(stderr, "asked, still running\n");
        std::raise(SIGINT);
        std::_Exit(0);  // not reached
      },
      ::testing::KilledBySignal(SIGINT), "asked, still running");
}

TEST(Interruption, SigtermAsksTheSameWay) {
  EXPECT_EXIT(
      {
        clearInterruption();
        const InterruptionHandler handler;
        std::raise(SIGTERM);
        std::_Exit(interruptionRequested() ? 0 : 3);
      },
      ::testing::ExitedWithCode(0), "");
}

TEST(Interruption, ASecondSignalWhileHeldBackEndsTheProcessOnlyWhenTheHoldEnds) {
  EXPECT_EXIT(
      {
        clearInterruption();
        const InterruptionHandler handler;
        std::raise(SIGINT);
        {
          const SignalsHeldBack hold;
          std::raise(SIGINT);
          std::fprintf(stderr, "held: the renames finish\n");
        }
        std::_Exit(0);  // not reached: the held signal ends the process here
      },
      ::testing::KilledBySignal(SIGINT), "held: the renames finish");
}

TEST(Interruption, TheHandlerPutsThePreviousOneBack) {
  struct sigaction before {}, after {};
  sigaction(SIGINT, nullptr, &before);
  { const InterruptionHandler handler; }
  sigaction(SIGINT, nullptr, &after);
  EXPECT_EQ(before.sa_handler, after.sa_handler);
}

}  // namespace
}  // namespace spacetime
