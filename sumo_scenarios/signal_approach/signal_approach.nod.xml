<?xml version="1.0" encoding="UTF-8"?>
<!-- The threeway T junction C at (0, 0) (major road west-east, minor road from the south), with
     the minor road 420 m long and a traffic light L 220 m south of C. Source for regenerate.sh. -->
<nodes>
  <node id="C" x="0" y="0" type="priority"/>
  <node id="L" x="0" y="-220" type="traffic_light"/>
  <node id="aW" x="-150" y="0" type="dead_end"/>
  <node id="aE" x="150" y="0" type="dead_end"/>
  <node id="aS" x="0" y="-420" type="dead_end"/>
</nodes>
