#include <bimesh/core/Error.h>
#include <bimesh/core/Progress.h>

#include <gtest/gtest.h>

#include <thread>
#include <vector>

using namespace bimesh;

TEST(Progress, SubRangesMapIntoTheParentRange) {
  ProgressSink sink;
  Progress whole(sink);
  Progress second = whole.subRange(0.5, 1.0);
  Progress inner = second.subRange(0.5, 1.0);
  inner.report(0.5, "inner");
  EXPECT_DOUBLE_EQ(sink.fraction(), 0.875);
  EXPECT_EQ(sink.message(), "inner");
  second.report(std::size_t(1), std::size_t(4));
  EXPECT_DOUBLE_EQ(sink.fraction(), 0.875) << "the overall fraction never goes backwards";
  whole.report(1.0);
  EXPECT_DOUBLE_EQ(sink.fraction(), 1.0);
}

TEST(Progress, CancellationIsSeenByEveryView) {
  ProgressSink sink;
  Progress p(sink);
  Progress sub = p.subRange(0.2, 0.4);
  EXPECT_NO_THROW(sub.throwIfCancelled());
  sink.requestCancel();
  EXPECT_TRUE(sub.cancelled());
  EXPECT_THROW(sub.throwIfCancelled(), Cancelled);
  sink.reset();
  EXPECT_FALSE(p.cancelled());
  EXPECT_DOUBLE_EQ(sink.fraction(), 0.0);
}

TEST(Progress, ListenersAreThrottledButSeeMessagesAndTheEnd) {
  std::vector<std::pair<double, std::string>> calls;
  ProgressSink sink([&](double f, const std::string& m) { calls.emplace_back(f, m); });
  Progress p(sink);
  for (int i = 0; i < 10000; ++i) p.report(i / 10000.0);
  p.report(0.5, "half");
  p.report(1.0);
  ASSERT_FALSE(calls.empty());
  EXPECT_LT(calls.size(), 100u);
  bool sawMessage = false;
  for (const auto& c : calls) sawMessage |= c.second == "half";
  EXPECT_TRUE(sawMessage);
  EXPECT_DOUBLE_EQ(calls.back().first, 1.0);
}

TEST(Progress, ManyThreadsMayReportAtOnce) {
  std::atomic<int> calls{0};
  ProgressSink sink([&](double, const std::string&) { ++calls; });
  Progress p(sink);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 20000; ++i) p.report((t * 20000 + i) / 80000.0, i % 5000 == 0 ? "step" : "");
    });
  for (auto& th : threads) th.join();
  EXPECT_GT(calls.load(), 0);
  EXPECT_LE(sink.fraction(), 1.0);
  EXPECT_GE(sink.fraction(), 0.99);
}
