// StopCondition: never, deadlines, callbacks, stickiness and polling.
#include "hvg/util/stop.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>

namespace hvg {
namespace {

TEST(StopCondition, DefaultNeverFires) {
  const StopCondition s;
  EXPECT_TRUE(s.never());
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(s.poll(2));
  EXPECT_FALSE(s());
  EXPECT_FALSE(s.stopped());
  EXPECT_TRUE(StopCondition(std::function<bool()>{}).never());
}

TEST(StopCondition, DeadlineFiresAndStaysFired) {
  const StopCondition past = StopCondition::after(-1.0);
  EXPECT_FALSE(past.never());
  EXPECT_TRUE(past());
  EXPECT_TRUE(past.stopped());
  const StopCondition soon = StopCondition::after(0.02);
  EXPECT_FALSE(soon());
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  EXPECT_TRUE(soon());
  EXPECT_TRUE(StopCondition::after(3600.0).never() == false);
  EXPECT_FALSE(StopCondition::after(3600.0)());
}

TEST(StopCondition, CallbackIsAskedAndTheAnswerKept) {
  std::atomic<bool> flag{false};
  int asked = 0;
  const StopCondition s([&] {
    ++asked;
    return flag.load();
  });
  EXPECT_FALSE(s());
  flag = true;
  EXPECT_TRUE(s());
  flag = false;  // fired stays fired, without asking again
  const int before = asked;
  EXPECT_TRUE(s());
  EXPECT_TRUE(s.poll());
  EXPECT_EQ(asked, before);
}

TEST(StopCondition, PollAsksOnlyEveryNthCall) {
  int asked = 0;
  const StopCondition s([&] {
    ++asked;
    return false;
  });
  for (int i = 0; i < 640; ++i) EXPECT_FALSE(s.poll(64));
  EXPECT_EQ(asked, 10);
}

}  // namespace
}  // namespace hvg
