// fs_trivial_clients PORT NL NR: NL+NR synch-mode clients in one process (loopback only) that answer every
// (think) with (turn 0)(done); prints cycles per second as JSON, like shared/tools/trivial_clients.c, so the
// benchmark runs without /work/shared.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {
double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s PORT NL NR\n", argv[0]);
    return 2;
  }
  const int port = std::atoi(argv[1]), nl = std::atoi(argv[2]), nr = std::atoi(argv[3]), n = nl + nr;
  if (port <= 0 || nl < 0 || nr < 0 || n <= 0 || n > 22) {
    std::fprintf(stderr, "bad arguments\n");
    return 2;
  }
  std::vector<pollfd> fds(n);
  std::vector<sockaddr_in> peer(n);
  std::vector<bool> have_peer(n, false);
  sockaddr_in server{};
  server.sin_family = AF_INET;
  server.sin_port = htons(static_cast<uint16_t>(port));
  server.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  for (int i = 0; i < n; ++i) {
    fds[i] = pollfd{::socket(AF_INET, SOCK_DGRAM, 0), POLLIN, 0};
    sockaddr_in me{};
    me.sin_family = AF_INET;
    me.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fds[i].fd, reinterpret_cast<sockaddr*>(&me), sizeof me);
    const std::string msg = std::string("(init ") + (i < nl ? "TrivL" : "TrivR") + " (version 19)" +
                            ((i == 0 || i == nl) ? " (goalie)" : "") + ")";
    ::sendto(fds[i].fd, msg.c_str(), msg.size() + 1, 0, reinterpret_cast<sockaddr*>(&server), sizeof server);
    ::usleep(10000);
  }
  static char buf[16384];
  static const char reply[] = "(turn 0)(done)";
  long cycles = 0;
  double t0 = 0, last = now();
  while (now() - last < 5.0) {
    if (::poll(fds.data(), fds.size(), 1000) <= 0) continue;
    for (int i = 0; i < n; ++i) {
      if (!(fds[i].revents & POLLIN)) continue;
      sockaddr_in from{};
      socklen_t fl = sizeof from;
      const ssize_t k = ::recvfrom(fds[i].fd, buf, sizeof buf - 1, 0, reinterpret_cast<sockaddr*>(&from), &fl);
      if (k <= 0) continue;
      buf[k] = 0;
      last = now();
      if (!have_peer[i]) {
        peer[i] = from;
        have_peer[i] = true;
      }
      if (std::strncmp(buf, "(think)", 7) == 0) {
        ::sendto(fds[i].fd, reply, sizeof reply, 0, reinterpret_cast<sockaddr*>(&peer[i]), sizeof peer[i]);
      } else if (i == 0 && std::strncmp(buf, "(sense_body ", 12) == 0) {
        const long c = std::atol(buf + 12);
        if (c > 0 && t0 == 0) t0 = now();
        if (c > cycles) cycles = c;
      }
    }
  }
  const double wall = t0 > 0 ? last - t0 : 0;
  std::printf("{\"cycles\": %ld, \"wall_s\": %.3f, \"cycles_per_s\": %.1f}\n", cycles, wall,
              wall > 0 ? cycles / wall : 0.0);
  for (auto& f : fds) ::close(f.fd);
  return 0;
}
