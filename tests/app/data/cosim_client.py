#!/usr/bin/env python3
"""A second TraCI client beside `crossplan run --traci-port` (issue 11; tests/app/attach_sumo_test).

Starts sumo with crossplan's SUMO options plus --remote-port P --num-clients 2 (P: a free port,
found by binding port 0), starts `crossplan run ... --traci-port P --client-order 2` as the other
client, connects as client 1 and, every step, holds the speed of one vehicle (--hold ID at
--hold-speed m/s, once it is in the net). It steps until SUMO has no vehicle left or --end s, then
closes (stepping on while crossplan is still connected); with --kill-at T it kills SUMO when the
simulation time reaches T instead. With --gui it runs sumo-gui (under a display: xvfb-run). It
counts crossplan's drawings (polygons and POIs of type "crossplan") every step. Waits (bounded)
for crossplan to exit and writes --report (JSON): steps made, the last time, crossplan's exit
status, the times at which the held vehicle was seen, the most drawings seen at once and how many
were left once crossplan had gone.
"""
import argparse
import json
import os
import socket
import subprocess
import sys

sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import traci  # noqa: E402  (SUMO ships it under $SUMO_HOME/tools)

# crossplan's own SUMO options (src/sumo/api_world.hpp crossplan_sumo_args), which a co-simulating
# program must give the SUMO it starts.
CROSSPLAN_SUMO_OPTIONS = [
    "--step-length", "0.1", "--collision.check-junctions", "true",
    "--collision.mingap-factor", "0", "--collision.action", "warn", "--time-to-teleport", "-1",
    "--step-method.ballistic", "true", "--no-step-log", "true", "--no-warnings", "true",
]


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--crossplan", required=True, help="the crossplan binary")
    ap.add_argument("--sumocfg", required=True)
    ap.add_argument("--seed", default="1")
    ap.add_argument("--hold", help="vehicle whose speed this client sets every step")
    ap.add_argument("--hold-speed", type=float, default=5.0)
    ap.add_argument("--end", type=float, default=60.0)
    ap.add_argument("--kill-at", type=float, help="kill SUMO at this simulation time (s)")
    ap.add_argument("--gui", action="store_true", help="run sumo-gui")
    ap.add_argument("--command", default="run", help="crossplan's command (bench-world: timing)")
    ap.add_argument("--idle", action="store_true",
                    help="only step (no drawing count): the cheapest other client, for timing")
    ap.add_argument("--report", required=True)
    ap.add_argument("--log-dir", required=True, help="crossplan's stdout and stderr go here")
    ap.add_argument("crossplan_args", nargs=argparse.REMAINDER, help="after --: `run` arguments")
    a = ap.parse_args()
    extra = a.crossplan_args[1:] if a.crossplan_args[:1] == ["--"] else a.crossplan_args

    port = free_port()
    binary = ["sumo-gui", "--start", "--quit-on-end"] if a.gui else ["sumo"]
    sumo = subprocess.Popen([*binary, "-c", a.sumocfg, "--seed", a.seed, *CROSSPLAN_SUMO_OPTIONS,
                             "--remote-port", str(port), "--num-clients", "2"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.makedirs(a.log_dir, exist_ok=True)
    with open(os.path.join(a.log_dir, "out"), "w") as out, \
            open(os.path.join(a.log_dir, "err"), "w") as err:
        crossplan = subprocess.Popen([a.crossplan, a.command, *extra, "--seed", a.seed,
                                      "--traci-port", str(port), "--client-order", "2"],
                                     stdout=out, stderr=err)
    traci.init(port, numRetries=60)
    traci.setOrder(1)
    steps, held_times, killed = 0, [], False
    most_drawings, drawings_left = 0, None
    while True:
        traci.simulationStep()
        steps += 1
        t = traci.simulation.getTime()
        crossplan_gone = crossplan.poll() is not None  # once per step: both uses agree
        if not a.idle:
            ours = [i for i in traci.polygon.getIDList() if traci.polygon.getType(i) == "crossplan"]
            ours += [i for i in traci.poi.getIDList() if traci.poi.getType(i) == "crossplan"]
            most_drawings = max(most_drawings, len(ours))
            if crossplan_gone and drawings_left is None:
                drawings_left = len(ours)  # crossplan has left: all its commands have been run
        if a.hold and a.hold in traci.vehicle.getIDList():
            traci.vehicle.setSpeed(a.hold, a.hold_speed)
            held_times.append(t)
        if a.kill_at is not None and t >= a.kill_at - 1e-9:
            sumo.kill()
            killed = True
            break
        at_end = t >= a.end - 1e-9 or (not a.idle and traci.simulation.getMinExpectedNumber() == 0)
        # SUMO steps only when every client asks: go on while crossplan is connected (bounded).
        if (at_end and crossplan_gone) or t >= a.end + 300:
            break
    if not killed:
        traci.close()
    try:
        crossplan_status = crossplan.wait(timeout=300)
    except subprocess.TimeoutExpired:
        crossplan.kill()
        crossplan_status = "timeout"
    sumo_status = sumo.wait(timeout=60)
    with open(a.report, "w") as f:
        json.dump({"steps": steps, "last_time_s": t, "killed": killed,
                   "crossplan_status": crossplan_status, "sumo_status": sumo_status,
                   "held_times_s": held_times, "most_drawings": most_drawings,
                   "drawings_left": drawings_left}, f)


if __name__ == "__main__":
    main()
