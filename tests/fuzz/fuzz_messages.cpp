// libFuzzer target: the server-message and client-command decoders. Whatever parses must format to text that
// parses again to the same text (encode is a normalisation), and to the same value when every number of the input
// has at most 6 significant digits (all that rcssserver prints).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fs/rcss/coach_command.h"
#include "fs/rcss/player_command.h"
#include "fs/rcss/server_message.h"
#include "fs/rcss/wire_format.h"

namespace {

void check(bool cond) {
  if (!cond) std::abort();
}

// True when every numeric atom survives the 6-digit wire format unchanged.
bool numbers_exact(const fs::rcss::sexp::Value& v) {
  if (v.is_atom()) {
    if (auto d = v.as_double()) return fs::rcss::sexp::parse_double(fs::rcss::format_number(*d)) == *d;
    return true;
  }
  for (fs::rcss::sexp::Value c : v)
    if (!numbers_exact(c)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  fs::rcss::sexp::Document doc;
  const bool exact = doc.parse(input).ok() && numbers_exact(doc.roots());

  if (auto m = fs::rcss::parse_server_message(input); m.ok()) {
    const std::string text = fs::rcss::to_string(*m);
    auto again = fs::rcss::parse_server_message(text);
    check(again.ok());
    check(fs::rcss::to_string(*again) == text);
    if (exact) check(*again == *m);
  }

  for (const auto& pc : fs::rcss::parse_commands(input)) {
    if (!pc.command.ok()) {
      check(!pc.command.error().message.empty());
      continue;
    }
    const std::string text = fs::rcss::to_string(*pc.command);
    auto again = fs::rcss::parse_player_command(text);
    check(again.ok());
    check(fs::rcss::to_string(*again) == text);
    fs::rcss::sexp::Document one;
    if (one.parse(pc.text).ok() && numbers_exact(one.roots())) check(*again == *pc.command);
  }

  for (const auto& cc : fs::rcss::parse_coach_commands(input)) {
    if (!cc.command.ok()) continue;
    const std::string text = fs::rcss::to_string(*cc.command);
    auto again = fs::rcss::parse_coach_command(text);
    check(again.ok());
    check(fs::rcss::to_string(*again) == text);
  }
  return 0;
}
