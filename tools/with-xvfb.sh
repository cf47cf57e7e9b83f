#!/usr/bin/env bash
# Runs a command with a display: as is when DISPLAY or WAYLAND_DISPLAY is set, otherwise under a
# private Xvfb server on a free display number (Xvfb -displayfd picks it, so parallel runs do not
# collide), stopped again when the command ends. Used for `curtain view` on headless machines.
#   tools/with-xvfb.sh build/curtain view --frames 60 --screenshot shot.png
set -euo pipefail
if [ $# -eq 0 ]; then
  echo "usage: $0 COMMAND [ARGS...]" >&2
  exit 2
fi
if [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; then
  exec "$@"
fi
command -v Xvfb >/dev/null || { echo "$0: Xvfb is not installed (apt-get install xvfb)" >&2; exit 1; }
# Mesa's window-system code warns without a runtime folder; give it a private one.
if [ -z "${XDG_RUNTIME_DIR:-}" ]; then
  XDG_RUNTIME_DIR=$(mktemp -d)
  export XDG_RUNTIME_DIR
  cleanup_runtime=1
fi
fifo=$(mktemp -u)
mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp 3>"$fifo" >/dev/null 2>&1 &
xvfb_pid=$!
read -r display_number <"$fifo" || true
rm -f "$fifo"
cleanup() {
  kill "$xvfb_pid" 2>/dev/null || true
  wait "$xvfb_pid" 2>/dev/null || true
  if [ -n "${cleanup_runtime:-}" ]; then rm -rf "$XDG_RUNTIME_DIR"; fi
}
trap cleanup EXIT
if [ -z "${display_number:-}" ]; then
  echo "$0: Xvfb did not start" >&2
  exit 1
fi
export DISPLAY=":$display_number"
"$@"
