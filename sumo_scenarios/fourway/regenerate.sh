#!/usr/bin/env bash
# Regenerates fourway.net.xml from the plain sources (fourway.nod.xml, fourway.edg.xml).
# Coordinates stay as written in the sources (no offset normalization). No U-turns.
set -euo pipefail
cd "$(dirname "$0")"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
netconvert --node-files fourway.nod.xml --edge-files fourway.edg.xml \
  --output-file fourway.net.xml --offset.disable-normalization true --no-turnarounds true \
  --no-warnings true --output.street-names false
