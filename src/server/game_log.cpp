#include "fs/server/game_log.h"

#ifdef FS_SERVER_HAVE_RCG

#include <array>
#include <cstdio>
#include <optional>

#include <spdlog/spdlog.h>

#include "fs/server/log_names.h"
#include "fs/sim/engine.h"
#include "fs/sim/rcg_writer.h"
#include "fs/sim/trace_writer.h"

namespace fs::server {

struct GameLog::Impl {
  const rcss::ServerParam& sp;
  std::string rcg_path, csv_path;
  std::optional<sim::RcgWriter> rcg;
  std::optional<sim::TraceWriter> trace;
};

GameLog::GameLog(const rcss::ServerParam& sp, const sim::Engine& engine, const sim::RcgHeader& header)
    : impl_(std::make_unique<Impl>(Impl{sp, join_path(sp.game_log_dir, "incomplete.rcg"),
                                        join_path(sp.game_log_dir, "incomplete.csv"), std::nullopt, std::nullopt})) {
  auto rcg = sim::RcgWriter::open(impl_->rcg_path, header);
  if (!rcg) {
    spdlog::error("cannot open the game log {}: {}", impl_->rcg_path, rcg.error().to_string());
    return;
  }
  impl_->rcg.emplace(std::move(*rcg));
  auto trace = sim::TraceWriter::open(impl_->csv_path);
  if (trace) impl_->trace.emplace(std::move(*trace));
  else spdlog::error("cannot open the trace {}: {}", impl_->csv_path, trace.error().to_string());
  (void)engine;
}

GameLog::~GameLog() = default;

bool GameLog::is_open() const { return impl_->rcg.has_value(); }

void GameLog::write_cycle(const sim::Engine& engine) {
  if (impl_->rcg) impl_->rcg->write_cycle(engine);
  if (impl_->trace) impl_->trace->write(engine, engine.cycle());
}

std::string GameLog::finish(const sim::Engine& engine, const std::tm& start) {
  if (!impl_->rcg) return {};
  const rcss::ServerParam& sp = impl_->sp;
  std::array<char, 32> stamp{};
  const std::size_t n = std::strftime(stamp.data(), stamp.size(), "%Y%m%d%H%M", &start);
  const std::string& l = engine.team_name(rcss::Side::Left);
  const std::string& r = engine.team_name(rcss::Side::Right);
  const int gl = engine.score(rcss::Side::Left);
  const int gr = engine.score(rcss::Side::Right);
  const std::string teams = (l.empty() ? std::string("null") : l) + "_" + std::to_string(gl) + "-vs-" +
                            (r.empty() ? std::string("null") : r) + "_" + std::to_string(gr);
  if (Status st = impl_->rcg->close(&engine, std::string(stamp.data(), n) + " " + teams); !st)
    spdlog::error("game log: {}", st.error().to_string());
  impl_->rcg.reset();
  if (impl_->trace) {
    if (Status st = impl_->trace->close(); !st) spdlog::error("trace: {}", st.error().to_string());
    impl_->trace.reset();
  }
  const std::string base = final_log_name(sp.game_log_fixed, sp.game_log_fixed_name, sp.game_log_dated,
                                          sp.log_date_format, start, l, gl, r, gr, "");
  const std::string rcg_final = join_path(sp.game_log_dir, base + ".rcg");
  const std::string csv_final = join_path(sp.game_log_dir, base + ".csv");
  if (std::rename(impl_->rcg_path.c_str(), rcg_final.c_str()) != 0) {
    spdlog::error("cannot rename {} to {}", impl_->rcg_path, rcg_final);
    return impl_->rcg_path;
  }
  std::rename(impl_->csv_path.c_str(), csv_final.c_str());
  return rcg_final;
}

}  // namespace fs::server

#else

namespace fs::server {
struct GameLog::Impl {};
GameLog::~GameLog() = default;
}  // namespace fs::server

#endif  // FS_SERVER_HAVE_RCG
