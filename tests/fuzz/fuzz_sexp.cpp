// libFuzzer target: the S-expression reader must never crash, never read outside the buffer, and build a tree
// whose every node lies inside the input.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fs/rcss/sexp.h"

namespace {

void check(bool cond) {
  if (!cond) std::abort();
}

std::size_t walk(const fs::rcss::sexp::Value& v, std::string_view input, int depth) {
  check(depth <= 65);
  const std::string_view t = v.text();
  check(t.data() >= input.data() && t.data() + t.size() <= input.data() + input.size());
  std::size_t nodes = 1;
  if (v.is_list()) {
    std::size_t children = 0;
    for (fs::rcss::sexp::Value c : v) {
      nodes += walk(c, input, depth + 1);
      ++children;
    }
    check(children == v.size());
    check(t.front() == '(' && t.back() == ')');
  } else if (v.is_atom()) {
    check(!t.empty());
    (void)v.as_double();
    (void)v.as_int();
  }
  return nodes;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static fs::rcss::sexp::Document doc;  // reused across inputs, as in the receive loop
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const fs::Status st = doc.parse(input);
  if (!st.ok()) {
    check(st.error().offset >= 0 && st.error().offset <= static_cast<long>(size));
    check(!st.error().message.empty());
    return 0;
  }
  std::size_t nodes = 0;
  for (fs::rcss::sexp::Value root : doc.roots()) {
    check(root.is_list());
    nodes += walk(root, input, 1);
  }
  check(nodes + 1 == doc.node_count());
  return 0;
}
