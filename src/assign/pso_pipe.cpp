#include "fs/assign/pso_pipe.h"

#include <fcntl.h>

#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace fs::assign {

namespace {

std::string read_line(std::FILE* in) {
  std::string line;
  for (int c = std::fgetc(in); c != '\n'; c = std::fgetc(in)) {
    if (c == EOF) throw std::runtime_error("the PSO driver closed the pipe");
    line.push_back(static_cast<char>(c));
  }
  return line;
}

double parse_value(const std::string& line, int particle) {
  if (line.rfind("error ", 0) == 0) throw std::runtime_error(line.substr(6));
  char* end = nullptr;
  const double v = std::strtod(line.c_str(), &end);
  if (line.empty() || end != line.c_str() + line.size())
    throw std::runtime_error("the PSO driver sent '" + line + "' for particle " + std::to_string(particle) +
                             ", not a value");
  return v;
}

}  // namespace

Result<PsoPipe> PsoPipe::open(const std::string& spec, TaskArgs args) {
  const std::size_t comma = spec.find(',');
  char* end = nullptr;
  const long out_fd = std::strtol(spec.c_str(), &end, 10);
  const bool out_ok = comma != std::string::npos && end == spec.c_str() + comma && comma > 0;
  const long in_fd = out_ok ? std::strtol(spec.c_str() + comma + 1, &end, 10) : -1;
  if (!out_ok || end != spec.c_str() + spec.size() || comma + 1 == spec.size() || out_fd < 0 || in_fd < 0)
    return Error{"--batch-fds '" + spec + "': expected OUT,IN (two file descriptor numbers)"};
  for (long fd : {out_fd, in_fd})
    if (::fcntl(static_cast<int>(fd), F_GETFD) < 0)
      return Error{"--batch-fds '" + spec + "': file descriptor " + std::to_string(fd) + " is not open"};
  std::FILE* out = ::fdopen(static_cast<int>(out_fd), "w");
  std::FILE* in = out ? ::fdopen(static_cast<int>(in_fd), "r") : nullptr;
  if (!out || !in) {
    if (out) std::fclose(out);
    return Error{"--batch-fds '" + spec + "': cannot open the descriptors"};
  }
  return PsoPipe(out, in, std::move(args));
}

PsoPipe::PsoPipe(PsoPipe&& other) noexcept
    : out_(std::exchange(other.out_, nullptr)), in_(std::exchange(other.in_, nullptr)),
      args_(std::move(other.args_)), generation_(other.generation_) {}

PsoPipe::~PsoPipe() {
  if (out_) std::fclose(out_);
  if (in_) std::fclose(in_);
}

std::vector<double> PsoPipe::operator()(const std::vector<std::vector<double>>& x) {
  std::string request = "generation " + std::to_string(generation_++) + " " + std::to_string(x.size()) + "\n";
  for (const auto& p : x) request += args_(p) + "\n";
  if (std::fputs(request.c_str(), out_) < 0 || std::fflush(out_) != 0)
    throw std::runtime_error("cannot write to the PSO driver");
  std::vector<double> values;
  values.reserve(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) values.push_back(parse_value(read_line(in_), static_cast<int>(i)));
  return values;
}

}  // namespace fs::assign
