#!/usr/bin/env bash
# Installs exactly the Debian 12 packages formation-strategy builds and tests with.
# Idempotent: packages already present are skipped; apt-get update runs once, only when needed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev                       # nets, LM normal equations
  libboost-dev libboost-graph-dev     # Asio (UDP), Graph (topological sort)
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev libopencv-highgui-dev
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev
  clang libclang-rt-14-dev            # the sanitizer tree of tools/test.sh (ASan/UBSan runtimes) and libFuzzer
  zlib1g-dev                          # gzip'd .rcg logs
  python3                             # small test drivers
  python3-distributed                 # Dask distributed: tools/series.py --workers / --scheduler (batches of matches)
  time                                # /usr/bin/time: wall and CPU seconds of tools/experiments.sh
  chromium                            # headless browser test of the fs_view replay page (big: ~300 MB)
  xvfb xauth xdotool                  # edit_window_test: fs_edit's real window on a virtual X display, driven by
                                      # xdotool; the screenshot is Xvfb's own -fbdir screen dump (no other tool)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
