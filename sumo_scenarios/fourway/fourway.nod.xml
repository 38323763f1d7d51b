<?xml version="1.0" encoding="UTF-8"?>
<!-- Four-way priority junction C at (0, 0): major road west-east, minor road south-north.
     Source for regenerate.sh. -->
<nodes>
  <node id="C" x="0" y="0" type="priority"/>
  <node id="aW" x="-150" y="0" type="dead_end"/>
  <node id="aE" x="150" y="0" type="dead_end"/>
  <node id="aS" x="0" y="-120" type="dead_end"/>
  <node id="aN" x="0" y="120" type="dead_end"/>
</nodes>
