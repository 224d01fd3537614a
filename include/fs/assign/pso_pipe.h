#pragma once
/// @file
/// A `PsoBatchObjective` that hands each PSO generation to another process over two pipes, so that a driver
/// (tools/tune.py) can evaluate the particles anywhere, e.g. as tasks on a Dask cluster.
///
/// Protocol, one text line each. To the driver: `generation G N`, then N lines, each the arguments of the
/// command that evaluates one particle (blank-separated, none containing a blank). Back: N lines in the same
/// order, each that command's printed value (a number, `inf` or `nan`) or `error MESSAGE`.

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "fs/assign/particle_swarm.h"
#include "fs/common/result.h"

namespace fs::assign {

class PsoPipe {
 public:
  /// The arguments that evaluate one position (fs_tune: the objective's options and `--evaluate W1,...,W5`).
  using TaskArgs = std::function<std::string(const std::vector<double>&)>;

  /// `spec` is `OUT,IN`: open file descriptors, requests go to OUT, values come from IN. Errors: bad form,
  /// a descriptor that is not open.
  static Result<PsoPipe> open(const std::string& spec, TaskArgs args);
  PsoPipe(PsoPipe&& other) noexcept;
  PsoPipe& operator=(PsoPipe&&) = delete;
  ~PsoPipe();

  /// One generation; throws std::runtime_error with the driver's message, or when the driver closed the pipe
  /// or sent a line that is not a value.
  std::vector<double> operator()(const std::vector<std::vector<double>>& x);

 private:
  PsoPipe(std::FILE* out, std::FILE* in, TaskArgs args) : out_(out), in_(in), args_(std::move(args)) {}
  std::FILE* out_ = nullptr;
  std::FILE* in_ = nullptr;
  TaskArgs args_;
  int generation_ = 0;
};

}  // namespace fs::assign
