#!/usr/bin/env python3
"""Counts the pixels of a PNG in crossplan's drawing colours (src/sim/plan_drawing.hpp), for
tests/app/gui_sumo_test: prints JSON {"width", "height", "plan", "intention"}. plan: pixels
within 40 of kPlanColour (0, 200, 0); intention: pixels of intention_colour's family (red 255,
green 0, any blue), red >= 215 and green <= 40 (antialiasing blends a little)."""
import json
import sys

from PIL import Image

image = Image.open(sys.argv[1]).convert("RGB")
plan = intention = 0
for r, g, b in image.getdata():
    if abs(r) <= 40 and abs(g - 200) <= 40 and abs(b) <= 40:
        plan += 1
    elif r >= 215 and g <= 40:
        intention += 1
print(json.dumps({"width": image.width, "height": image.height, "plan": plan,
                  "intention": intention}))
