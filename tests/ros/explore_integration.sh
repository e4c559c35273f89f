#!/usr/bin/env bash
# ROS integration test of hnav_explore (ctest ros_explore_integration): rosmaster on a free loopback port, the
# fake world (hnav's simulated robot behind /map, /tf, /clock and a move_base action server) and the node on a
# small generated floor plan. Passes when the node reports "finished", the world observed ≥ 99 % of the
# reachable free space and the travelled distance is within 5 % of `hnav explore run` on the same map, start and
# graph. Every process is started in its own process group and killed at the end, on failure too.
# Usage: explore_integration.sh HNAV_EXPLORE FAKE_WORLD HNAV WORKDIR
set -euo pipefail
set -m  # background jobs get their own process groups
node_bin=$1 world_bin=$2 hnav_bin=$3 work=$4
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
fail() { echo "FAIL: $*" >&2; for f in "$work"/*.log; do echo "--- $f" >&2; tail -n 20 "$f" >&2; done; exit 1; }

# A small procedural building and the graph a person would draft for it.
"$hnav_bin" map generate --seed "${HNAV_ROS_TEST_SEED:-3}" --width 14 --height 10 --out "$work/plan" --quiet
"$hnav_bin" explore graph --map "$work/plan/floorplan.yaml" --draft graph.yaml --out "$work" --quiet
start=0.65,0.65
strategy=${HNAV_ROS_TEST_STRATEGY:-tsp}

# The simulator's answer on the same map, start and graph.
"$hnav_bin" explore run --map "$work/plan/floorplan.yaml" --graph "$work/graph.yaml" --start $start \
  --strategy $strategy --no-return --json > "$work/simulator.json"

port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$work/ros_home ROS_LOG_DIR=$work/ros_log
rosmaster --core -p "$port" > "$work/master.log" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  python3 -c "import xmlrpc.client as x; x.ServerProxy('$ROS_MASTER_URI').getPid('/t')" 2>/dev/null && break
  sleep 0.1
done

"$world_bin" "$work/plan/floorplan.yaml" ${start/,/ } "$work/world.json" 3000 > "$work/world.log" 2>&1 &
world=$!
pids+=($world)
for _ in $(seq 100); do [ -f "$work/world.json.ready" ] && break; sleep 0.1; done
[ -f "$work/world.json.ready" ] || fail "the fake world did not start"

stdbuf -oL -eL "$node_bin" _strategy:=$strategy _graph_file:="$work/graph.yaml" _costmap_topic:=map \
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
print("node:", status.get("state"), status.get("reason"), "decisions", status.get("decisions"),
      "cycle ms mean %.2f max %.2f" % (status.get("cycle_ms_mean", 0), status.get("cycle_ms_max", 0)))
print("ros: travelled %.2f m, explored %.4f, steps %d, missed waits %d" % (
    world["travelled_m"], world["explored_fraction"], world["steps"], world["missed_waits"]))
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
