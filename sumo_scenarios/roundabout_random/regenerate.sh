#!/usr/bin/env bash
# Regenerates roundabout_random.net.xml from the plain sources (roundabout_random.nod.xml, roundabout_random.edg.xml).
# Coordinates stay as written in the sources (no offset normalization). No U-turns.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files roundabout_random.nod.xml --edge-files roundabout_random.edg.xml \
  --output-file roundabout_random.net.xml --offset.disable-normalization true --no-turnarounds true \
  --no-warnings true --output.street-names false
