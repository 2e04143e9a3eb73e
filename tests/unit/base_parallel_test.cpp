// The two-thread runner (base/parallel.hpp): both parts run, part 1 on
// another thread when asked; an exception from either part reaches the
// caller, part 0's when both throw; the halves cover [0, n) exactly once.
#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "base/parallel.hpp"

namespace pv {
namespace base_parallel_test {
namespace {

// What run_two_parts(part, two) threw ("" for nothing), with part k throwing
// "part k" when fail[k]; ran[k] counts part k's calls.
std::string thrown(bool two, bool fail0, bool fail1, int ran[2]) {
  ran[0] = ran[1] = 0;
  try {
    run_two_parts(
        [&](int part) {
          ++ran[part];
          if ((part == 0 && fail0) || (part == 1 && fail1))
            throw std::runtime_error("part " + std::to_string(part));
        },
        two);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(Parallel, AnExceptionFromEitherPartReachesTheCallerOnTwoThreads) {
  int ran[2];
  EXPECT_EQ(thrown(true, false, false, ran), "");
  EXPECT_EQ(thrown(true, false, true, ran), "part 1");
  EXPECT_EQ(ran[0], 1);
  EXPECT_EQ(thrown(true, true, false, ran), "part 0");
  EXPECT_EQ(ran[1], 1);  // the helper runs to its end before part 0's exception is passed on
  EXPECT_EQ(thrown(true, true, true, ran), "part 0");
  EXPECT_EQ(ran[0] + ran[1], 2);
}

TEST(Parallel, OneAfterTheOtherPartZeroThrowsFirstAndPartOneDoesNotRun) {
  int ran[2];
  EXPECT_EQ(thrown(false, false, false, ran), "");
  EXPECT_EQ(ran[0] + ran[1], 2);
  EXPECT_EQ(thrown(false, false, true, ran), "part 1");
  EXPECT_EQ(thrown(false, true, true, ran), "part 0");
  EXPECT_EQ(ran[1], 0);
}

TEST(Parallel, PartOneRunsOnAnotherThreadOnlyWhenAsked) {
  for (const bool two : {false, true}) {
    std::thread::id id[2];
    run_two_parts([&](int part) { id[part] = std::this_thread::get_id(); }, two);
    EXPECT_EQ(id[0], std::this_thread::get_id());
    EXPECT_EQ(id[1] != std::this_thread::get_id(), two);
  }
}

TEST(Parallel, TheMinimumDecidesAndTheDefaultKeepsSmallWorkSerial) {
  const bool machine = std::thread::hardware_concurrency() >= 2;
  EXPECT_FALSE(use_two_threads(kTwoThreadMinItems - 1));
  EXPECT_EQ(use_two_threads(kTwoThreadMinItems), machine);
  EXPECT_EQ(use_two_threads(1, 1), machine);
  EXPECT_FALSE(use_two_threads(0, 1));
  EXPECT_FALSE(use_two_threads(~std::size_t(0) - 1, ~std::size_t(0)));
}

TEST(Parallel, InTwoPartsPassesAnExceptionOnFromEitherHalf) {
  for (const int failing : {0, 1}) {
    std::atomic<int> ran{0};
    try {
      in_two_parts(kTwoThreadMinItems, [&](int part) {
        ++ran;
        if (part == failing) throw std::runtime_error("half " + std::to_string(part));
      });
      ADD_FAILURE() << "nothing thrown";
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "half " + std::to_string(failing));
    }
    // On two threads both halves ran; one after the other, half 1 only after half 0 returned.
    EXPECT_EQ(ran.load(), use_two_threads(kTwoThreadMinItems) || failing == 1 ? 2 : 1);
  }
}

TEST(Parallel, TwoHalvesCoverTheRangeOnceAndEachMustSucceed) {
  for (const std::size_t n : {std::size_t(0), std::size_t(7), kTwoThreadMinItems + 3}) {
    std::vector<int> hits(n, 0);
    const bool all = in_two_halves(n, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) ++hits[i];
      return true;
    });
    EXPECT_TRUE(all);
    EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), static_cast<std::ptrdiff_t>(n));
    const bool second_fails = in_two_halves(n, [&](std::size_t b, std::size_t) { return b == 0; });
    EXPECT_EQ(second_fails,
              !use_two_threads(n));  // one call from 0 when serial, else the second half says no
  }
}

}  // namespace
}  // namespace base_parallel_test
}  // namespace pv
