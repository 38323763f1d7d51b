<?xml version="1.0" encoding="UTF-8"?>
<!-- 4-arm single-lane roundabout, ring radius 20 m centred on (0, 0); arms 100 m long.
     Ring nodes rE rN rW rS (all priority; the ring is declared in roundabout.edg.xml),
     arm ends aE aN aW aS. Source for regenerate.sh (same net as ../roundabout). -->
<nodes>
  <node id="rE" x="20" y="0" type="priority"/>
  <node id="rN" x="0" y="20" type="priority"/>
  <node id="rW" x="-20" y="0" type="priority"/>
  <node id="rS" x="0" y="-20" type="priority"/>
  <node id="aE" x="120" y="0" type="dead_end"/>
  <node id="aN" x="0" y="120" type="dead_end"/>
  <node id="aW" x="-120" y="0" type="dead_end"/>
  <node id="aS" x="0" y="-120" type="dead_end"/>
</nodes>
