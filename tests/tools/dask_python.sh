# Sourced by the Dask tool tests: sets root, bin and py (a Python that imports Dask distributed), or skips (77).
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${FS_BIN_DIR:-$root/build/bin}
py=""
for p in /usr/bin/python3 python3; do
  if command -v "$p" >/dev/null && "$p" -c "import distributed" 2>/dev/null; then py=$(command -v "$p"); break; fi
done
[ -n "$py" ] || { echo "SKIP: no Python with Dask distributed (apt-get install python3-distributed)"; exit 77; }
