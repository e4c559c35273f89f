#!/usr/bin/env bash
# ROS integration test of hnav_explore (ctest ros_explore_integration_tsp and _greedy): rosmaster on a free loopback port, the
# fake world (hnav's simulated robot behind /map, /tf, /clock and a move_base action server) and the node on a
# small generated floor plan. Passes when the node reports "finished", the world observed ≥ 99 % of the
# reachable free space and the travelled distance is within 5 % of `hnav explore run` on the same map, start and
# graph. Every process is started in its own process group and killed at the end, on failure too.
# Usage: explore_integration.sh HNAV_EXPLORE FAKE_WORLD HNAV WORKDIR
# Environment: HNAV_ROS_TEST_STRATEGY (tsp or greedy, default tsp), HNAV_ROS_TEST_SEED (the plan, default 3);
# HNAV_ROS_TEST_MAP, _GRAPH and _START (x,y) run another map instead (docs/benchmarks.md: the Intel map).
set -euo pipefail
set -m  # background jobs get their own process groups
node_bin=$1 world_bin=$2 hnav_bin=$3 work=$4
command -v rosmaster > /dev/null || { echo "skipped: rosmaster not found (Debian package ros-core)"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -TERM -- "-$pid" 2>/dev/null || true; done
  for _ in $(seq 50); do
    alive=0
    for pid in "${pids[@]}"; do kill -0 -- "-$pid" 2>/dev/null && alive=1; done
    [ $alive = 0 ] && break
    sleep 0.1
  done
  for pid in "${pids[@]}"; do kill -KILL -- "-$pid" 2>/dev/null || true; done
}
trap cleanup EXIT
trap 'echo "FAIL: interrupted or over the time limit" >&2; exit 1' TERM INT
# The children live in their own process groups, out of reach of a kill aimed at ours: a watchdog ends the run
# (and with it, through the trap, every child) well inside ctest's timeout.
( sleep "${HNAV_ROS_TEST_LIMIT_S:-150}"; kill -TERM $$ ) &
pids+=($!)
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.log; do echo "--- $f" >&2; tail -n 20 "$f" >&2; done; exit 1; }

if [ -n "${HNAV_ROS_TEST_MAP:-}" ]; then
  map=$HNAV_ROS_TEST_MAP graph=$HNAV_ROS_TEST_GRAPH start=$HNAV_ROS_TEST_START
else
  # A small procedural building and the graph a person would draft for it.
  "$hnav_bin" map generate --seed "${HNAV_ROS_TEST_SEED:-3}" --width 14 --height 10 --out "$work/plan" --quiet
  "$hnav_bin" explore graph --map "$work/plan/floorplan.yaml" --draft graph.yaml --out "$work" --quiet
  map=$work/plan/floorplan.yaml graph=$work/graph.yaml start=0.65,0.65
fi
strategy=${HNAV_ROS_TEST_STRATEGY:-tsp}

# The simulator's answer on the same map, start and graph.
"$hnav_bin" explore run --map "$map" --graph "$graph" --start $start \
  --strategy $strategy --no-return --json > "$work/simulator.json"

port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$work/ros_home ROS_LOG_DIR=$work/ros_log
rosmaster --core -p "$port" > "$work/master.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  python3 -c "import xmlrpc.client as x; x.ServerProxy('$ROS_MASTER_URI').getPid('/t')" 2>/dev/null && break
  sleep 0.1
done

"$world_bin" "$map" ${start/,/ } "$work/world.json" 3000 > "$work/world.log" 2>&1 &
world=$!
pids+=($world)
for _ in $(seq 100); do [ -f "$work/world.json.ready" ] && break; sleep 0.1; done
[ -f "$work/world.json.ready" ] || fail "the fake world did not start"

# Bad parameters stop the node at once with one line and exit code 1.
expect_error() {
  local what=$1; shift
  set +e
  timeout 20 "$node_bin" "$@" > "$work/bad.log" 2>&1
  local rc=$?
  set -e
  [ $rc = 1 ] && grep -q "^hnav: error: $what" "$work/bad.log" || fail "bad $what: exit $rc, $(cat "$work/bad.log")"
}
expect_error "$work/missing.yaml" __name:=bad1 _graph_file:="$work/missing.yaml"
expect_error "hnav_explore parameters" __name:=bad2 _graph_file:="$graph" _planner_frequency:=-1.0
expect_error "hnav_explore parameters" __name:=bad3 _strategy:=nearest
expect_error "~visualize" __name:=bad4 _strategy:=greedy _visualize:=maybe

stdbuf -oL -eL "$node_bin" _strategy:=$strategy _graph_file:="$graph" _costmap_topic:=map \
  _costmap_updates_topic:=map_updates _robot_base_frame:=base_link _visualize:=true \
  > "$work/node.log" 2>&1 &
pids+=($!)

# The world ends by itself (finished, or its step limit); ctest's timeout bounds the rest.
wait $world || fail "the fake world failed"
python3 - "$work/world.json" "$work/simulator.json" <<'PY' || fail "results differ"
import json, sys
world = json.load(open(sys.argv[1]))
sim = json.load(open(sys.argv[2]))
status = world["node_status"]
cycles = sorted(world["node_cycle_ms"][1:])  # the first cycle also solves the first tour
print("node:", status.get("state"), status.get("reason"), "decisions", status.get("decisions"),
      "cycle ms mean %.2f median %.2f max %.2f" % (sum(cycles) / max(1, len(cycles)),
                                                  cycles[len(cycles) // 2] if cycles else 0, max(cycles or [0])))
print("ros: travelled %.2f m, explored %.4f, steps %d, missed waits %d, stale decisions %d" % (
    world["travelled_m"], world["explored_fraction"], world["steps"], world["missed_waits"],
    world["stale_decisions"]))
print("simulator: travelled %.2f m, explored %.4f, decisions %d" % (
    sim["travelled_m"], sim["explored_fraction"], sim["decisions"]))
ok = True
if status.get("state") != "finished" or status.get("reason") != "no reachable frontier left":
    print("the node did not report that it finished"); ok = False
if world["explored_fraction"] < 0.99:
    print("explored less than 99 %"); ok = False
gap = abs(world["travelled_m"] - sim["travelled_m"]) / sim["travelled_m"]
print("distance gap %.2f %%" % (100 * gap))
if gap > 0.05:
    print("travelled distance differs by more than 5 %"); ok = False
sys.exit(0 if ok else 1)
PY
grep -q "exploration finished: no reachable frontier left" "$work/node.log" || fail "the node did not log the end"
echo "PASS"
