#!/usr/bin/env bash
# The viewport's frame-rate table (docs/viewport.md, Performance): every stereo mode
# on end-to-end-1mm at 1280x720 under Xvfb + llvmpipe, with the simulation running
# (--autopilot expert, real time) and with an idle simulation (--animate), one run
# each, back to back. Prints a Markdown table on stdout; the raw lines go to stderr.
#
#   scripts/measure_fps.sh [BINARY]            default: build/ci/bin/microsim
#   FRAMES=600 SCENE=end-to-end-1mm AUTOPILOT=expert MODES="mono anaglyph" scripts/measure_fps.sh
#
# Columns: fps_mean / fps_p5 / new frames of FRAMES (the fps report counts only frames
# that showed a new snapshot); CPU: user + sys seconds of the whole process tree
# (microsim, its llvmpipe and simulation threads, Xvfb) per displayed frame, start-up
# included; sim: simulated / wall seconds of the run (the simulation's real-time
# factor beside the renderer) and its worst lag behind the clock. Quote the load
# (uptime) with the numbers: the machine's other work sets the share of the cores.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
BIN=${1:-build/ci/bin/microsim}
FRAMES=${FRAMES:-600}
SCENE=${SCENE:-end-to-end-1mm}
AUTOPILOT=${AUTOPILOT:-expert}
MODES=${MODES:-mono side-by-side cross-eyed anaglyph}
SIZE=${SIZE:-1280x720}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# one run: prints "fps_mean fps_p5 frames cpu_s_per_frame realtime_factor max_lag_s"
run() {
    local out="$tmp/out" err="$tmp/err" tim="$tmp/time"
    /usr/bin/time -f "%U %S" -o "$tim" xvfb-run -a -s "-screen 0 1920x1080x24" \
        "$BIN" --scene "$SCENE" "$@" --size "$SIZE" --fps-report --frames "$FRAMES" >"$out" 2>"$err" || true
    echo "  $BIN $* -> $(cat "$out") $(grep -h '^{"simulation"' "$err" || true) cpu $(cat "$tim")" >&2
    python3 - "$out" "$err" "$tim" "$FRAMES" <<'EOF'
import json, sys
out, err, tim, frames = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
try:
    r = json.loads(open(out).read().strip().splitlines()[-1])
except Exception:
    print("failed - - - - -"); sys.exit(0)
u, s = map(float, open(tim).read().split()[-2:])
sim = None
for line in open(err):
    if line.startswith('{"simulation"'):
        sim = json.loads(line)["simulation"]
rt = "%.2f" % (sim["time_s"] / sim["wall_s"]) if sim and sim["wall_s"] > 0 else "-"
lag = "%.1f" % sim["max_lag_s"] if sim else "-"
print("%.1f %.1f %d %.1f %s %s" % (r["fps_mean"], r["fps_p5"], r["frames"], (u + s) / (frames + 10) * 1e3, rt, lag))
EOF
}

echo "load before: $(cut -d' ' -f1-3 /proc/loadavg)  ($(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores)"
echo
echo "| mode | simulation ($AUTOPILOT): fps_mean / p5 / new frames of $FRAMES | CPU ms/frame | sim real-time factor / max lag s | idle (--animate): fps_mean / p5 | CPU ms/frame |"
echo "|---|---|---|---|---|---|"
for mode in $MODES; do
    read -r sm sp sf sc srt slag < <(run --autopilot "$AUTOPILOT" --stereo "$mode")
    read -r im ip _ ic _ _ < <(run --animate --stereo "$mode")
    echo "| $mode | $sm / $sp / $sf | $sc | $srt / $slag | $im / $ip | $ic |"
done
echo
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
