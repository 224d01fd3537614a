#pragma once
// The main() of the tools whose work may throw: an escaped exception becomes "NAME: what" on stderr, exit code 1.

#include <cstdio>
#include <exception>

namespace fs::apps {

template <class Run>
int report_exceptions(const char* name, Run run, int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace fs::apps
