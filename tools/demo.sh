#!/usr/bin/env bash
# The main job: set up a fresh Debian machine, build, and play one full match of the learned team against the
# SBSP baseline on the bundled server, with the shipped, trained formations. Prints the score and writes the
# game log (rcssmonitor / soccerwindow2 replay it), a picture and a browser replay under out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD=ON -DFS_BUILD_TESTS=OFF >/dev/null
cmake --build build -j "$(nproc)"
exec bash tools/match.sh --left learned --right sbsp --out out/demo --view "$@"
