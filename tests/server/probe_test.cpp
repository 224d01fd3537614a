// /work/shared/tools/rcss_probe.py against fs_server: the answers must equal rcssserver 19's
// (shared/rcss/handshake-reference.json), except that server_param may hold fewer keys.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "server_process.h"
#include "udp_test_client.h"

namespace fs::server {
namespace {

namespace fsys = std::filesystem;

std::string run(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
  if (!p) return out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p.get())) out += buf;
  return out;
}

TEST(ProbeTest, HandshakeFactsEqualRcssserver19) {
  const std::string shared = testing::shared_dir();
  if (shared.empty() || !fsys::exists(fsys::path(shared) / "tools" / "rcss_probe.py"))
    GTEST_SKIP() << "FS_SHARED_DIR with tools/rcss_probe.py not available";
  const fsys::path dir = fsys::temp_directory_path() / ("fs_probe_" + std::to_string(::getpid()));
  fsys::create_directories(dir);
  const std::vector<int> ports = testing::free_udp_ports(3);
  const int port = ports[0];
  // As the reference was taken: synch mode, no auto mode.
  testing::ServerProcess server(
      {"server::port=" + std::to_string(port), "server::coach_port=" + std::to_string(ports[1]),
       "server::olcoach_port=" + std::to_string(ports[2]), "server::synch_mode=true",
       "server::auto_mode=false", "server::game_logging=false", "server::text_logging=false"},
      (dir / "server.out").string());
  ASSERT_TRUE(server.wait_ready(std::chrono::seconds(10))) << server.output();
  const std::string out =
      run("python3 " + (fsys::path(shared) / "tools" / "rcss_probe.py").string() + " handshake " + std::to_string(port));
  auto facts = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(facts.is_discarded()) << out;
  std::ifstream ref_in(fsys::path(shared) / "rcss" / "handshake-reference.json");
  auto ref = nlohmann::json::parse(ref_in, nullptr, false);
  ASSERT_FALSE(ref.is_discarded());
  for (auto it = ref.begin(); it != ref.end(); ++it) {
    ASSERT_TRUE(facts.contains(it.key())) << it.key();
    if (it.key() == "server_param_keys") {
      EXPECT_LE(facts[it.key()].get<int>(), it.value().get<int>());
      EXPECT_GT(facts[it.key()].get<int>(), 0);
    } else {
      EXPECT_EQ(facts[it.key()], it.value()) << it.key();
    }
  }
  server.signal(SIGTERM);
  EXPECT_EQ(server.wait(std::chrono::seconds(5)), 0) << server.output();
  EXPECT_NE(server.output().find("Terminated. Exiting..."), std::string::npos);
  fsys::remove_all(dir);
}

}  // namespace
}  // namespace fs::server
