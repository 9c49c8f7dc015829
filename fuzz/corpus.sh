#!/usr/bin/env bash
# Rewrites the fuzzers' seed corpus, fuzz/corpus/<target>/: what babble writes (one
# message of every type it decodes, a small recording, the lying files kept as
# regression inputs, TCPROS and XML-RPC traffic), plus short recordings by Python's
# mcap + mcap-ros1-support and by Debian's rosbag (none, bz2 and lz4 chunks).
# Needs what tests/run installs (the venv's mcap, Debian's rosbag).
set -euo pipefail
cd "$(dirname "$0")/.."
python="${BABBLE_PYTHON:-${XDG_CACHE_HOME:-$HOME/.cache}/babble/venv/bin/python}"
BABBLE_WRITE_FUZZ_CORPUS=1 cargo test --release --quiet --test e2e fuzz_corpus::
seeds=fuzz/corpus/read_log
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
export BABBLE_RECORDING_SECONDS=0.3
"$python" -W ignore tests/peers/write_recordings.py mcap "$seeds/python-mcap" "$tmp/e.json"
for c in none bz2 lz4; do
  /usr/bin/python3 -W ignore tests/peers/write_recordings.py bag "$seeds/rosbag-$c" "$tmp/e.json" "$c"
done
ls -l fuzz/corpus/*
