#!/usr/bin/env bash
# Regenerates roundabout.net.xml from the plain sources (roundabout.nod.xml, roundabout.edg.xml).
# Coordinates stay as written in the sources (no offset normalization). No U-turns.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files roundabout.nod.xml --edge-files roundabout.edg.xml \
  --output-file roundabout.net.xml --offset.disable-normalization true --no-turnarounds true \
  --no-warnings true --output.street-names false
