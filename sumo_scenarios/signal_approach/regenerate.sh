#!/usr/bin/env bash
# Regenerates signal_approach.net.xml from the plain sources (nodes, edges, the light's program).
# Coordinates stay as written in the sources (no offset normalization). No U-turns.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files signal_approach.nod.xml --edge-files signal_approach.edg.xml \
  --tllogic-files signal_approach.tll.xml \
  --output-file signal_approach.net.xml --offset.disable-normalization true \
  --no-turnarounds true --no-warnings true --output.street-names false
