#!/usr/bin/env bash
# Regenerates threeway.net.xml from the plain sources (threeway.nod.xml, threeway.edg.xml).
# Coordinates stay as written in the sources (no offset normalization). No U-turns.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files threeway.nod.xml --edge-files threeway.edg.xml \
  --output-file threeway.net.xml --offset.disable-normalization true --no-turnarounds true \
  --no-warnings true --output.street-names false
