#!/usr/bin/env python3
"""Oracle for the road tests: the (entry lane, exit lane) pair of every simple lane path through
an area, computed with SUMO's own sumolib from the connections in the net and the lanes'
permissions: a path's lanes all allow one road vehicle class at least (not only pedestrians,
bicycles, rail vehicles or ships; a bus lane's paths are paths). One pair per line.

usage: sumolib_paths.py NET JUNCTION[,JUNCTION...]
"""
import os
import sys

sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
import sumolib  # noqa: E402

NOT_ROAD_VEHICLES = {"pedestrian", "bicycle", "tram", "rail_urban", "rail", "rail_electric",
                     "rail_fast", "ship"}


def main():
    net = sumolib.net.readNet(sys.argv[1])
    area = set(sys.argv[2].split(","))

    def normal(edge):
        return edge.getFunction() in ("", "normal")

    def road_classes(lane):
        return set(lane.getPermissions()) - NOT_ROAD_VEHICLES

    def walk(lane, visited, entry, classes):
        for connection in lane.getOutgoing():
            target = connection.getToLane()
            edge = target.getEdge()
            through = classes & road_classes(target)
            if not normal(edge) or not through or target in visited:
                continue
            if edge.getToNode().getID() in area:
                walk(target, visited + [target], entry, through)
            else:
                print(entry.getID(), target.getID())

    for edge in net.getEdges():
        if not normal(edge):
            continue
        if edge.getToNode().getID() in area and edge.getFromNode().getID() not in area:
            for lane in edge.getLanes():
                if road_classes(lane):
                    walk(lane, [lane], lane, road_classes(lane))


if __name__ == "__main__":
    main()
