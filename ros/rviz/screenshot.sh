#!/usr/bin/env bash
# The README's rviz screenshot, captured for real: Debian's rviz under Xvfb loads
# ros/rviz/babble.rviz while pipelines/live-smoke.toml runs against
# `babble sim-arm --ros` on a private ROS master.
#   ros/rviz/screenshot.sh [OUT.png] [SECONDS]
# OUT defaults to docs/live-view-rviz.png; the shot is taken SECONDS (default 15)
# after goal babbling starts. Installs rviz, xvfb and imagemagick with apt-get when
# they are missing (and Debian's ROS core, as tests/run does). Needs no display.
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:-docs/live-view-rviz.png}"
delay="${2:-15}"

need=()
command -v rosmaster >/dev/null || need+=(ros-core)
command -v rviz >/dev/null || need+=(rviz)
command -v Xvfb >/dev/null || need+=(xvfb)
command -v import >/dev/null || need+=(imagemagick)
if [ ${#need[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
cargo build --release --quiet
babble="${CARGO_TARGET_DIR:-target}/release/babble"

work="$(mktemp -d)"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT

port="$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOME="$work/ros" ROS_LOG_DIR="$work/ros/log"
rosmaster --core -p "$port" >/dev/null 2>&1 &
pids+=($!)
until python3 -c "import socket; socket.create_connection(('127.0.0.1', $port), 1)" 2>/dev/null; do sleep 0.2; done

"$babble" sim-arm --ros --rate 200 --master "$ROS_MASTER_URI" >"$work/sim.log" 2>&1 &
pids+=($!)

display=":$((90 + RANDOM % 100))"
Xvfb "$display" -screen 0 1280x800x24 -nolisten tcp >/dev/null 2>&1 &
pids+=($!)
sleep 2
# Software OpenGL (llvmpipe): Xvfb has no GPU.
DISPLAY="$display" LIBGL_ALWAYS_SOFTWARE=1 rviz -d ros/rviz/babble.rviz >"$work/rviz.log" 2>&1 &
pids+=($!)
sleep 8

"$babble" run pipelines/live-smoke.toml --out "$work/run" --quiet \
  --set "arm.ros.master_uri=$ROS_MASTER_URI" >"$work/run.log" 2>&1 &
run=$!
pids+=($run)
until [ -e "$work/run/goal-babbling/arm.mcap" ]; do
  kill -0 "$run" 2>/dev/null || { cat "$work/run.log"; echo "the run ended before goal babbling" >&2; exit 1; }
  sleep 0.5
done
sleep "$delay"
mkdir -p "$(dirname "$out")"
DISPLAY="$display" import -window root "$out"
echo "wrote $out"
