<?xml version="1.0" encoding="UTF-8"?>
<!-- T junction C at (0, 0): major road west-east (aW - C - aE), minor road from the south (aS).
     Source for regenerate.sh. -->
<nodes>
  <node id="C" x="0" y="0" type="priority"/>
  <node id="aW" x="-150" y="0" type="dead_end"/>
  <node id="aE" x="150" y="0" type="dead_end"/>
  <node id="aS" x="0" y="-120" type="dead_end"/>
</nodes>
