#include "fs/assign/pso_pipe.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include "fs/assign/mark_weights.h"

namespace fs::assign {
namespace {

// The driver's side: reads one generation's request, answers with `replies` (one line each), returns the request.
struct FakeDriver {
  int to_tune[2] = {-1, -1}, to_driver[2] = {-1, -1};
  FakeDriver() {
    EXPECT_EQ(::pipe(to_tune), 0);
    EXPECT_EQ(::pipe(to_driver), 0);
  }
  ~FakeDriver() {
    for (int fd : {to_tune[1], to_driver[0]})
      if (fd >= 0) ::close(fd);
  }
  std::string spec() const { return std::to_string(to_driver[1]) + "," + std::to_string(to_tune[0]); }
  std::string answer(int lines, const std::string& replies) {
    std::string request;
    char c;
    int seen = 0;
    while (seen < lines + 1 && ::read(to_driver[0], &c, 1) == 1) {
      request.push_back(c);
      seen += c == '\n';
    }
    EXPECT_EQ(::write(to_tune[1], replies.data(), replies.size()), static_cast<ssize_t>(replies.size()));
    return request;
  }
};

PsoPipe::TaskArgs echo_args() {
  return [](const std::vector<double>& x) { return "--evaluate " + std::to_string(static_cast<int>(x[0])); };
}

TEST(PsoPipe, SendsTheGenerationAndReadsTheValuesExactly) {
  FakeDriver d;
  auto pipe = PsoPipe::open(d.spec(), echo_args());
  ASSERT_TRUE(pipe.ok()) << pipe.error().message;
  std::string request;
  std::thread driver([&] { request = d.answer(3, "0.10000000000000001\ninf\n-2.5e-300\n"); });
  const std::vector<double> v = (*pipe)({{1.0}, {2.0}, {3.0}});
  driver.join();
  EXPECT_EQ(request, "generation 0 3\n--evaluate 1\n--evaluate 2\n--evaluate 3\n");
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 0.1);
  EXPECT_TRUE(std::isinf(v[1]));
  EXPECT_EQ(v[2], -2.5e-300);
  std::thread second([&] { request = d.answer(1, "7\n"); });
  EXPECT_EQ((*pipe)({{4.0}}), std::vector<double>{7.0});
  second.join();
  EXPECT_EQ(request.substr(0, 15), "generation 1 1\n");
}

TEST(PsoPipe, DriverErrorsBecomeExceptionsWithTheirMessage) {
  FakeDriver d;
  auto pipe = PsoPipe::open(d.spec(), echo_args());
  ASSERT_TRUE(pipe.ok());
  std::thread driver([&] { d.answer(2, "1\nerror particle 1: fs_tune failed twice\n"); });
  try {
    (*pipe)({{1.0}, {2.0}});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "particle 1: fs_tune failed twice");
  }
  driver.join();
  std::thread garbage([&] { d.answer(1, "1.5x\n"); });
  EXPECT_THROW((*pipe)({{1.0}}), std::runtime_error);
  garbage.join();
  std::thread gone([&] {
    d.answer(1, "");
    ::close(d.to_tune[1]);
    d.to_tune[1] = -1;
  });
  try {
    (*pipe)({{1.0}});
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "the PSO driver closed the pipe");
  }
  gone.join();
}

TEST(PsoPipe, BadSpecsAreRefusedClearly) {
  auto msg = [](const std::string& spec) {
    auto p = PsoPipe::open(spec, echo_args());
    return p.ok() ? std::string("ok") : p.error().message;
  };
  EXPECT_EQ(msg("3"), "--batch-fds '3': expected OUT,IN (two file descriptor numbers)");
  EXPECT_EQ(msg("3,"), "--batch-fds '3,': expected OUT,IN (two file descriptor numbers)");
  EXPECT_EQ(msg("a,4"), "--batch-fds 'a,4': expected OUT,IN (two file descriptor numbers)");
  EXPECT_EQ(msg("987,986"), "--batch-fds '987,986': file descriptor 987 is not open");
}

TEST(MarkWeightList, RoundTripsExactlyAndNamesTheProblem) {
  const MarkWeights w{-1.0 / 3.0, -0.2, 1e-17, 8.000000000000002, 2.0};
  auto back = parse_mark_weight_list(to_weight_list(w));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(*back, w);
  auto msg = [](const std::string& s) {
    auto r = parse_mark_weight_list(s);
    return r.ok() ? std::string("ok") : r.error().message;
  };
  EXPECT_EQ(msg("1,2,3,4"),
            "weight list '1,2,3,4': expected 5 comma-separated numbers (agent_to_opponent, ..., keep)");
  EXPECT_EQ(msg("1,2,3,4,5,6"),
            "weight list '1,2,3,4,5,6': expected 5 comma-separated numbers (agent_to_opponent, ..., keep)");
  EXPECT_EQ(msg("1,2,x,4,5"), "weight list '1,2,x,4,5': opponent_to_ball = 'x' is not a number");
  EXPECT_EQ(msg("1,2,,4,5"), "weight list '1,2,,4,5': opponent_to_ball = '' is not a number");
  EXPECT_NE(msg("1,2,3,inf,5").find("danger"), std::string::npos);
}

}  // namespace
}  // namespace fs::assign
