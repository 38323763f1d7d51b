#!/usr/bin/env python3
"""Oracle for the road tests: the (entry lane, exit lane) pair of every simple lane path through
an area, computed with SUMO's own sumolib from the connections in the net. One pair per line.

usage: sumolib_paths.py NET JUNCTION[,JUNCTION...]
"""
import os
import sys

sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import sumolib  # noqa: E402


def main():
    net = sumolib.net.readNet(sys.argv[1])
    area = set(sys.argv[2].split(","))

    def normal(edge):
        return edge.getFunction() in ("", "normal")

    def walk(lane, visited, entry):
        for connection in lane.getOutgoing():
            target = connection.getToLane()
            edge = target.getEdge()
            if not normal(edge) or not target.allows("passenger") or target in visited:
                continue
            if edge.getToNode().getID() in area:
                walk(target, visited + [target], entry)
            else:
                print(entry.getID(), target.getID())

    for edge in net.getEdges():
        if not normal(edge):
            continue
        if edge.getToNode().getID() in area and edge.getFromNode().getID() not in area:
            for lane in edge.getLanes():
                if lane.allows("passenger"):
                    walk(lane, [lane], lane)


if __name__ == "__main__":
    main()
