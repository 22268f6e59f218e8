// The minibatch schedule of agent/learning/minibatch_loop.h: batch counts and sizes, the
// shuffled order drawn from the caller's rng, the per-epoch mean losses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "agent/learning/minibatch_loop.h"

namespace irl::agent::learning {
namespace {

struct Batch {
  int epoch;
  std::vector<std::int64_t> indices;
};

// Every batch ForEachMinibatch hands to the step, numbered by epoch (a batch starting at the
// first index of an epoch's order opens that epoch).
std::vector<Batch> Record(std::int64_t samples, std::int64_t batch_size, int epochs, std::mt19937_64& rng,
                          MinibatchLosses* losses = nullptr) {
  std::vector<Batch> out;
  std::int64_t seen = 0;
  const MinibatchLosses r =
      ForEachMinibatch(samples, batch_size, epochs, rng, [&](const std::int64_t* indices, std::int64_t count) {
        out.push_back({static_cast<int>(seen / samples), std::vector<std::int64_t>(indices, indices + count)});
        seen += count;
        return 0.0;
      });
  if (losses) *losses = r;
  return out;
}

TEST(ForEachMinibatch, BatchCountsAndSizesForGivenSamplesBatchAndEpochs) {
  struct Case {
    std::int64_t samples, batch;
    int epochs;
    std::vector<std::int64_t> sizes;  // of one epoch's batches
  };
  const Case cases[] = {{10, 4, 3, {4, 4, 2}},  {8, 4, 2, {4, 4}},        {5, 32, 4, {5}},
                        {1, 1, 2, {1}},         {7, 1, 1, {1, 1, 1, 1, 1, 1, 1}},
                        {1600, 32, 2, std::vector<std::int64_t>(50, 32)}, {100, 32, 1, {32, 32, 32, 4}}};
  for (const Case& c : cases) {
    std::mt19937_64 rng(1);
    MinibatchLosses r;
    const std::vector<Batch> batches = Record(c.samples, c.batch, c.epochs, rng, &r);
    const int per_epoch = static_cast<int>(c.sizes.size());
    EXPECT_EQ(r.steps, c.epochs * per_epoch) << c.samples << "/" << c.batch;
    ASSERT_EQ(static_cast<int>(batches.size()), c.epochs * per_epoch) << c.samples << "/" << c.batch;
    for (std::size_t k = 0; k < batches.size(); ++k) {
      EXPECT_EQ(batches[k].epoch, static_cast<int>(k) / per_epoch);
      EXPECT_EQ(static_cast<std::int64_t>(batches[k].indices.size()), c.sizes[k % per_epoch]);
    }
  }
}

TEST(ForEachMinibatch, EachEpochVisitsEverySampleOnceInAFreshShuffle) {
  std::mt19937_64 rng(7);
  const std::vector<Batch> batches = Record(50, 8, 3, rng);
  std::vector<std::vector<std::int64_t>> epochs(3);
  for (const Batch& b : batches) epochs[b.epoch].insert(epochs[b.epoch].end(), b.indices.begin(), b.indices.end());
  std::vector<std::int64_t> iota(50);
  std::iota(iota.begin(), iota.end(), 0);
  for (const auto& e : epochs) {
    std::vector<std::int64_t> sorted = e;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, iota);
    EXPECT_NE(e, iota);  // shuffled
  }
  EXPECT_NE(epochs[0], epochs[1]);
  EXPECT_NE(epochs[1], epochs[2]);
}

// The order and the rng state are those of the loop the trainings ran before it was shared:
// per epoch, order = 0..N-1 then one std::shuffle with the caller's rng, batches cut from it.
TEST(ForEachMinibatch, OrderAndRngStateAreThoseOfOneShufflePerEpoch) {
  for (std::int64_t samples : {1, 13, 256}) {
    std::mt19937_64 rng = std::mt19937_64(42), reference_rng = rng;
    const std::vector<Batch> batches = Record(samples, 5, 4, rng);
    std::vector<std::int64_t> got;
    for (const Batch& b : batches) got.insert(got.end(), b.indices.begin(), b.indices.end());
    std::vector<std::int64_t> expected;
    std::vector<long> order(samples);
    for (int epoch = 0; epoch < 4; ++epoch) {
      for (long i = 0; i < samples; ++i) order[i] = i;
      std::shuffle(order.begin(), order.end(), reference_rng);
      expected.insert(expected.end(), order.begin(), order.end());
    }
    EXPECT_EQ(got, expected) << samples;
    EXPECT_TRUE(rng == reference_rng) << samples << ": the loop drew something else from the rng";
  }
}

TEST(ForEachMinibatch, EpochLossesAreTheMeanOfTheBatchLosses) {
  std::mt19937_64 rng(3);
  int call = 0;
  // 10 samples, batch 4: 3 batches per epoch; the step returns 1, 2, 3, ... in call order.
  const MinibatchLosses r = ForEachMinibatch(10, 4, 3, rng, [&](const std::int64_t*, std::int64_t) {
    return static_cast<double>(++call);
  });
  EXPECT_EQ(call, 9);
  EXPECT_EQ(r.steps, 9);
  EXPECT_DOUBLE_EQ(r.first_epoch_loss, (1 + 2 + 3) / 3.0);
  EXPECT_DOUBLE_EQ(r.last_epoch_loss, (7 + 8 + 9) / 3.0);
  std::mt19937_64 one_rng(3);
  call = 0;
  const MinibatchLosses one = ForEachMinibatch(10, 4, 1, one_rng, [&](const std::int64_t*, std::int64_t) {
    return static_cast<double>(++call);
  });
  EXPECT_DOUBLE_EQ(one.first_epoch_loss, one.last_epoch_loss);
}

TEST(ForEachMinibatch, ZeroEpochsRunNothingAndBadArgumentsThrow) {
  std::mt19937_64 rng(9), untouched = rng;
  int calls = 0;
  const auto step = [&](const std::int64_t*, std::int64_t) {
    ++calls;
    return 1.0;
  };
  const MinibatchLosses r = ForEachMinibatch(10, 4, 0, rng, step);
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(r.first_epoch_loss, 0.0);
  EXPECT_TRUE(rng == untouched);
  EXPECT_THROW(ForEachMinibatch(0, 4, 1, rng, step), std::invalid_argument);
  EXPECT_THROW(ForEachMinibatch(10, 0, 1, rng, step), std::invalid_argument);
  EXPECT_THROW(ForEachMinibatch(10, 4, -1, rng, step), std::invalid_argument);
  EXPECT_EQ(calls, 0);
}

}  // namespace
}  // namespace irl::agent::learning
