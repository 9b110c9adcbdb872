// SampleRows: the compact first-in-first-out store of a live session's
// samples gives back exactly the samples it was given, for any joint count.

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "flextune/sample_rows.hpp"

namespace flextune {
namespace {

Sample random_sample(int joints, double t, std::mt19937& rng) {
  std::uniform_real_distribution<double> value(-10, 10);
  Sample s(joints);
  s.t_s = t;
  s.tip = {value(rng), value(rng), value(rng)};
  s.tip_desired = {value(rng), value(rng), value(rng)};
  for (JointVector* v : {&s.qd, &s.q, &s.qe, &s.qe_estimate, &s.torque}) {
    for (int j = 0; j < joints; ++j) (*v)(j) = value(rng);
  }
  return s;
}

void expect_same(const Sample& a, const Sample& b) {
  EXPECT_EQ(a.t_s, b.t_s);
  EXPECT_EQ(a.tip, b.tip);
  EXPECT_EQ(a.tip_desired, b.tip_desired);
  EXPECT_EQ(a.qd, b.qd);
  EXPECT_EQ(a.q, b.q);
  EXPECT_EQ(a.qe, b.qe);
  EXPECT_EQ(a.qe_estimate, b.qe_estimate);
  EXPECT_EQ(a.torque, b.torque);
}

TEST(SampleRows, GiveBackEverySampleToTheBitInOrderForAnyJointCount) {
  std::mt19937 rng(41);
  for (const int joints : {1, 2, 3, kMaxJoints}) {
    SampleRows rows(joints);
    std::vector<Sample> given;
    std::size_t next = 0;  // the first sample not yet taken
    // Interleave pushes and takes so that the store compacts several times.
    for (int round = 0; round < 40; ++round) {
      for (int k = 0; k < 25; ++k) {
        given.push_back(random_sample(joints, 1e-3 * static_cast<double>(given.size()), rng));
        rows.push_back(given.back());
      }
      ASSERT_EQ(rows.size(), given.size() - next);
      const double until = 1e-3 * (static_cast<double>(next) + 17.5);  // 18 samples at or before it
      const std::size_t count = rows.count_until(until);
      ASSERT_EQ(count, 18u);
      for (std::size_t k = 0; k < count; ++k) expect_same(rows.at(k), given[next + k]);
      rows.pop_front(count);
      next += count;
    }
    for (std::size_t k = 0; k < rows.size(); ++k) expect_same(rows.at(k), given[next + k]);
    EXPECT_EQ(rows.count_until(-1.0), 0u);
    EXPECT_EQ(rows.count_until(1e9), rows.size());
  }
}

TEST(SampleRows, ARowOfThePapersArmIsAsSmallAsTheTwoJointSampleWas) {
  // t, two tips of three coordinates and five two-joint vectors: 17 doubles, 136 bytes.
  EXPECT_EQ(SampleRows::row_doubles(2) * sizeof(double), 136u);
}

TEST(SampleRows, RefuseASampleOfAnotherJointCount) {
  SampleRows rows(2);
  EXPECT_THROW(rows.push_back(Sample(3)), std::invalid_argument);
  EXPECT_TRUE(rows.empty());
}

}  // namespace
}  // namespace flextune
